// Penalty force of a reported bounding-sphere contact.
#include "collision_response.h"

namespace gamecam::detail {

Eigen::Vector3d penaltyForce(const Eigen::Vector3d& avgCollisionPoint,
                             const Eigen::Vector3d& substepPosition, double radius,
                             double penaltyStiffness) {
  if (!(radius > 0.0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d toContact = avgCollisionPoint - substepPosition;
  const double distance = toContact.norm();
  if (distance <= 1e-6 * radius || distance >= radius) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d direction = toContact / distance;
  return -direction * ((radius - distance) * penaltyStiffness / radius);
}

}  // namespace gamecam::detail
