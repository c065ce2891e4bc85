// The ray stage: publish the active mode's ray, correct the desired position by its hit.
#include "ray_stage.h"

#include "control_routines.h"

namespace gamecam::detail {

void RayStage::report(double t) {
  pending_ = t > 0.0;  // t <= 0: no hit
  t_ = t;
}

bool RayStage::applies(CamMode mode) const {
  return mode_ == mode && mode != CamMode::FirstPerson && ray_.maxT > 0.0 && t_ < ray_.maxT;
}

void RayStage::correct(const Frame& frame, const Eigen::Vector3d& newDesired, const RaySettings& s,
                       const Eigen::Vector3d& icLookDir, Target& target, std::uint64_t& ignored) {
  if (!pending_) return;
  pending_ = false;
  if (!applies(frame.mode)) {
    ++ignored;
    return;
  }
  if (frame.mode == CamMode::ThirdPerson) {
    target.from.position = correctThirdPerson(ray_, t_, s.margin);
    const RayD now = thirdPersonRay(frame.player, newDesired);
    if (t_ < now.maxT) target.to.position = correctThirdPerson(now, t_, s.margin);
  } else {
    target.from.position = correctIsometric(target.from.position, icLookDir, ray_.maxT, t_);
    target.to.position = correctIsometric(newDesired, icLookDir, s.icClearance, t_);
  }
}

void RayStage::publish(bool enabled, CamMode mode, const Eigen::Vector3d& player,
                       const Pose& uncorrected, const Eigen::Vector3d& icLookDir,
                       const RaySettings& s) {
  mode_ = mode;
  if (!enabled || mode == CamMode::FirstPerson) {
    ray_.position = uncorrected.position;
    ray_.direction = lookDirection(uncorrected.yawDeg, uncorrected.pitchDeg);
    ray_.maxT = 0.0;
  } else if (mode == CamMode::ThirdPerson) {
    ray_ = thirdPersonRay(player, uncorrected.position);
  } else {
    ray_ = isometricRay(uncorrected.position, icLookDir, s.icClearance);
  }
}

}  // namespace gamecam::detail
