# tests/level: the level loader, the collision world, the level generator (committed and random
# levels); bench_level.
add_executable(level_tests
  closest_point_on_triangle_test.cpp
  collision_world_test.cpp
  level_builder_test.cpp
  level_loader_test.cpp
  random_level_test.cpp
  seeded_random_test.cpp
  texture_loading_test.cpp
)
target_link_libraries(level_tests PRIVATE gamecam_level gamecam_levelgen gamecam_player GTest::gmock
                                          GTest::gtest_main)
target_compile_definitions(level_tests PRIVATE
  GAMECAM_LEVEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GAMECAM_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gamecam_warnings(level_tests)
gtest_discover_tests(level_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The committed levels are exactly what levelgen writes.
get_filename_component(_levels "${CMAKE_CURRENT_SOURCE_DIR}/../../assets/levels" ABSOLUTE)
add_test(NAME levelgen.ReproducesTheCommittedLevels
  COMMAND ${CMAKE_COMMAND}
    -DLEVELGEN=$<TARGET_FILE:levelgen>
    -DCOMMITTED=${_levels}
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated_levels
    -DBUILD=${CMAKE_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_levels.cmake)

if(GAMECAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_level bench_level.cpp)
  target_link_libraries(bench_level PRIVATE gamecam_level gamecam_levelgen benchmark::benchmark)
  target_compile_definitions(bench_level PRIVATE
    GAMECAM_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
  gamecam_warnings(bench_level)
endif()
