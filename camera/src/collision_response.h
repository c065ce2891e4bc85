// Collision response (thesis 4.4): the penalty force of a bounding-sphere
// contact reported by the game (eqs. 4.12-4.13), with its degenerate cases.
#pragma once

#include <Eigen/Core>

namespace gamecam::detail {

/// D_pen = (C_avg - P_sub) / |C_avg - P_sub|,
/// F_pen = -D_pen * (r - |C_avg - P_sub|) * k_pen / r   (m/s^2).
/// No force when |C_avg - P_sub| ~ 0 (direction unknown) or >= r (no penetration),
/// or for a non-positive radius. Never NaN for finite inputs.
Eigen::Vector3d penaltyForce(const Eigen::Vector3d& avgCollisionPoint,
                             const Eigen::Vector3d& substepPosition, double radius,
                             double penaltyStiffness);

}  // namespace gamecam::detail
