// IntersectRayTriangle: Moller-Trumbore ray/triangle intersection in double precision, the
// exact test behind the adapter's ray casts (and the demo's ground truth).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gamecam::bullet {

/// Whether o + t d meets triangle (a, b, c) (either side); then `t` (in units of |d|) and
/// `div` = dot(d x (c - a), b - a) (its sign tells the side: < 0 where d enters along the
/// counter-clockwise normal (b - a) x (c - a)). `slack` widens the barycentric tests so a ray
/// through an edge shared by two triangles cannot slip between them (0: exact).
inline bool IntersectRayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                 const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Vector3d& c, double slack, double* t, double* div) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d s1 = d.cross(e2);
  const double divisor = s1.dot(e1);
  if (divisor == 0 || !std::isfinite(divisor)) return false;
  const double inv = 1.0 / divisor;
  const Eigen::Vector3d s = o - a;
  const double b1 = s.dot(s1) * inv;
  if (b1 < -slack || b1 > 1 + slack) return false;
  const Eigen::Vector3d s2 = s.cross(e1);
  const double b2 = d.dot(s2) * inv;
  if (b2 < -slack || b1 + b2 > 1 + slack) return false;
  *t = e2.dot(s2) * inv;
  *div = divisor;
  return true;
}

/// The slack the closest-hit ray casts use (a relative 1e-9 of the triangle's extent).
inline constexpr double kRayEdgeSlack = 1e-9;

}  // namespace gamecam::bullet
