# assets/levelgen: the level generator. gamecam_levelgen is the library (LevelBuilder, the
# level definitions; also used by the benchmarks for dense levels), levelgen the program that
# writes assets/levels/*.obj|mtl.
add_library(gamecam_levelgen STATIC
  level_builder.cpp
  levels.cpp
  palette.cpp)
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
