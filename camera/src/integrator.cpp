// Servo forces and leap-frog sub-steps of the camera's body.
#include "integrator.h"

#include <cmath>

#include "control_routines.h"
#include "leapfrog.h"
#include "servo.h"

namespace gamecam::detail {

StepCoefficients stepCoefficients(const CameraSettings& s, double h, double orientationStiffness) {
  StepCoefficients c;
  const bool exact = s.exactForceImpulse;
  c.h = h;
  c.kPos = double(s.positionStiffness) * s.stiffnessScale;
  const bool aim = orientationStiffness > 0.0;
  c.kYaw = (aim ? orientationStiffness : double(s.yawStiffness)) * s.stiffnessScale;
  c.kPitch = (aim ? orientationStiffness : double(s.pitchStiffness)) * s.stiffnessScale;
  const double cPos = frictionFor(c.kPos, s.dampingRatio);
  const double cYaw = frictionFor(c.kYaw, s.dampingRatio);
  const double cPitch = frictionFor(c.kPitch, s.dampingRatio);
  c.decayPos = std::exp(-cPos * h);
  c.decayYaw = std::exp(-cYaw * h);
  c.decayPitch = std::exp(-cPitch * h);
  c.gPos = forceImpulse(cPos, h, exact);
  c.gYaw = forceImpulse(cYaw, h, exact);
  c.gPitch = forceImpulse(cPitch, h, exact);
  return c;
}

void integrateSubstep(Body& b, const StepCoefficients& c, const Pose& target,
                      const Eigen::Vector3d& extraForce) {
  const Eigen::Vector3d force = positionForce(c.kPos, target.position, b.position) + extraForce;
  leapfrogStep(b.position, b.velocity, force, c.decayPos, c.gPos, c.h);
  leapfrogStep(b.yaw, b.yawVelocity, yawForce(c.kYaw, target.yawDeg, b.yaw), c.decayYaw, c.gYaw,
               c.h);
  leapfrogStep(b.pitch, b.pitchVelocity, pitchForce(c.kPitch, target.pitchDeg, b.pitch),
               c.decayPitch, c.gPitch, c.h);
  if (b.pitch > kPitchLimitDeg || b.pitch < -kPitchLimitDeg) {
    b.pitch = clamp(b.pitch, -kPitchLimitDeg, kPitchLimitDeg);
    b.pitchVelocity = 0.0;
  }
}

void springSubstep(Eigen::Vector3d& position, Eigen::Vector3d& velocity, const StepCoefficients& c,
                   const Eigen::Vector3d& target) {
  leapfrogStep(position, velocity, positionForce(c.kPos, target, position), c.decayPos, c.gPos,
               c.h);
}

Body predictedBody(const Body& body, const StepCoefficients& c, const Eigen::Vector3d& target,
                   int substeps) {
  Body b = body;
  for (int i = 0; i < substeps; ++i) springSubstep(b.position, b.velocity, c, target);
  return b;
}

}  // namespace gamecam::detail
