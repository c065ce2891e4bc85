# camera/: the reusable game camera. Depends on Eigen only; installable as a
# CMake package: find_package(gamecam) -> gamecam::camera. Its Bullet adapter (bullet/)
# installs as the package's bullet component -> gamecam::bullet.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(gamecam_camera
  src/camera_core.cpp
  src/camera_settings.cpp
  src/collision_response.cpp
  src/control_routines.cpp
  src/game_camera.cpp
  src/guard.cpp
  src/motion_limit.cpp
  src/integrator.cpp
  src/line_of_sight.cpp
  src/line_of_sight_stage.cpp
  src/pad_controls.cpp
  src/probe_memory.cpp
  src/retrace.cpp
  src/ray_correction.cpp
  src/ray_stage.cpp
  src/shot_model.cpp
  src/sphere_stage.cpp
  src/view_matrices.cpp
  src/viewpoint_search.cpp
)
add_library(gamecam::camera ALIAS gamecam_camera)
set_target_properties(gamecam_camera PROPERTIES EXPORT_NAME camera OUTPUT_NAME gamecam_camera
                                                POSITION_INDEPENDENT_CODE ON)
target_include_directories(gamecam_camera PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gamecam_camera PUBLIC Eigen3::Eigen)
target_compile_features(gamecam_camera PUBLIC cxx_std_17)
gamecam_warnings(gamecam_camera)

# Private headers, for the unit tests only.
add_library(gamecam_camera_private INTERFACE)
target_include_directories(gamecam_camera_private INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gamecam_camera_private INTERFACE gamecam_camera)

# The "hello camera" example: a player walking a square, the camera's trajectory printed.
add_executable(hello_camera examples/hello_camera.cpp)
target_link_libraries(hello_camera PRIVATE gamecam::camera)
gamecam_warnings(hello_camera)

install(TARGETS gamecam_camera EXPORT gamecamTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/gamecam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gamecamTargets NAMESPACE gamecam:: FILE gamecamTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gamecam)
configure_package_config_file(cmake/gamecamConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gamecamConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gamecam)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gamecamConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gamecamConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gamecamConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gamecam)

# The Bullet adapter: always in the full build (the demo uses it); in a camera-only build when
# Bullet is installed (GAMECAM_BULLET=OFF leaves it out).
if(GAMECAM_CAMERA_ONLY)
  find_package(Bullet QUIET)
  set(_bullet_default ${BULLET_FOUND})
else()
  set(_bullet_default ON)
endif()
option(GAMECAM_BULLET "Build and install gamecam::bullet (needs Bullet)" ${_bullet_default})
if(GAMECAM_BULLET)
  add_subdirectory(bullet)
endif()
