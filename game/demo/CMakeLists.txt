# game/demo: the demo game (its camera queries answered by gamecam::bullet, ground truth, telemetry, pictures) and
# the `gamecam` executable.
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(gamecam_demo
  avoidance.cpp
  build_commit.cpp
  compare_play.cpp
  demo_game.cpp
  frame_composer.cpp
  frame_output.cpp
  golden.cpp
  ground_height.cpp
  ground_truth.cpp
  pixel_check.cpp
  shot_quality.cpp
  shot_times.cpp
  level_assets.cpp
  random_play.cpp
  random_run.cpp
  segment.cpp
  segment_join.cpp
  segment_record.cpp
  split_screen.cpp
  summary_fields.cpp
  telemetry.cpp
  view_distances.cpp
)
target_include_directories(gamecam_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gamecam_demo PUBLIC gamecam::camera gamecam::bullet gamecam_framework gamecam_level
                                          gamecam_player gamecam_render gamecam_output
                                          gamecam_levelgen
                                   PRIVATE gamecam_compare CLI11::CLI11 yaml-cpp)
gamecam_warnings(gamecam_demo)
# The source commit (segment.json records it; `gamecam join` refuses segments of other builds),
# looked up at every build.
set(_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/gamecam_build_commit.h)
add_custom_target(gamecam_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_commit_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.cmake
  BYPRODUCTS ${_commit_header}
  COMMENT "Looking up the source commit")
add_dependencies(gamecam_demo gamecam_build_commit)
target_include_directories(gamecam_demo PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(gamecam_demo PRIVATE nlohmann_json::nlohmann_json)

add_executable(gamecam main.cpp bench.cpp random_cli.cpp)
target_link_libraries(gamecam PRIVATE gamecam_demo gamecam_compare CLI11::CLI11)
target_compile_definitions(gamecam PRIVATE GAMECAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gamecam_warnings(gamecam)
