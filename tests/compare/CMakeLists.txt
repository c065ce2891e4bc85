# Tests of render/compare: verdicts, diff image, artefacts, HTML report, the command.
add_executable(compare_tests
  image_compare_test.cpp
  diff_image_test.cpp
  compare_report_test.cpp
  compare_cli_test.cpp)
target_link_libraries(compare_tests PRIVATE gamecam_compare gamecam_output GTest::gtest_main)
target_include_directories(compare_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../output)  # synthetic_frame.h, test_support.h
target_compile_definitions(compare_tests PRIVATE
  GAMECAM_COMPARE_EXE="$<TARGET_FILE:gamecam-compare>")
add_dependencies(compare_tests gamecam-compare)
gamecam_warnings(compare_tests)
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 30)

# fuzz_failure_json: libFuzzer over the JSON reading that brings failure files back for the
# report (nlohmann-json through parseJson, json_file.h) (GAMECAM_FUZZ=ON with clang).
#   mkdir -p /tmp/fuzz_json_corpus
#   build-asan/tests/compare/fuzz_failure_json -max_total_time=60 /tmp/fuzz_json_corpus
if(GAMECAM_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  find_package(nlohmann_json 3.10 REQUIRED)  # its imported target is local to a folder
  add_executable(fuzz_failure_json fuzz_failure_json.cpp
                 ${PROJECT_SOURCE_DIR}/render/output/json_file.cpp
                 ${PROJECT_SOURCE_DIR}/render/output/atomic_file.cpp
                 ${PROJECT_SOURCE_DIR}/render/output/interrupt.cpp)
  target_include_directories(fuzz_failure_json PRIVATE ${PROJECT_SOURCE_DIR}/render/include)
  target_link_libraries(fuzz_failure_json PRIVATE nlohmann_json::nlohmann_json)
  if(GAMECAM_SANITIZE)
    set(_fuzz_flags -fsanitize=fuzzer)
  else()
    set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  endif()
  target_compile_options(fuzz_failure_json PRIVATE ${_fuzz_flags})
  target_link_options(fuzz_failure_json PRIVATE ${_fuzz_flags})
  gamecam_warnings(fuzz_failure_json)
endif()
