# render/: scene data (no GL), outputs, the image comparator and the GL backends.
#   include/gamecam/render/  public headers of every render part
#   output/   PNG screenshots, MP4 video through ffmpeg, PNG sequences, progress line
#   compare/  golden-image comparator (tolerance, diff image, figures)
#   gl/       EGL / OSMesa backends, the scene renderer, the overlay
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(gamecam_scene INTERFACE)
target_include_directories(gamecam_scene INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gamecam_scene INTERFACE Eigen3::Eigen)

foreach(part output compare gl)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
