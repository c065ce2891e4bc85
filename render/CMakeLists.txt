# render/: scene data (no GL) and the off-screen GL backends.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(gamecam_scene INTERFACE)
target_include_directories(gamecam_scene INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gamecam_scene INTERFACE Eigen3::Eigen)
