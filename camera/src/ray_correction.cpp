// Ray publication and ray-hit corrections of the desired position.
#include "ray_correction.h"

#include <algorithm>

namespace gamecam::detail {

RayD thirdPersonRay(const Eigen::Vector3d& player, const Eigen::Vector3d& desired) {
  RayD r;
  r.position = player;
  const Eigen::Vector3d d = desired - player;
  const double length = d.norm();
  if (length > 1e-9) {
    r.direction = d / length;
    r.maxT = length;
  }
  return r;
}

RayD isometricRay(const Eigen::Vector3d& desired, const Eigen::Vector3d& lookDir,
                  double clearance) {
  RayD r;
  r.position = desired;
  r.direction = lookDir;
  r.maxT = clearance;
  return r;
}

Eigen::Vector3d correctThirdPerson(const RayD& ray, double t, double margin) {
  return ray.position + ray.direction * std::max(0.0, t - margin);
}

Eigen::Vector3d correctIsometric(const Eigen::Vector3d& desired, const Eigen::Vector3d& lookDir,
                                 double maxT, double t) {
  return desired - lookDir * (maxT - t);
}

}  // namespace gamecam::detail
