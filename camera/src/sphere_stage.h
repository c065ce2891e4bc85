// The thesis's bounding sphere as a stage of the camera (4.4, eqs. 4.9-4.13): a reported
// contact becomes a penalty force on the camera's position for one update.
#pragma once

#include <Eigen/Core>

#include "gamecam/camera_settings.h"

namespace gamecam::detail {

class SphereStage {
 public:
  /// Takes a contact report: C_avg and the sub-step centre P_sub where it was found, m.
  void report(const Eigen::Vector3d& avgCollisionPoint, const Eigen::Vector3d& substepPosition);
  /// The penalty force of the pending report (zero without one), m/s^2; consumes the report.
  Eigen::Vector3d takePenalty(const SphereSettings& settings);
  void reset() { pending_ = false; }

 private:
  bool pending_ = false;
  Eigen::Vector3d avg_{0, 0, 0};
  Eigen::Vector3d substep_{0, 0, 0};
};

}  // namespace gamecam::detail
