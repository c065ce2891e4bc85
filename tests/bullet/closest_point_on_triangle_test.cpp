// ClosestPointOnTriangle in each Voronoi region of a triangle, and on degenerate triangles.
#include <gtest/gtest.h>

#include <gamecam/bullet/closest_point_on_triangle.h>

namespace gamecam::bullet {
namespace {

using V = Eigen::Vector3d;

const V kA(0, 0, 0), kB(4, 0, 0), kC(0, 3, 0);

void ExpectClosest(const V& p, const V& expected) {
  const V q = ClosestPointOnTriangle(p, kA, kB, kC);
  EXPECT_TRUE(q.isApprox(expected, 1e-12) || (q - expected).norm() < 1e-12)
      << "p " << p.transpose() << " -> " << q.transpose() << ", expected " << expected.transpose();
}

TEST(ClosestPointOnTriangle, ProjectsOntoTheFaceFromAbove) {
  ExpectClosest(V(1, 1, 5), V(1, 1, 0));
  ExpectClosest(V(1, 1, -2), V(1, 1, 0));
}

TEST(ClosestPointOnTriangle, SnapsToEachVertexInItsRegion) {
  ExpectClosest(V(-1, -1, 1), kA);
  ExpectClosest(V(6, -1, 0), kB);
  ExpectClosest(V(-1, 5, 2), kC);
}

TEST(ClosestPointOnTriangle, ProjectsOntoEachEdgeInItsRegion) {
  ExpectClosest(V(2, -3, 1), V(2, 0, 0));  // AB
  ExpectClosest(V(-2, 1, 0), V(0, 1, 0));  // AC
  // BC: from (4, 0) to (0, 3); the point (4, 3) projects to (1.44 * 4 / 3 ...) = (2.56, 1.08).
  ExpectClosest(V(4, 3, 0), V(2.56, 1.08, 0));
}

TEST(ClosestPointOnTriangle, HandlesDegenerateTriangles) {
  // All three on a line: the nearest point of the segment.
  const V q = ClosestPointOnTriangle(V(1, 1, 0), V(0, 0, 0), V(2, 0, 0), V(4, 0, 0));
  EXPECT_TRUE(q.isApprox(V(1, 0, 0)));
  const V point = ClosestPointOnTriangle(V(1, 1, 1), V(2, 2, 2), V(2, 2, 2), V(2, 2, 2));
  EXPECT_TRUE(point.isApprox(V(2, 2, 2)));
}

}  // namespace
}  // namespace gamecam::bullet
