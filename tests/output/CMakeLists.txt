# Tests of render/output, and bench_output (PNG, video and comparator speed).
add_executable(output_tests
  png_io_test.cpp
  video_writer_test.cpp
  frame_sequence_test.cpp
  progress_line_test.cpp)
target_link_libraries(output_tests PRIVATE gamecam_output GTest::gtest_main)
gamecam_warnings(output_tests)
gtest_discover_tests(output_tests DISCOVERY_TIMEOUT 30)

if(GAMECAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_output bench_output.cpp)
  target_link_libraries(bench_output PRIVATE gamecam_output gamecam_compare benchmark::benchmark)
  gamecam_warnings(bench_output)
endif()
