// The thesis's ray correction as a stage of the camera (4.4, 4.8): publishes the intersection
// ray of the active mode and moves the desired position to a reported hit.
#pragma once

#include "camera_state.h"
#include "gamecam/camera_settings.h"
#include "ray_correction.h"

namespace gamecam::detail {

class RayStage {
 public:
  /// The ray to test; maxT == 0 when there is nothing to test.
  const RayD& ray() const { return ray_; }
  /// Takes a hit report t (> 0, finite; t <= 0 clears a pending hit).
  void report(double t);

  /// Applies a pending hit to both ends of the target (the previous desired pose with the ray
  /// it was tested on, the new one with the ray it would publish); `newDesired` is the new
  /// uncorrected desired position. Counts a report it cannot use in `ignored`.
  void correct(const Frame& frame, const Eigen::Vector3d& newDesired, const RaySettings& settings,
               const Eigen::Vector3d& icLookDir, Target& target, std::uint64_t& ignored);

  /// Publishes the ray of `mode` for the uncorrected desired pose (nothing when `enabled` is
  /// false or in first person).
  void publish(bool enabled, CamMode mode, const Eigen::Vector3d& player, const Pose& uncorrected,
               const Eigen::Vector3d& icLookDir, const RaySettings& settings);

  void reset() { pending_ = false; }

 private:
  bool applies(CamMode mode) const;

  RayD ray_;
  CamMode mode_ = CamMode::ThirdPerson;  // of the published ray
  bool pending_ = false;
  double t_ = 0.0;
};

}  // namespace gamecam::detail
