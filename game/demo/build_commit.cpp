// The build's commit, from the header build_commit.cmake generates at every build.
#include "build_commit.h"

#include "gamecam_build_commit.h"

namespace gamecam::game {

const char* buildCommit() { return GAMECAM_BUILD_COMMIT; }

}  // namespace gamecam::game
