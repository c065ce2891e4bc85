# game/player/: the player's kinematic capsule controller, moved by Bullet sweeps.
find_package(Bullet REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(gamecam_player
  src/capsule_motion.cpp
  src/capsule_sweep.cpp
  src/player_controller.cpp
  src/slide_move.cpp)
target_include_directories(gamecam_player
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Bullet's find module gives variables, no imported target; its headers are needed by anyone
# who builds the btCollisionWorld the controller moves in.
target_include_directories(gamecam_player SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(gamecam_player PUBLIC ${BULLET_LIBRARIES} Eigen3::Eigen)
gamecam_warnings(gamecam_player)
