# Demo game tests: the camera's queries (gamecam::bullet) on the demo's world, ground truth,
# telemetry and summary, playthroughs of the real scripts, the gamecam CLI, the
# --compare split screen, random scripts and `gamecam random`.
add_executable(demo_tests
  bounds_test.cpp
  camera_glue_test.cpp
  compare_test.cpp
  frame_composer_test.cpp
  interrupt_test.cpp
  pixel_agreement_test.cpp
  pixel_check_test.cpp
  shot_quality_test.cpp
  shots_at_test.cpp
  telemetry_test.cpp
  playthrough_test.cpp
  random_play_test.cpp
  random_run_test.cpp
  segment_test.cpp
  situation_scripts_test.cpp
  situations_test.cpp
  summary_fields_test.cpp
  view_distances_test.cpp
)
target_link_libraries(demo_tests PRIVATE gamecam_demo GTest::gtest_main)
target_compile_definitions(demo_tests PRIVATE GAMECAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              GAMECAM_EXE="$<TARGET_FILE:gamecam>")
add_dependencies(demo_tests gamecam)
gamecam_warnings(demo_tests)
gtest_discover_tests(demo_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The CI set of `gamecam random` (20 generated levels and the tour x 2 min, every strategy,
# headless), with the goals for unscripted play:
# ctest -L random.
add_executable(random_ci_tests random_ci_test.cpp)
target_link_libraries(random_ci_tests PRIVATE gamecam_demo GTest::gtest_main)
target_compile_definitions(random_ci_tests PRIVATE GAMECAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  GAMECAM_EXE="$<TARGET_FILE:gamecam>")
gamecam_warnings(random_ci_tests)
gtest_discover_tests(random_ci_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS random TIMEOUT 600)

# The corpus of real levels (TORCS tracks, the FZK house, assimp-testmodels' textured glTF
# and FBX samples): loading, and a minute of random play on the walkable ones; ctest -L corpus.
add_executable(corpus_tests corpus_test.cpp)
target_link_libraries(corpus_tests PRIVATE gamecam_demo gamecam_level GTest::gtest_main)
target_compile_definitions(corpus_tests PRIVATE GAMECAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              GAMECAM_EXE="$<TARGET_FILE:gamecam>")
add_dependencies(corpus_tests gamecam)
gamecam_warnings(corpus_tests)
gtest_discover_tests(corpus_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS corpus TIMEOUT 600)
