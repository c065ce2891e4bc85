# tests/: GoogleTest suites mirroring the source folders, run through CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

if(GAMECAM_CAMERA_ONLY)
  set(GAMECAM_TEST_PARTS camera)
else()
  set(GAMECAM_TEST_PARTS "camera;framework;level;player;render;output;compare;demo;report;golden" CACHE STRING "tests/ parts to build")
endif()
if(TARGET gamecam_bullet)  # the Bullet adapter's tests, whenever it is built
  add_subdirectory(bullet)
endif()
foreach(part ${GAMECAM_TEST_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
