# game/: the XNA-style framework and the demo game, each part in its own folder.
#   framework/  GameTime, GamePadState, simulated pad, playthrough scripts (yaml-cpp)
#   level/      assimp level loading, Bullet collision world and queries
#   player/     the Bullet-moved player capsule
#   demo/       the demo game (camera queries by gamecam::bullet), telemetry, `gamecam`
set(GAMECAM_GAME_PARTS "framework;level;player;demo" CACHE STRING "game/ parts to build")
foreach(part ${GAMECAM_GAME_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
