# game/level: assimp level loading into render::SceneData, and the Bullet collision world
# with the camera's ray / sphere queries and the ground-truth queries.
find_package(assimp REQUIRED)
find_package(Bullet REQUIRED)
# FreeImage (Debian libfreeimage-dev) has no CMake or pkg-config file.
find_path(FREEIMAGE_INCLUDE_DIR FreeImage.h REQUIRED)
find_library(FREEIMAGE_LIBRARY freeimage REQUIRED)

add_library(gamecam_level STATIC
  src/ac3d_textures.cpp
  src/collision_world.cpp
  src/image_decoder.cpp
  src/level_bounds.cpp
  src/level_loader.cpp
  src/stb_image_impl.cpp
  src/texture_loader.cpp
)
target_include_directories(gamecam_level
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${BULLET_INCLUDE_DIRS}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gamecam_level PUBLIC gamecam_scene ${BULLET_LIBRARIES} PRIVATE gamecam::bullet
                                                                                 assimp::assimp
                                                                                 ${FREEIMAGE_LIBRARY})
target_include_directories(gamecam_level SYSTEM PRIVATE ${FREEIMAGE_INCLUDE_DIR})
gamecam_warnings(gamecam_level)
# stb_image is third-party code compiled in our target: keep -Werror for ours only.
set_source_files_properties(src/stb_image_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
