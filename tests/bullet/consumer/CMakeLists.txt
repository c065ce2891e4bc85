# A game on Bullet that uses the installed package's bullet component, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(gamecam_bullet_consumer CXX)
find_package(gamecam 0.1 REQUIRED COMPONENTS bullet)
add_executable(consumer ${HELLO_BULLET_SOURCE})
target_link_libraries(consumer PRIVATE gamecam::bullet)
