// Layer 1 of the controller: the three control routines.
#include "control_routines.h"

#include <cassert>
#include <cmath>

#include "angles.h"

namespace gamecam::detail {

namespace {
constexpr double kHorizontalEpsilon = 1e-6;
}

double playerYawDeg(const Eigen::Vector3d& o, double previousYawDeg) {
  const double horizontal = std::sqrt(o.x() * o.x() + o.z() * o.z());
  if (horizontal <= kHorizontalEpsilon * o.norm()) return previousYawDeg;
  return std::atan2(o.z(), o.x()) * kRadToDeg;
}

double playerPitchDeg(const Eigen::Vector3d& o) {
  const double p = std::atan2(o.y(), std::sqrt(o.x() * o.x() + o.z() * o.z())) * kRadToDeg;
  return clamp(p, -kPitchLimitDeg, kPitchLimitDeg);
}

Eigen::Vector3d headingForward(double yawDeg) {
  const double h = yawDeg * kDegToRad;
  return {std::cos(h), 0.0, std::sin(h)};
}

Eigen::Vector3d headingRight(double yawDeg) {
  const double h = yawDeg * kDegToRad;
  return {-std::sin(h), 0.0, std::cos(h)};
}

Eigen::Vector3d lookDirection(double yawDeg, double pitchDeg) {
  const double h = yawDeg * kDegToRad, p = pitchDeg * kDegToRad;
  return {std::cos(p) * std::cos(h), std::sin(p), std::cos(p) * std::sin(h)};
}

DesiredPose firstPersonPose(const Eigen::Vector3d& player, double yawDeg, double pitchDeg,
                            const Eigen::Vector3d& offset) {
  DesiredPose d;
  d.position = player + offset.x() * headingForward(yawDeg) + Eigen::Vector3d(0, offset.y(), 0) +
               offset.z() * headingRight(yawDeg);
  d.yawDeg = yawDeg;
  d.pitchDeg = clamp(pitchDeg, -kPitchLimitDeg, kPitchLimitDeg);
  return d;
}

DesiredPose thirdPersonPose(const Eigen::Vector3d& player, double yawDeg, double angleDeg,
                            double distance) {
  const double h = yawDeg * kDegToRad, a = angleDeg * kDegToRad;
  DesiredPose d;
  d.position = player + distance * Eigen::Vector3d(-std::cos(a) * std::cos(h), std::sin(a),
                                                   -std::cos(a) * std::sin(h));
  d.yawDeg = yawDeg;
  d.pitchDeg = clamp(-angleDeg, -kPitchLimitDeg, kPitchLimitDeg);
  return d;
}

DesiredPose isometricPose(const Eigen::Vector3d& player, const Eigen::Vector3d& lookDir,
                          double distance, double currentYawDeg) {
  assert(std::abs(lookDir.norm() - 1.0) < 1e-6 && "isometricPose needs a unit look direction");
  DesiredPose d;
  d.position = player - distance * lookDir;
  const double horizontal = std::sqrt(lookDir.x() * lookDir.x() + lookDir.z() * lookDir.z());
  d.yawDeg =
      horizontal > kHorizontalEpsilon
          ? nearestEquivalent(std::atan2(lookDir.z(), lookDir.x()) * kRadToDeg, currentYawDeg)
          : currentYawDeg;
  d.pitchDeg =
      clamp(std::asin(clamp(lookDir.y(), -1.0, 1.0)) * kRadToDeg, -kPitchLimitDeg, kPitchLimitDeg);
  return d;
}

}  // namespace gamecam::detail
