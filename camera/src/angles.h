// Angle helpers in degrees: wrapping differences, nearest 360-degree equivalents,
// dropping whole turns. The camera state itself is never wrapped.
#pragma once

#include <cmath>

namespace gamecam::detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

/// An angle difference wrapped to [-180, 180), degrees.
inline double wrap180(double deg) {
  if (deg >= -180.0 && deg < 180.0) return deg;  // the common case, no fmod
  // one turn out (a candidate 180 degrees round): what fmod gives, without it (x - 360 and
  // x + 360 are exact there)
  const double x = deg + 180.0;
  if (x >= 360.0 && x < 720.0) return (x - 360.0) - 180.0;
  if (x > -360.0 && x < 0.0) return (x + 360.0) - 180.0;
  double a = std::fmod(x, 360.0);
  if (a < 0.0) a += 360.0;
  return a - 180.0;
}

/// The 360-degree equivalent of `deg` nearest to `reference` (the short way).
inline double nearestEquivalent(double deg, double reference) {
  return reference + wrap180(deg - reference);
}

/// An error with whole turns dropped but the sign kept: |result| < 360.
inline double dropWholeTurns(double deg) {
  return (deg > -360.0 && deg < 360.0) ? deg : std::fmod(deg, 360.0);
}

inline double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

}  // namespace gamecam::detail
