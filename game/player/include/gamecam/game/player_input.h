// PlayerInput: what the player controller reads of the pad in one frame.
#pragma once

#include <Eigen/Core>

namespace gamecam::game {

/// One frame of player input, already mapped from the pad (left stick, right stick, A).
/// Non-finite values are ignored (read as 0); finite values are clamped to [-1, 1].
struct PlayerInput {
  Eigen::Vector2f move{0.0f, 0.0f};  ///< x strafes right, y walks forward; each in [-1, 1]
  float turn = 0.0f;                 ///< [-1, 1]; positive turns right (increases yaw)
  float look = 0.0f;                 ///< [-1, 1]; positive looks up (increases pitch)
  bool jump = false;                 ///< held state; a jump starts when it becomes true on ground
};

}  // namespace gamecam::game
