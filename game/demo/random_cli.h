// `gamecam random`: generated levels played with random scripts, headless, under each
// avoidance strategy (random_run.h); the command line and its report.
#pragma once

#include <string>

namespace gamecam::game {

/// `gamecam random [options]` (argv[0] is "random"); returns the exit code: 0 success, 2 bad
/// arguments or a run that threw (the message names the seed and the script). `tourScript`
/// is the script --tour plays on (its level and spawn).
int randomMain(int argc, char** argv, const std::string& tourScript);

}  // namespace gamecam::game
