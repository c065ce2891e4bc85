# tests/framework: GameTime and the Game loop, pad state and dead zones, the simulated pad's
# timeline semantics, script events, the script loader (valid scripts and a table of
# malformed ones in bad_scripts/), and the libFuzzer target for the script parser.
add_executable(framework_tests
  avoidance_test.cpp
  bad_scripts_test.cpp
  game_test.cpp
  gamepad_dead_zone_test.cpp
  gamepad_test.cpp
  script_events_test.cpp
  script_loader_test.cpp
  simulated_pad_test.cpp
)
target_link_libraries(framework_tests PRIVATE gamecam_framework GTest::gtest_main)
target_compile_definitions(framework_tests PRIVATE
  GAMECAM_BAD_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_scripts")
gamecam_warnings(framework_tests)
gtest_discover_tests(framework_tests)

# fuzz_script: libFuzzer over ParseScript (GAMECAM_FUZZ=ON with clang). The framework sources
# are compiled into the target again so that libFuzzer's coverage instrumentation reaches them.
# Run for 60 s (seeds: scripts/ and bad_scripts/; new inputs go to the first folder):
#   mkdir -p /tmp/fuzz_script_corpus
#   build-asan/tests/framework/fuzz_script -max_total_time=60 -max_len=65536 \
#     /tmp/fuzz_script_corpus scripts tests/framework/bad_scripts
if(GAMECAM_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  find_package(yaml-cpp REQUIRED)  # imported targets are scoped to the directory that finds them
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  get_target_property(_fw_sources gamecam_framework SOURCES)
  get_target_property(_fw_dir gamecam_framework SOURCE_DIR)
  list(TRANSFORM _fw_sources PREPEND "${_fw_dir}/")
  add_executable(fuzz_script fuzz_script.cpp ${_fw_sources})
  target_include_directories(fuzz_script PRIVATE ${_fw_dir}/include ${_fw_dir}/../level/include
                                                 ${_fw_dir}/src)
  target_link_libraries(fuzz_script PRIVATE Eigen3::Eigen yaml-cpp)
  if(GAMECAM_SANITIZE)
    set(_fuzz_flags -fsanitize=fuzzer)  # on top of the root's address,undefined flags
  else()
    set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  endif()
  target_compile_options(fuzz_script PRIVATE ${_fuzz_flags})
  target_link_options(fuzz_script PRIVATE ${_fuzz_flags})
  gamecam_warnings(fuzz_script)
endif()
