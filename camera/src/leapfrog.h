// Leap-frog integration with velocity friction (thesis 3.5.2, errata fixed):
//   v(i+1/2) = v(i-1/2) * exp(-c h) + F * g,   x(i+1) = x(i) + v(i+1/2) h,
// with the force's impulse g = h (the design page's literal form) or
// g = (1 - exp(-c h)) / c (the force integrated exactly under the friction over
// the step; equal to h to first order in c h). With g = h the steady lag behind
// a moving target is V (1 - exp(-c h)) / (k h) ~ V (c/k - 2 zeta^2 h): it depends
// on the sub-step, so 144 Hz (h = 3.47 ms) drifts ~1 cm from 240 Hz (4.17 ms) at
// 5 m/s. With the exact impulse the lag is V c / k for every h.
#pragma once

#include <cassert>
#include <cmath>

namespace gamecam::detail {

/// One step of length h (s) for one degree of freedom (scalar or Eigen vector).
/// `decay` is exp(-c h) for the velocity friction c (1/s) and `impulse` the force's
/// weight g (s), both precomputed per step size.
template <typename T>
inline void leapfrogStep(T& x, T& v, const T& force, double decay, double impulse, double h) {
  v = v * decay + force * impulse;
  x = x + v * h;
}

/// The force's weight g over a step: exactly (1 - exp(-c h)) / c, or h when
/// `exact` is false (or c = 0).
inline double forceImpulse(double friction, double h, bool exact) {
  if (!exact || friction * h < 1e-12) return h;
  return -std::expm1(-friction * h) / friction;
}

/// The number of equal sub-steps no longer than maxSubstep covering dt.
inline int substepCount(double dt, double maxSubstep) {
  assert(dt > 0.0 && maxSubstep > 0.0 && "substepCount needs positive times");
  const double n = std::ceil(dt / maxSubstep - 1e-9);
  return n < 1.0 ? 1 : static_cast<int>(n);
}

}  // namespace gamecam::detail
