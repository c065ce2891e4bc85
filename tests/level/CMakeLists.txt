# tests/level: the level loader, the collision world, the level generator (committed and random
# levels); bench_level.
find_package(assimp REQUIRED)  # the bounds test imports scenes itself
add_executable(level_tests
  collision_world_test.cpp
  ground_plane_test.cpp
  level_bounds_test.cpp
  level_builder_test.cpp
  level_loader_test.cpp
  random_level_test.cpp
  seeded_random_test.cpp
  texture_loading_test.cpp
)
target_link_libraries(level_tests PRIVATE gamecam_level gamecam_levelgen gamecam_player gamecam::bullet assimp::assimp GTest::gmock
                                          GTest::gtest_main)
target_compile_definitions(level_tests PRIVATE
  GAMECAM_LEVEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GAMECAM_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gamecam_warnings(level_tests)
gtest_discover_tests(level_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The committed levels are exactly what levelgen writes.
get_filename_component(_levels "${CMAKE_CURRENT_SOURCE_DIR}/../../assets/levels" ABSOLUTE)
add_test(NAME levelgen.ReproducesTheCommittedLevels
  COMMAND ${CMAKE_COMMAND}
    -DLEVELGEN=$<TARGET_FILE:levelgen>
    -DCOMMITTED=${_levels}
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated_levels
    -DBUILD=${CMAKE_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_levels.cmake)

if(GAMECAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_level bench_level.cpp)
  target_link_libraries(bench_level PRIVATE gamecam_level gamecam::bullet gamecam_levelgen
                                          benchmark::benchmark)
  target_compile_definitions(bench_level PRIVATE
    GAMECAM_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
  gamecam_warnings(bench_level)
endif()

# fuzz_level: libFuzzer over LoadLevel and CollisionWorld (GAMECAM_FUZZ=ON with clang): OBJ and
# glTF bytes through assimp, the level bounds and the loader's validation. The level sources
# are compiled into the target again so that the coverage instrumentation reaches them (assimp
# itself is Debian's, uninstrumented). Seeds: the project's levels, tests/level/data and
# tests/level/fuzz_seeds (small glTF and GLB files). Run by scripts/fuzz; by hand:
#   mkdir -p /tmp/fuzz_level_corpus
#   build-asan/tests/level/fuzz_level -max_total_time=60 -max_len=65536 -timeout=10 \
#     /tmp/fuzz_level_corpus assets/levels tests/level/data tests/level/fuzz_seeds
if(GAMECAM_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  get_target_property(_lvl_sources gamecam_level SOURCES)
  get_target_property(_lvl_dir gamecam_level SOURCE_DIR)
  list(TRANSFORM _lvl_sources PREPEND "${_lvl_dir}/")
  find_package(Bullet REQUIRED)
  add_executable(fuzz_level fuzz_level.cpp ${_lvl_sources})
  target_include_directories(fuzz_level PRIVATE ${_lvl_dir}/include ${_lvl_dir}/src)
  target_include_directories(fuzz_level SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS}
                                                        ${FREEIMAGE_INCLUDE_DIR})
  target_link_libraries(fuzz_level PRIVATE gamecam_scene gamecam::bullet assimp::assimp
                                           ${BULLET_LIBRARIES} ${FREEIMAGE_LIBRARY})
  if(GAMECAM_SANITIZE)
    set(_fuzz_flags -fsanitize=fuzzer)  # on top of the root's address,undefined flags
  else()
    set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  endif()
  target_compile_options(fuzz_level PRIVATE ${_fuzz_flags})
  target_link_options(fuzz_level PRIVATE ${_fuzz_flags})
  set_source_files_properties(${_lvl_dir}/src/stb_image_impl.cpp TARGET_DIRECTORY fuzz_level
                              PROPERTIES COMPILE_OPTIONS "-w")
  gamecam_warnings(fuzz_level)
endif()
