# game/demo: the demo game (camera glue, ground truth, telemetry, pictures) and
# the `gamecam` executable.
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(gamecam_demo
  avoidance.cpp
  camera_glue.cpp
  compare_play.cpp
  demo_game.cpp
  frame_composer.cpp
  frame_output.cpp
  golden.cpp
  ground_truth.cpp
  pixel_check.cpp
  shot_quality.cpp
  shot_times.cpp
  level_assets.cpp
  random_play.cpp
  random_run.cpp
  split_screen.cpp
  summary_fields.cpp
  telemetry.cpp
  view_distances.cpp
)
target_include_directories(gamecam_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gamecam_demo PUBLIC gamecam::camera gamecam_framework gamecam_level
                                          gamecam_player gamecam_render gamecam_output
                                          gamecam_levelgen
                                   PRIVATE gamecam_compare CLI11::CLI11 yaml-cpp)
gamecam_warnings(gamecam_demo)

add_executable(gamecam main.cpp bench.cpp random_cli.cpp)
target_link_libraries(gamecam PRIVATE gamecam_demo gamecam_compare CLI11::CLI11)
target_compile_definitions(gamecam PRIVATE GAMECAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gamecam_warnings(gamecam)
