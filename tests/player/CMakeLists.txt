# tests/player/: the player controller in real Bullet worlds built from boxes (no mocks).
add_library(gamecam_player_test_world STATIC box_world.cpp course.cpp)
target_link_libraries(gamecam_player_test_world PUBLIC gamecam_player)
target_include_directories(gamecam_player_test_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
gamecam_warnings(gamecam_player_test_world)

add_executable(player_tests
  player_controller_determinism_test.cpp
  player_controller_input_test.cpp
  player_controller_movement_test.cpp)
target_link_libraries(player_tests PRIVATE gamecam_player_test_world GTest::gtest_main)
gamecam_warnings(player_tests)
gtest_discover_tests(player_tests)

if(GAMECAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_player bench_player.cpp)
  target_link_libraries(bench_player PRIVATE gamecam_player_test_world benchmark::benchmark)
  gamecam_warnings(bench_player)
endif()
