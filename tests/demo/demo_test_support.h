// Helpers of the demo tests: fresh temporary folders, whole files, and running a command or
// the gamecam binary (GAMECAM_EXE) with its exit status and output.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace gamecam::game::test {

/// An empty folder gamecam_demo_<name>_<pid> in the temporary directory ($TMPDIR, else /tmp):
/// the process id keeps test runs of other checkouts on the same machine out of each other's
/// folders; one process gets the same folder for one name.
inline std::filesystem::path tempDir(const std::string& name) {
  std::filesystem::path d = std::filesystem::temp_directory_path() /
                            ("gamecam_demo_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The file's bytes; empty when it cannot be read.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Runs a shell command; returns its exit status (-1: killed) and stdout + stderr in `output`.
inline int run(const std::string& command, std::string* output) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof(buf), p)) out.append(buf, n);
  const int status = pclose(p);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs `gamecam ARGS`.
inline int runGamecam(const std::string& args, std::string* output) {
  return run(std::string(GAMECAM_EXE) + " " + args, output);
}

}  // namespace gamecam::game::test
