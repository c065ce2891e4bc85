# Camera module tests: every formula of the model pinned with numbers worked by
# hand, the thesis's properties, frame-rate invariance, bad input, allocations.
add_executable(camera_tests
  control_routines_test.cpp
  pad_controls_test.cpp
  servo_test.cpp
  leapfrog_test.cpp
  ray_correction_test.cpp
  collision_response_test.cpp
  view_matrices_test.cpp
  camera_properties_test.cpp
  frame_rate_invariance_test.cpp
  bad_input_test.cpp
  line_of_sight_test.cpp
  smart_camera_test.cpp
  avoidance_selection_test.cpp
  guard_test.cpp
  shot_model_test.cpp
  probe_memory_test.cpp
  retrace_test.cpp
  viewpoint_search_test.cpp
)
target_link_libraries(camera_tests PRIVATE gamecam_camera_private GTest::gtest_main)
gamecam_warnings(camera_tests)
gtest_discover_tests(camera_tests DISCOVERY_TIMEOUT 60)

# Counts heap allocations during update(): its own binary, since it replaces
# the global operator new.
# Not in the sanitizer build: ASan's own operator new takes the calls.
if(NOT GAMECAM_SANITIZE)
  add_executable(camera_allocation_test allocation_test.cpp)
  target_link_libraries(camera_allocation_test PRIVATE gamecam_camera GTest::gtest_main)
  gamecam_warnings(camera_allocation_test)
  gtest_discover_tests(camera_allocation_test DISCOVERY_TIMEOUT 60)
endif()

# Installs the camera into a temporary prefix and builds a consumer project
# that does find_package(gamecam) and links gamecam::camera.
add_test(NAME CameraPackage.ConsumerProjectBuildsAgainstInstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
    -DCXX=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${GAMECAM_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)

if(GAMECAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_camera bench_camera.cpp)
  target_link_libraries(bench_camera PRIVATE gamecam_camera_private benchmark::benchmark)
  gamecam_warnings(bench_camera)
endif()
