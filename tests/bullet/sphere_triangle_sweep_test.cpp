// SweepSphereTriangle: hand-worked touches of the face, an edge and a vertex, the misses, a
// sphere touching at the start, and 20,000 seeded random sweeps against a brute-force search
// of the distance along the motion (ClosestPointOnTriangle at each t).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <gamecam/bullet/closest_point_on_triangle.h>
#include <gamecam/bullet/sphere_triangle_sweep.h>

namespace gamecam::bullet {
namespace {

using V = Eigen::Vector3d;

// a triangle in the plane x = -5 around the x axis
const V kFaceA(-5, -3, -3), kFaceB(-5, -3, 3), kFaceC(-5, 4, 0);

TEST(SweepSphereTriangle, TouchesTheFaceWhereTheCentreIsARadiusFromItsPlane) {
  // from the origin along -x by 8 m, r 0.3: the centre reaches x = -4.7 at t = 4.7 / 8
  const auto hit = SweepSphereTriangle(V(0, 0, 0), V(-8, 0, 0), 0.3, kFaceA, kFaceB, kFaceC);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 0.5875, 1e-12);
  EXPECT_TRUE(hit->point.isApprox(V(-5, 0, 0), 1e-12));
  // from behind the face (either side counts)
  const auto back = SweepSphereTriangle(V(-10, 0, 0), V(8, 0, 0), 0.3, kFaceA, kFaceB, kFaceC);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->t, 4.7 / 8.0, 1e-12);
}

TEST(SweepSphereTriangle, TouchesAnEdgeWhenThePlanePointIsOutside) {
  // the triangle lies above y = 1; the centre moves along the x axis: its plane point at
  // x = -5 + 1.25 is (-5, 0, 0), outside, so the edge y = 1 (along z) is touched first where
  // (x + 5)^2 + 1^2 = 1.25^2: x = -4.25, t = 4.25 / 8
  const auto hit =
      SweepSphereTriangle(V(0, 0, 0), V(-8, 0, 0), 1.25, V(-5, 1, -3), V(-5, 1, 3), V(-5, 4, 0));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.25 / 8.0, 1e-12);
  EXPECT_TRUE(hit->point.isApprox(V(-5, 1, 0), 1e-12));
}

TEST(SweepSphereTriangle, TouchesAVertexWhenNoEdgeComesNearer) {
  // the lowest corner (-5, 1, 0) is the nearest point to the x axis; its edges rise from it:
  // (x + 5)^2 + 1 = 1.25^2 again, x = -4.25
  const auto hit =
      SweepSphereTriangle(V(0, 0, 0), V(-8, 0, 0), 1.25, V(-5, 1, 0), V(-5, 3, 1), V(-5, 3, -1));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.25 / 8.0, 1e-12);
  EXPECT_TRUE(hit->point.isApprox(V(-5, 1, 0), 1e-12));
}

TEST(SweepSphereTriangle, MissesWhatItDoesNotReachOrPassesBy) {
  // stops 0.1 m short of the face
  EXPECT_FALSE(SweepSphereTriangle(V(0, 0, 0), V(-4.6, 0, 0), 0.3, kFaceA, kFaceB, kFaceC));
  // moving away, and parallel to its plane
  EXPECT_FALSE(SweepSphereTriangle(V(0, 0, 0), V(8, 0, 0), 0.3, kFaceA, kFaceB, kFaceC));
  EXPECT_FALSE(SweepSphereTriangle(V(0, 0, 0), V(0, 0, 8), 0.3, kFaceA, kFaceB, kFaceC));
  // passing 1.2 m below the edge y = 1 with r 1.1
  EXPECT_FALSE(
      SweepSphereTriangle(V(0, -0.2, 0), V(-8, 0, 0), 1.1, V(-5, 1, -3), V(-5, 1, 3), V(-5, 4, 0)));
}

