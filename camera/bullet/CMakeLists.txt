# camera/bullet: gamecam::bullet, the camera's queries answered from any btCollisionWorld.
# Installed beside gamecam::camera as the package's `bullet` component
# (find_package(gamecam COMPONENTS bullet)); gamecam::camera itself stays Eigen only.
find_package(Bullet REQUIRED)  # CMake's FindBullet: BULLET_INCLUDE_DIRS, *_LIBRARY

add_library(gamecam_bullet
  src/camera_queries.cpp
  src/closest_point_on_triangle.cpp
  src/sphere_triangle_sweep.cpp
  src/world_queries.cpp
)
add_library(gamecam::bullet ALIAS gamecam_bullet)
set_target_properties(gamecam_bullet PROPERTIES EXPORT_NAME bullet OUTPUT_NAME gamecam_bullet
                                                POSITION_INDEPENDENT_CODE ON)
target_include_directories(gamecam_bullet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Bullet's include folder and libraries: the installed package finds them again
# (gamecamConfig.cmake) instead of recording this machine's paths.
target_include_directories(gamecam_bullet SYSTEM PUBLIC $<BUILD_INTERFACE:${BULLET_INCLUDE_DIRS}>)
target_link_libraries(gamecam_bullet PUBLIC gamecam::camera
  $<BUILD_INTERFACE:${BULLET_COLLISION_LIBRARY}> $<BUILD_INTERFACE:${BULLET_MATH_LIBRARY}>)
gamecam_warnings(gamecam_bullet)

# The "hello bullet" example: a player walking past a wall in a Bullet world, the camera's
# queries answered by gamecam::bullet.
add_executable(hello_bullet examples/hello_bullet.cpp)
target_link_libraries(hello_bullet PRIVATE gamecam::bullet)
gamecam_warnings(hello_bullet)

install(TARGETS gamecam_bullet EXPORT gamecamBulletTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gamecam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gamecamBulletTargets NAMESPACE gamecam:: FILE gamecamBulletTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gamecam)
