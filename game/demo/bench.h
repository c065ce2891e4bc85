// `gamecam bench`: how fast the demo game simulates (no rendering): simulated
// seconds per wall second and each part's share of a frame.
#pragma once

namespace gamecam::game {

/// `gamecam bench [SCRIPT] [--repeat N]` (argv[0] is "bench"); returns the exit code.
int benchMain(int argc, char** argv, const char* defaultScript);

}  // namespace gamecam::game
