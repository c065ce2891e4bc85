# Tests of render/output (PNG, video, JSON files...), and bench_output (PNG, video and
# comparator speed).
add_executable(output_tests
  png_io_test.cpp
  json_file_test.cpp
  video_writer_test.cpp
  yuv420_test.cpp
  frame_sequence_test.cpp
  progress_line_test.cpp)
target_link_libraries(output_tests PRIVATE gamecam_output GTest::gtest_main)
# the private headers of render/output (yuv420.h)
target_include_directories(output_tests PRIVATE ${PROJECT_SOURCE_DIR}/render/output)
gamecam_warnings(output_tests)
gtest_discover_tests(output_tests DISCOVERY_TIMEOUT 30)

if(GAMECAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_output bench_output.cpp)
  target_link_libraries(bench_output PRIVATE gamecam_output gamecam_compare benchmark::benchmark)
  target_include_directories(bench_output PRIVATE ${PROJECT_SOURCE_DIR}/render/output)
  gamecam_warnings(bench_output)
endif()

# fuzz_png_decode: libFuzzer over decodePng (GAMECAM_FUZZ=ON with clang). The output sources
# are compiled into the target again so that the coverage instrumentation reaches them.
# Run for 60 s (seeds: any PNGs, e.g. tests/golden/):
#   mkdir -p /tmp/fuzz_png_corpus
#   build-asan/tests/output/fuzz_png_decode -max_total_time=60 -max_len=65536 /tmp/fuzz_png_corpus
if(GAMECAM_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  find_package(ZLIB REQUIRED)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.10 REQUIRED)
  get_target_property(_out_sources gamecam_output SOURCES)
  get_target_property(_out_dir gamecam_output SOURCE_DIR)
  list(TRANSFORM _out_sources PREPEND "${_out_dir}/")
  add_executable(fuzz_png_decode fuzz_png_decode.cpp ${_out_sources})
  target_include_directories(fuzz_png_decode PRIVATE ${_out_dir}/../include)
  target_include_directories(fuzz_png_decode PRIVATE ${_out_dir})  # png_chunks.h
  target_link_libraries(fuzz_png_decode PRIVATE Eigen3::Eigen ZLIB::ZLIB PkgConfig::SPNG
                                                nlohmann_json::nlohmann_json)
  if(GAMECAM_SANITIZE)
    set(_fuzz_flags -fsanitize=fuzzer)  # on top of the root's address,undefined flags
  else()
    set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  endif()
  target_compile_options(fuzz_png_decode PRIVATE ${_fuzz_flags})
  target_link_options(fuzz_png_decode PRIVATE ${_fuzz_flags})
  gamecam_warnings(fuzz_png_decode)
endif()
