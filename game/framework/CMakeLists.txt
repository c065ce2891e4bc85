# game/framework: the XNA-style framework (Game, GameTime, GamePad, dead zones), the simulated
# pad that plays a script's timeline, and the playthrough-script loader (yaml-cpp).
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(gamecam_framework STATIC
  src/avoidance.cpp
  src/camera_mode.cpp
  src/game.cpp
  src/gamepad.cpp
  src/gamepad_dead_zone.cpp
  src/gamepad_state.cpp
  src/script.cpp
  src/script_error.cpp
  src/script_events.cpp
  src/script_loader.cpp
  src/simulated_pad.cpp
  src/yaml_tree.cpp
)
# ../level/include: only for the header-only, dependency-free <gamecam/game/up_axis.h>, the one
# UpAxis definition scripts and the level loader share (no link to gamecam_level).
target_include_directories(gamecam_framework
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/../level/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# yaml-cpp stays private: no public header includes it.
target_link_libraries(gamecam_framework PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
gamecam_warnings(gamecam_framework)
