// The servo and the leap-frog integration of the 5-DoF body over one sub-step (thesis
// 3.5.1-3.5.2): spring forces towards the target pose plus an external force, velocity
// friction c = 2 zeta sqrt(k), the pitch held within its limit.
#pragma once

#include <Eigen/Core>

#include "camera_state.h"
#include "gamecam/camera_settings.h"

namespace gamecam::detail {

/// The integrator's coefficients for one sub-step length h (s): stiffnesses k (1/s^2), the
/// velocity decay exp(-c h) and the force impulse g (s) of each degree of freedom.
struct StepCoefficients {
  double h = -1.0;
  double kPos = 0, kYaw = 0, kPitch = 0;
  double decayPos = 0, decayYaw = 0, decayPitch = 0;
  double gPos = 0, gYaw = 0, gPitch = 0;
};

/// The coefficients of `settings` for sub-steps of h seconds; with `orientationStiffness` > 0
/// (1/s^2, before stiffnessScale) the yaw and pitch springs take that stiffness instead.
StepCoefficients stepCoefficients(const CameraSettings& settings, double h,
                                  double orientationStiffness = 0.0);

/// One leap-frog sub-step of `body` towards `target` with `extraForce` (m/s^2) added to the
/// position's spring force; the pitch is clamped to +-89.9 deg (its velocity zeroed there).
void integrateSubstep(Body& body, const StepCoefficients& c, const Pose& target,
                      const Eigen::Vector3d& extraForce);

/// One leap-frog sub-step of the position alone (`position`, m; `velocity`, m/s) towards
/// `target` (m), no extra force.
void springSubstep(Eigen::Vector3d& position, Eigen::Vector3d& velocity, const StepCoefficients& c,
                   const Eigen::Vector3d& target);

/// The position and velocity after `substeps` more sub-steps towards `target` held still (no
/// extra force; the orientation left as it is).
Body predictedBody(const Body& body, const StepCoefficients& c, const Eigen::Vector3d& target,
                   int substeps);

}  // namespace gamecam::detail
