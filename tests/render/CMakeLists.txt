# tests/render: the GL backends, scene renderer and overlay on real Mesa contexts
# (no mocks), the render_probe child process and the bench_render benchmark.
if(NOT TARGET gamecam_render)
  return()
endif()

# Scenes, frames and helpers shared by the tests, the probe and the benchmark.
add_library(render_test_support STATIC test_scenes.cpp child_process.cpp)
target_link_libraries(render_test_support PUBLIC gamecam_render)
target_compile_definitions(render_test_support PRIVATE
  GAMECAM_RENDER_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gamecam_warnings(render_test_support)

add_executable(render_probe render_probe.cpp)
target_link_libraries(render_probe PRIVATE render_test_support)
gamecam_warnings(render_probe)

add_executable(render_tests
  backend_test.cpp
  renderer_test.cpp
  overlay_test.cpp
  player_coverage_test.cpp
  backend_error_test.cpp)
target_link_libraries(render_tests PRIVATE render_test_support gamecam_render_internal gamecam_output
                                           GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE GAMECAM_RENDER_PROBE="$<TARGET_FILE:render_probe>")
add_dependencies(render_tests render_probe)
gamecam_warnings(render_tests)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# bench_render draws the tour as the demo game does, so it needs the game (demo part).
if(GAMECAM_BUILD_BENCHMARKS AND TARGET gamecam_demo)
  find_package(benchmark REQUIRED)
  add_executable(bench_render bench_render.cpp tour_frames.cpp)
  target_link_libraries(bench_render PRIVATE render_test_support gamecam_render_internal
                                             gamecam_demo gamecam_output benchmark::benchmark)
  target_compile_definitions(bench_render PRIVATE GAMECAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gamecam_warnings(bench_render)
endif()
