// Where the level tests find their files; the paths come from tests/level/CMakeLists.txt.
#pragma once

namespace gamecam::game {

inline constexpr const char* kTestData = GAMECAM_LEVEL_TEST_DATA;         ///< tests/level/data
inline constexpr const char* kAssetsDir = GAMECAM_ASSETS_DIR;             ///< assets/
inline constexpr const char* kAssimpModels = "/usr/share/assimp/models";  ///< assimp-testmodels

}  // namespace gamecam::game
