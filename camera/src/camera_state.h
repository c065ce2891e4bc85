// The values one update of the camera passes between its phases: poses, the physical 5-DoF
// body, the spring's target over the sub-steps, and the frame's validated input.
// Metres, seconds, degrees.
#pragma once

#include <Eigen/Core>

#include "gamecam/camera_types.h"

namespace gamecam::detail {

/// A position with a heading and an elevation (the 5 degrees of freedom).
struct Pose {
  Eigen::Vector3d position{0, 0, 0};  ///< m
  double yawDeg = 0.0;                ///< deg, unbounded
  double pitchDeg = 0.0;              ///< deg
};

/// The physical camera: its pose and the rates of change, integrated by leap-frog.
struct Body {
  Eigen::Vector3d position{0, 0, 0};  ///< m
  Eigen::Vector3d velocity{0, 0, 0};  ///< m/s
  double yaw = 0.0;                   ///< deg, unbounded
  double yawVelocity = 0.0;           ///< deg/s
  double pitch = 0.0;                 ///< deg
  double pitchVelocity = 0.0;         ///< deg/s
};

/// The spring's target over one update: it moves linearly from `from` (the previous desired
/// pose) to `to` (the new one) across the sub-steps.
struct Target {
  Pose from;
  Pose to;
  /// The target a fraction s in [0, 1] of the way.
  Pose at(double s) const {
    return Pose{from.position + (to.position - from.position) * s,
                from.yawDeg + (to.yawDeg - from.yawDeg) * s,
                from.pitchDeg + (to.pitchDeg - from.pitchDeg) * s};
  }
};

/// What one update knows of its frame once the input is validated.
struct Frame {
  double dt = 0.0;                          ///< s, capped at maxElapsed
  CamMode mode = CamMode::ThirdPerson;      ///< the mode this update runs
  bool modeChanged = false;                 ///< setMode() changed it since the last update
  Eigen::Vector3d player{0, 0, 0};          ///< m, the focus now
  Eigen::Vector3d previousPlayer{0, 0, 0};  ///< m, the focus at the last update
  Eigen::Vector3d playerVelocity{0, 0, 0};  ///< m/s, over the last update
  Eigen::Vector3d orientation{1, 0, 0};     ///< the player's look (any length > 0)
  Eigen::Vector2d rightStick{0, 0};         ///< each axis in [-1, 1]
  /// The focus a fraction s in [0, 1] of the way through the update.
  Eigen::Vector3d playerAt(double s) const {
    return previousPlayer + (player - previousPlayer) * s;
  }
};

}  // namespace gamecam::detail
