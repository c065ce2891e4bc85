# assets/levelgen: the level generator. gamecam_levelgen is the library (LevelBuilder, the
# level definitions, the seeded random levels; also used by the benchmarks for dense levels and
# by `gamecam random`), levelgen the program that writes assets/levels/*.obj|mtl and random levels.
add_library(gamecam_levelgen STATIC
  feature_site.cpp
  level_builder.cpp
  levels.cpp
  palette.cpp
  random_features.cpp
  random_level.cpp)
target_include_directories(gamecam_levelgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gamecam_levelgen PUBLIC gamecam_scene)
gamecam_warnings(gamecam_levelgen)

add_executable(levelgen main.cpp)
target_link_libraries(levelgen PRIVATE gamecam_levelgen)
gamecam_warnings(levelgen)

# Regenerates the committed levels in the source tree: cmake --build BUILD --target levels
add_custom_target(levels
  COMMAND levelgen --out ${CMAKE_CURRENT_SOURCE_DIR}/../levels
  DEPENDS levelgen
  COMMENT "Regenerating assets/levels from assets/levelgen"
  VERBATIM)
