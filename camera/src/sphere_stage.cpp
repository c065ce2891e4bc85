// The sphere stage: one pending contact report, turned into the penalty force.
#include "sphere_stage.h"

#include "collision_response.h"

namespace gamecam::detail {

void SphereStage::report(const Eigen::Vector3d& avgCollisionPoint,
                         const Eigen::Vector3d& substepPosition) {
  pending_ = true;
  avg_ = avgCollisionPoint;
  substep_ = substepPosition;
}

Eigen::Vector3d SphereStage::takePenalty(const SphereSettings& s) {
  if (!pending_) return Eigen::Vector3d::Zero();
  pending_ = false;
  return penaltyForce(avg_, substep_, s.radius, s.penaltyStiffness);
}

}  // namespace gamecam::detail
