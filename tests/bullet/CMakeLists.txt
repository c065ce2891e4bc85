# gamecam::bullet tests: the world queries and CameraQueries against real Bullet worlds
# (boxes, triangle meshes, planes, compounds; the filter's group and mask), the exact triangle
# tests, and the installed package's bullet component built by a consumer project.
add_executable(bullet_tests
  camera_queries_test.cpp
  closest_point_on_triangle_test.cpp
  sphere_triangle_sweep_test.cpp
  world_queries_test.cpp
)
target_link_libraries(bullet_tests PRIVATE gamecam::bullet GTest::gtest_main)
gamecam_warnings(bullet_tests)
gtest_discover_tests(bullet_tests DISCOVERY_TIMEOUT 60)

# Installs the package into a temporary prefix and builds a consumer project that does
# find_package(gamecam COMPONENTS bullet) and links gamecam::bullet (examples/hello_bullet.cpp).
add_test(NAME BulletPackage.ConsumerProjectBuildsAgainstInstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
    -DCXX=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${GAMECAM_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
