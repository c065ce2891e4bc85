// Layer 1 of the controller (thesis 3.4): the desired pose of each control
// routine, from the player's position and orientation. Degrees, metres.
#pragma once

#include <Eigen/Core>

namespace gamecam::detail {

constexpr double kPitchLimitDeg = 89.9;

struct DesiredPose {
  Eigen::Vector3d position{0, 0, 0};
  double yawDeg = 0.0;
  double pitchDeg = 0.0;
};

/// Player heading atan2(O.z, O.x) in degrees; `previousYawDeg` when |O.xz| ~ 0.
double playerYawDeg(const Eigen::Vector3d& orientation, double previousYawDeg);
/// Player elevation atan2(O.y, |O.xz|) in degrees, limited to +-89.9.
double playerPitchDeg(const Eigen::Vector3d& orientation);

/// Horizontal forward (cos h, 0, sin h) and right (-sin h, 0, cos h) of a heading.
Eigen::Vector3d headingForward(double yawDeg);
Eigen::Vector3d headingRight(double yawDeg);
/// Look direction (cos p cos h, sin p, cos p sin h).
Eigen::Vector3d lookDirection(double yawDeg, double pitchDeg);

/// First person (eqs. 3.1-3.5): P + R(h)*offset, offset in the player's frame
/// (x forward, y up, z right); yaw and pitch are the player's.
DesiredPose firstPersonPose(const Eigen::Vector3d& player, double yawDeg, double pitchDeg,
                            const Eigen::Vector3d& offset);

/// Third person (eqs. 3.6-3.10): P + d*(-cos a cos h, sin a, -cos a sin h),
/// yaw h, pitch -a: the camera looks exactly at P.
DesiredPose thirdPersonPose(const Eigen::Vector3d& player, double yawDeg, double angleDeg,
                            double distance);

/// Isometric (eqs. 3.11-3.15, intent): P - d*L, yaw atan2(L.z, L.x), pitch asin(L.y).
/// L must be unit length; for a vertical L the yaw is `currentYawDeg`.
DesiredPose isometricPose(const Eigen::Vector3d& player, const Eigen::Vector3d& lookDir,
                          double distance, double currentYawDeg);

}  // namespace gamecam::detail
