# A game that uses the installed camera package, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(gamecam_consumer CXX)
find_package(gamecam 0.1 REQUIRED)
add_executable(consumer ${HELLO_CAMERA_SOURCE})
target_link_libraries(consumer PRIVATE gamecam::camera)
