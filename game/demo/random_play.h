// RandomPlayScript: the YAML text of a seeded random playthrough - a restless player walking,
// backing, strafing, turning, tilting and zooming the camera, jumping, cycling the camera mode
// (Y) and, optionally, the avoidance strategy in complete rounds (X) - valid for LoadScript.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include <gamecam/game/camera_mode.h>
#include <gamecam/game/up_axis.h>

namespace gamecam::game {

/// What to generate. Every field is checked by RandomPlayScript.
struct RandomPlayOptions {
  std::uint64_t seed = 1;                     ///< any value; the same options give the same text
  double duration = 120.0;                    ///< s, in (0, 3600]
  std::string level;                          ///< level file, as the script names it (relative
                                              ///< to the script's folder, or absolute)
  UpAxis levelUpAxis = UpAxis::Y;             ///< the level file's up axis
  double levelScale = 1.0;                    ///< metres per level unit, in [1e-6, 1e6]
  bool levelGround = false;                   ///< level_ground: a solid ground under the level
  Eigen::Vector3d spawnFeet{0, 0, 0};         ///< m, the player's feet at the start
  double spawnYawDeg = 0.0;                   ///< deg, the start heading (any finite value)
  int frameRate = 60;                         ///< Hz, whole, in [1, 1000]
  Eigen::Vector2i resolution{1280, 720};      ///< pixels, each in [16, 16384]
  CameraMode mode = CameraMode::ThirdPerson;  ///< the starting camera mode
  std::string avoidance = "smart";            ///< one of kAvoidanceNames
  bool xPresses = false;                      ///< X rounds: 5 presses on alternate frames
  int screenshots = 0;                        ///< evenly spaced screenshots shot_1..shot_N, >= 0
  std::string comment;                        ///< extra header comment (lines), e.g. the spawn
};

/// The script's YAML text. Timeline, all on whole frames of options.frameRate:
///  - left stick: a new walk every 0.3-3 s, held until the next: standing still, forward,
///    backward, strafing, diagonal or slow, magnitudes 0.25-1;
///  - right stick: turns (x up to +-1 either way, 0.2-2 s; 0.1-0.6 s when they also tilt) and
///    short TPC-angle / look changes (y +-0.3-1, 0.1-0.6 s), 0.2-4 s apart, like a player who comes
///    back to a comfortable angle (5-60 deg: outside it, back towards it at 85 % odds);
///  - D-pad up/down zoom holds of 0.05-0.4 s, 2-12 s apart, like a player who comes back to a
///    comfortable distance (3-20 m third person, 20-120 m isometric: outside it, back towards it
///    at 85 % odds); A presses (jumps) 1-8 s apart;
///  - Y presses (camera mode first -> third -> isometric -> first) 4-20 s apart;
///  - with xPresses, rounds of 5 X presses on alternate frames (none -> ray -> sphere ->
///    ray+sphere -> smart -> none: back to the starting strategy 8 frames later), 8-30 s apart.
/// Each part draws from its own stream of the seed, so changing one leaves the others as they
/// were. Throws std::invalid_argument naming the option when one is out of range.
std::string RandomPlayScript(const RandomPlayOptions& options);

}  // namespace gamecam::game
