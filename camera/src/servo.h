// Layer 2 of the controller (thesis 3.5.1): the servo unit's spring forces
// toward the desired pose, and the yaw error that never reverses a lagging camera.
#pragma once

#include <Eigen/Core>

#include "angles.h"

namespace gamecam::detail {

/// F_pos = k_pos * (P_des - P_cur) (eq. 3.16), m/s^2.
inline Eigen::Vector3d positionForce(double stiffness, const Eigen::Vector3d& desired,
                                     const Eigen::Vector3d& current) {
  return stiffness * (desired - current);
}

/// F_p = k_p * (p_des - p_cur), deg/s^2.
inline double pitchForce(double stiffness, double desiredDeg, double currentDeg) {
  return stiffness * (desiredDeg - currentDeg);
}

/// F_h = k_h * e with e = h_des - h_cur, whole turns dropped but the sign kept
/// (|e| < 360), deg/s^2. The desired yaw is kept continuous by the caller, so a
/// camera lagging 240 degrees behind a fast spin keeps turning the player's way.
inline double yawForce(double stiffness, double desiredDeg, double currentDeg) {
  return stiffness * dropWholeTurns(desiredDeg - currentDeg);
}

/// Velocity friction of a damped spring: c = 2 * zeta * sqrt(k), 1/s.
inline double frictionFor(double stiffness, double dampingRatio) {
  return 2.0 * dampingRatio * std::sqrt(stiffness);
}

}  // namespace gamecam::detail
