// Runs a program as a child process with extra environment variables and
// captures what it prints (for the backend error tests).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace gamecam::render::testing {

/// What a child process did.
struct ChildResult {
  int exitCode = -1;   ///< exit status; -1 when it did not exit normally
  int signal = 0;      ///< the signal that killed it, 0 if none
  std::string output;  ///< stdout and stderr, interleaved
};

/// Runs `program` with `args`, the current environment plus `setEnv` (an empty
/// value unsets the variable) and detect_leaks=0 added to ASAN_OPTIONS, and waits
/// for it.
ChildResult runChild(const std::string& program, const std::vector<std::string>& args,
                     const std::map<std::string, std::string>& setEnv);

}  // namespace gamecam::render::testing
