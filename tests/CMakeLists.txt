# tests/: GoogleTest suites mirroring the source folders, run through CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

set(GAMECAM_TEST_PARTS camera)
if(NOT GAMECAM_CAMERA_ONLY)
  list(APPEND GAMECAM_TEST_PARTS framework level player render demo golden)
endif()
foreach(part ${GAMECAM_TEST_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
