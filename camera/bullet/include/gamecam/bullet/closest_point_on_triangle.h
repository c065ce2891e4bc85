// ClosestPointOnTriangle: the point of a triangle nearest to a query point (Ericson,
// "Real-Time Collision Detection", 2005, section 5.1.5), by Voronoi regions, no division
// by zero for degenerate triangles.
#pragma once

#include <Eigen/Core>

namespace gamecam::bullet {

/// The point of triangle (a, b, c) nearest to p. Exact for every region (vertex, edge, face);
/// degenerate (zero-area) triangles give the nearest point of their edges.
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace gamecam::bullet
