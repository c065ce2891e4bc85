// The intersection ray each control routine publishes (eqs. 4.1-4.3, 4.5-4.7)
// and how a reported hit corrects the desired position (eqs. 4.4, 4.8).
#pragma once

#include <Eigen/Core>

namespace gamecam::detail {

struct RayD {
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Vector3d direction{1, 0, 0};
  double maxT = 0.0;
};

/// Third person: from the player to the desired position (eqs. 4.1-4.3).
RayD thirdPersonRay(const Eigen::Vector3d& player, const Eigen::Vector3d& desired);
/// Isometric: from the desired position along L for the clearance (eqs. 4.5-4.7).
RayD isometricRay(const Eigen::Vector3d& desired, const Eigen::Vector3d& lookDir, double clearance);

/// Eq. 4.4 with a margin: P_ray + D_ray * max(0, t - margin).
Eigen::Vector3d correctThirdPerson(const RayD& ray, double t, double margin);
/// Eq. 4.8: P_des - L * (maxT - t): the camera backs off along its look direction.
Eigen::Vector3d correctIsometric(const Eigen::Vector3d& desired, const Eigen::Vector3d& lookDir,
                                 double maxT, double t);

}  // namespace gamecam::detail
