# Tests of render/compare: verdicts, diff image, JSON, artefacts, HTML report, the command.
add_executable(compare_tests
  image_compare_test.cpp
  diff_image_test.cpp
  json_test.cpp
  compare_report_test.cpp
  compare_cli_test.cpp)
target_link_libraries(compare_tests PRIVATE gamecam_compare gamecam_output GTest::gtest_main)
target_include_directories(compare_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../output       # synthetic_frame.h, test_support.h
  ${CMAKE_CURRENT_SOURCE_DIR}/../../render/compare)  # the private json.h
target_compile_definitions(compare_tests PRIVATE
  GAMECAM_COMPARE_EXE="$<TARGET_FILE:gamecam-compare>")
add_dependencies(compare_tests gamecam-compare)
gamecam_warnings(compare_tests)
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 30)
