// SweepSphereTriangle: when a moving sphere first touches a triangle (its face, an edge or a
// vertex; either side), exactly, in double precision (Ericson, "Real-Time Collision Detection",
// 2005, section 5.5.7; Fauerby, "Improved Collision detection and Response", 2003): the exact
// test behind the adapter's sphere sweeps against concave shapes.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace gamecam::bullet {

/// The first touch of a sweep: `t` in [0, 1] of the motion, and the triangle's point touched
/// (m, the same space as the inputs).
struct TriangleTouch {
  double t = 0.0;
  Eigen::Vector3d point{0, 0, 0};
};

/// The first t in [0, 1] at which the sphere of `radius` (m) centred at from + t * motion is
/// within `radius` of triangle (a, b, c); nullopt when it stays further away over the whole
/// motion. A sphere already touching at `from` gives t = 0 (with the nearest point of the
/// face, or of the edge or vertex it overlaps). Degenerate (zero-area) triangles are their
/// edges and vertices.
std::optional<TriangleTouch> SweepSphereTriangle(const Eigen::Vector3d& from,
                                                 const Eigen::Vector3d& motion, double radius,
                                                 const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                 const Eigen::Vector3d& c);

}  // namespace gamecam::bullet
