cmake_minimum_required(VERSION 3.25)
project(gamecam VERSION 0.1.0 LANGUAGES C CXX)

# gamecam: a reusable game camera (camera/), the headless demo game that proves
# it (game/), off-screen rendering (render/) and golden-image tests (tests/).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAMECAM_CAMERA_ONLY "Build only the camera module (no game, render, assets)" OFF)
option(GAMECAM_BUILD_TESTS "Build the test suite" ON)
option(GAMECAM_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(GAMECAM_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GAMECAM_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(GAMECAM_SANITIZE)
  set(_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_san})
  add_link_options(${_san})
endif()

# Every target of ours is built with warnings as errors.
function(gamecam_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

add_subdirectory(camera)
if(NOT GAMECAM_CAMERA_ONLY)
  add_subdirectory(render)
  add_subdirectory(assets)
  add_subdirectory(game)
endif()

if(GAMECAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
