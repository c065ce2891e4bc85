# assets/: levels and the program that generates them.
#   levelgen/  the level generator (closed primitives -> OBJ + MTL), target `levelgen`
#   levels/    the generated levels, committed; regenerate: cmake --build BUILD --target levels
add_subdirectory(levelgen)
