# gamecam_render: EGL / OSMesa off-screen backends, the scene renderer and the overlay.
#
# GL is reached only through a glad 2 loader generated here at build time (Debian's
# python3-glad) and filled from eglGetProcAddress / OSMesaGetProcAddress, never by
# linking libGL/libOpenGL: libOSMesa exports its own gl* symbols. OSMesa is loaded
# with dlopen (RTLD_LOCAL) so its symbols stay private and a binary built with it
# still runs, with EGL, where libosmesa6 is gone.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(PkgConfig REQUIRED)

option(GAMECAM_RENDER_OSMESA "Build the OSMesa backend when pkg-config finds osmesa" ON)
set(GAMECAM_GLAD_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with the glad module (Debian python3-glad)")

execute_process(COMMAND ${GAMECAM_GLAD_PYTHON} -c "import glad"
                RESULT_VARIABLE _glad_missing OUTPUT_QUIET ERROR_QUIET)
if(_glad_missing)
  message(FATAL_ERROR "render/gl: '${GAMECAM_GLAD_PYTHON} -c \"import glad\"' failed. "
                      "Install Debian's python3-glad (scripts/install-deps) or point "
                      "GAMECAM_GLAD_PYTHON at an interpreter that has glad 2.")
endif()

# The loader: OpenGL 3.3 core, no extensions, generated into the build dir.
set(_glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${_glad_dir}/src/gl.c ${_glad_dir}/include/glad/gl.h ${_glad_dir}/include/KHR/khrplatform.h
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_glad_dir}
  COMMAND ${GAMECAM_GLAD_PYTHON} -m glad --api gl:core=3.3 --extensions= --out-path ${_glad_dir}
          --reproducible --quiet c
  COMMENT "Generating the glad 2 loader for OpenGL 3.3 core"
  VERBATIM)
add_library(gamecam_glad STATIC ${_glad_dir}/src/gl.c)
target_include_directories(gamecam_glad PUBLIC ${_glad_dir}/include)
set_target_properties(gamecam_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
gamecam_warnings(gamecam_glad)

add_library(gamecam_render STATIC
  alpha_cutout.cpp
  backend.cpp
  coverage_pass.cpp
  generated_meshes.cpp
  debug_geometry.cpp
  director_picture.cpp
  egl_backend.cpp
  gl_loader.cpp
  gpu_scene.cpp
  hud_font.cpp
  hud_text.cpp
  llvmpipe_tuning.cpp
  renderer.cpp
  shader_program.cpp
  shaders.cpp
  srgb.cpp
  stream_buffer.cpp
  view.cpp)
target_include_directories(gamecam_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(gamecam_render PUBLIC gamecam_scene PRIVATE gamecam_glad OpenGL::EGL ${CMAKE_DL_LIBS})
gamecam_warnings(gamecam_render)
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(_libdir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
else()
  set(_libdir /usr/lib)
endif()
# Where Debian puts libEGL_mesa, dri/swrast_dri.so and libOSMesa (for error messages).
target_compile_definitions(gamecam_render PRIVATE GAMECAM_RENDER_LIBDIR="${_libdir}")

set(GAMECAM_RENDER_HAS_OSMESA OFF)
if(GAMECAM_RENDER_OSMESA)
  pkg_check_modules(OSMESA osmesa)
  if(OSMESA_FOUND)
    set(GAMECAM_RENDER_HAS_OSMESA ON)
  else()
    message(STATUS "render/gl: osmesa not found (libosmesa6-dev): building with EGL alone")
  endif()
endif()
if(GAMECAM_RENDER_HAS_OSMESA)
  target_sources(gamecam_render PRIVATE osmesa_backend.cpp)
  target_include_directories(gamecam_render PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(gamecam_render PRIVATE GAMECAM_RENDER_HAS_OSMESA=1)
endif()

# For tests and benchmarks that issue raw GL calls (the bare draw) or reach the
# private headers.
add_library(gamecam_render_internal INTERFACE)
target_include_directories(gamecam_render_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gamecam_render_internal INTERFACE gamecam_render gamecam_glad)