TEST(SweepSphereTriangle, ASphereTouchingAtTheStartTouchesAtZero) {
  const auto face = SweepSphereTriangle(V(-4.8, 0, 0), V(0, 0, 3), 0.3, kFaceA, kFaceB, kFaceC);
  ASSERT_TRUE(face);
  EXPECT_EQ(face->t, 0.0);
  EXPECT_TRUE(face->point.isApprox(V(-5, 0, 0), 1e-12));
  // overlapping only the edge y = 1, moving away
  const auto edge =
      SweepSphereTriangle(V(-5, 0.5, 0), V(0, -3, 0), 0.6, V(-5, 1, -3), V(-5, 1, 3), V(-5, 4, 0));
  ASSERT_TRUE(edge);
  EXPECT_EQ(edge->t, 0.0);
  EXPECT_TRUE(edge->point.isApprox(V(-5, 1, 0), 1e-12));
}

TEST(SweepSphereTriangle, DegenerateTrianglesAreTheirEdges) {
  // a triangle collapsed onto the segment (-5, -1, 0)-(-5, 1, 0): touched as a segment
  const auto hit =
      SweepSphereTriangle(V(0, 0, 0), V(-8, 0, 0), 0.5, V(-5, -1, 0), V(-5, 1, 0), V(-5, 0, 0));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.5 / 8.0, 1e-12);
}

// The distance from the centre at t to the triangle is convex in t: the first touch is found by
// minimising it (ternary search) and then bisecting the falling part.
double DistanceAt(double t, const V& from, const V& motion, const V& a, const V& b, const V& c) {
  const V centre = from + motion * t;
  return (ClosestPointOnTriangle(centre, a, b, c) - centre).norm();
}

std::optional<double> BruteForceTouch(const V& from, const V& motion, double r, const V& a,
                                      const V& b, const V& c) {
  if (DistanceAt(0, from, motion, a, b, c) <= r) return 0.0;
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (DistanceAt(m1, from, motion, a, b, c) < DistanceAt(m2, from, motion, a, b, c)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  double bottom = 0.5 * (lo + hi);
  if (DistanceAt(bottom, from, motion, a, b, c) > r) return std::nullopt;
  double out = 0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (out + bottom);
    (DistanceAt(mid, from, motion, a, b, c) > r ? out : bottom) = mid;
  }
  return bottom;
}

TEST(SweepSphereTriangle, AgreesWithABruteForceSearchOnRandomSweeps) {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> box(-2, 2), start(-4, 4), move(-6, 6), radius(0.05, 1.5);
  int touched = 0, missed = 0;
  for (int i = 0; i < 20000; ++i) {
    const V a(box(rng), box(rng), box(rng)), b(box(rng), box(rng), box(rng)),
        c(box(rng), box(rng), box(rng));
    const V from(start(rng), start(rng), start(rng)), motion(move(rng), move(rng), move(rng));
    const double r = radius(rng);
    const auto hit = SweepSphereTriangle(from, motion, r, a, b, c);
    const auto expected = BruteForceTouch(from, motion, r, a, b, c);
    // grazing cases (the distance's minimum within 1e-9 of r) may go either way
    const double closest = expected ? 0.0 : DistanceAt(0.5, from, motion, a, b, c);
    ASSERT_EQ(bool(hit), bool(expected)) << "sweep " << i << ": r " << r << " closest " << closest;
    if (!hit) {
      ++missed;
      continue;
    }
    ++touched;
    ASSERT_NEAR(hit->t, *expected, 1e-7) << "sweep " << i;
    const V centre = from + motion * hit->t;
    EXPECT_NEAR((hit->point - centre).norm(),
                std::min(r, DistanceAt(hit->t, from, motion, a, b, c)), 1e-7)
        << "sweep " << i;
    EXPECT_LT((ClosestPointOnTriangle(centre, a, b, c) - hit->point).norm(), 1e-5) << "sweep " << i;
  }
  EXPECT_GT(touched, 1500);
  EXPECT_GT(missed, 1500);
}

}  // namespace
}  // namespace gamecam::bullet
