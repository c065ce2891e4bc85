// The swept-sphere line of sight's equations with numbers worked by hand: sweep hits, the
// desired-distance hysteresis, the limit along the line, the free capsules and their clamp,
// the velocity after a clamp, the pivot's slerp and smoothstep, the near-plane sphere.
#include "line_of_sight.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gamecam {
namespace {

using detail::DistanceLimit;
using detail::FreeCapsule;
using detail::kNoLimit;
using detail::SweepD;

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, tol) << actual.transpose();
}

TEST(Sweep, HasTheLengthOfItsCentresPath) {
  EXPECT_DOUBLE_EQ(detail::sweepLength(SweepD{{1, 2, 3}, {4, 6, 3}, 0.3}), 5.0);  // 3-4-5
}

TEST(Sweep, CountsAContactOnlyBelowItsLengthBeyondFloatRounding) {
  EXPECT_TRUE(detail::sweepHit(4.9, 5.0));
  EXPECT_FALSE(detail::sweepHit(5.0, 5.0));      // the length itself: clear
  EXPECT_FALSE(detail::sweepHit(4.99995, 5.0));  // within 0.1 mm: a rounded "clear"
  EXPECT_TRUE(detail::sweepHit(4.9998, 5.0));
  // 1000 m: the tolerance is 1e-6 of the length, 1 mm
  EXPECT_FALSE(detail::sweepHit(999.9995, 1000.0));
  EXPECT_TRUE(detail::sweepHit(999.998, 1000.0));
}

// releaseDelay 0.4 s, releaseRate 4 m/s, full distance 8 m in all of these.
DistanceLimit step(DistanceLimit d, double allowed, double dt) {
  return detail::updatedDistanceLimit(d, allowed, 8.0, dt, 0.4, 4.0);
}

TEST(DistanceLimit, StaysFreeWhileTheSweepIsClear) {
  const DistanceLimit d = step({kNoLimit, 0.0}, kNoLimit, 0.1);
  EXPECT_EQ(d.limit, kNoLimit);
}

TEST(DistanceLimit, PullsInAtOnceToAContact) {
  DistanceLimit d = step({kNoLimit, 0.0}, 3.0, 0.1);
  EXPECT_DOUBLE_EQ(d.limit, 3.0);
  EXPECT_DOUBLE_EQ(d.heldFor, 0.0);
  d = step({3.0, 0.3}, 2.5, 0.1);  // a nearer contact pulls further in and restarts the hold
  EXPECT_DOUBLE_EQ(d.limit, 2.5);
  EXPECT_DOUBLE_EQ(d.heldFor, 0.0);
  d = step({3.0, 0.3}, 3.0, 0.1);  // a contact still at the limit restarts the hold too
  EXPECT_DOUBLE_EQ(d.limit, 3.0);
  EXPECT_DOUBLE_EQ(d.heldFor, 0.0);
}

TEST(DistanceLimit, HoldsForTheDelayThenReleasesAtTheRate) {
  DistanceLimit d = step({3.0, 0.2}, kNoLimit, 0.1);  // held 0.3 s < 0.4 s
  EXPECT_DOUBLE_EQ(d.limit, 3.0);
  EXPECT_NEAR(d.heldFor, 0.3, 1e-12);
  d = step({3.0, 0.35}, kNoLimit, 0.1);  // held 0.45 s: 3 + 4 m/s * 0.1 s
  EXPECT_NEAR(d.limit, 3.4, 1e-12);
}

TEST(DistanceLimit, ReleasesNoFurtherThanTheReportedContact) {
  const DistanceLimit d = step({3.0, 0.5}, 3.2, 0.1);  // min(3.4, 3.2)
  EXPECT_DOUBLE_EQ(d.limit, 3.2);
}

TEST(DistanceLimit, IsLiftedOnceTheReleaseReachesTheFullDistanceWithAClearSweep) {
  EXPECT_EQ(step({7.8, 1.0}, kNoLimit, 0.1).limit, kNoLimit);      // 8.2 >= 8
  EXPECT_NEAR(step({7.5, 1.0}, kNoLimit, 0.1).limit, 7.9, 1e-12);  // 7.9 < 8: still limited
  EXPECT_DOUBLE_EQ(step({7.8, 1.0}, 7.9, 0.1).limit, 7.9);         // a contact: never lifted
}

TEST(LimitAlongLine, ShortensTheDesiredOffsetToTheLimit) {
  const Eigen::Vector3d focus(0, 0, 0), desired(0, 6, 8);  // 10 m away
  expectNear(detail::limitAlongLine(focus, desired, 5.0), {0, 3, 4}, 1e-12);
  expectNear(detail::limitAlongLine(focus, desired, 12.0), desired, 0.0);
  expectNear(detail::limitAlongLine(focus, desired, kNoLimit), desired, 0.0);
  expectNear(detail::limitAlongLine(focus, desired, 0.0), focus, 1e-12);
  expectNear(detail::limitAlongLine(focus, desired, -1.0), focus, 1e-12);  // never behind
}

TEST(Capsule, ClampsAPointOutsideToItsNearestPoint) {
  const Eigen::Vector3d a(0, 0, 0), b(10, 0, 0);
  expectNear(detail::clampIntoCapsule({5, 0.3, 0}, a, b, 0.5), {5, 0.3, 0}, 0.0);    // inside
  expectNear(detail::clampIntoCapsule({5, 2, 0}, a, b, 0.5), {5, 0.5, 0}, 1e-12);    // side
  expectNear(detail::clampIntoCapsule({12, 0, 0}, a, b, 0.5), {10.5, 0, 0}, 1e-12);  // end cap
  // behind the start: (-3, 4) is 5 m from a, pulled to 0.5 m: (-0.3, 0.4)
  expectNear(detail::clampIntoCapsule({-3, 4, 0}, a, b, 0.5), {-0.3, 0.4, 0}, 1e-12);
  // a degenerate capsule is a sphere
  expectNear(detail::clampIntoCapsule({0, 0, 2}, a, a, 0.5), {0, 0, 0.5}, 1e-12);
}

TEST(Capsule, OfAReportedSweepEndsAtTheFirstContactWithTheRadiusLessTheNearSphere) {
  const SweepD sweep{{0, 0, 0}, {10, 0, 0}, 0.3};
  FreeCapsule c = detail::freeCapsule(sweep, 4.0, 0.138);
  expectNear(c.a, {0, 0, 0}, 0.0);
  expectNear(c.b, {4, 0, 0}, 1e-12);
  EXPECT_NEAR(c.radius, 0.162, 1e-12);
  c = detail::freeCapsule(sweep, 10.0, 0.138);  // clear: the whole sweep
  expectNear(c.b, {10, 0, 0}, 0.0);
  EXPECT_DOUBLE_EQ(detail::freeCapsule(sweep, 4.0, 0.5).radius, 0.0);  // never negative
}

TEST(Capsule, UnionKeepsAPointInAnyAndOtherwiseTakesTheNearest) {
  const FreeCapsule c[2] = {{{0, 0, 0}, {10, 0, 0}, 0.1}, {{0, 0, 0}, {0, 0, 10}, 0.1}};
  expectNear(detail::clampIntoCapsules({0, 0, 5}, c, 2), {0, 0, 5}, 0.0);      // in the second
  expectNear(detail::clampIntoCapsules({4, 0, 1}, c, 2), {4, 0, 0.1}, 1e-12);  // nearer: 1st
  expectNear(detail::clampIntoCapsules({1, 0, 4}, c, 2), {0.1, 0, 4}, 1e-12);  // nearer: 2nd
  expectNear(detail::clampIntoCapsules({7, 7, 7}, c, 0), {7, 7, 7}, 0.0);      // no capsules
}

TEST(VelocityAfterClamp, LosesOnlyTheComponentThatPushedOut) {
  const Eigen::Vector3d before(12, 0, 0), after(10.5, 0, 0);  // pushed out along +X
  expectNear(detail::velocityAfterClamp({3, 2, 0}, before, after), {0, 2, 0}, 1e-12);
  expectNear(detail::velocityAfterClamp({-3, 2, 0}, before, after), {-3, 2, 0}, 0.0);  // inward
  expectNear(detail::velocityAfterClamp({3, 2, 0}, after, after), {3, 2, 0}, 0.0);     // no clamp
}

TEST(Slerp, TurnsAlongTheGreatCircle) {
  const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0);
  const double h = std::sqrt(0.5);
  expectNear(detail::slerpDirection(x, y, 0.5), {h, h, 0}, 1e-12);
  expectNear(detail::slerpDirection(x, y, 0.0), x, 1e-12);
  expectNear(detail::slerpDirection(x, y, 1.0), y, 1e-12);
  // a third of 90 degrees: (cos 30, sin 30, 0)
  expectNear(detail::slerpDirection(x, y, 1.0 / 3.0), {std::sqrt(3.0) / 2, 0.5, 0}, 1e-12);
  // opposite vectors turn over +Y, vertical ones over +X
  expectNear(detail::slerpDirection(x, -x, 0.5), y, 1e-12);
  expectNear(detail::slerpDirection(y, -y, 0.5), x, 1e-12);
  expectNear(detail::slerpDirection(x, x, 0.7), x, 0.0);
}

TEST(Smoothstep, EasesInAndOut) {
  EXPECT_DOUBLE_EQ(detail::smoothstep(0.0), 0.0);
  EXPECT_DOUBLE_EQ(detail::smoothstep(0.25), 0.15625);  // 3/16 - 2/64
  EXPECT_DOUBLE_EQ(detail::smoothstep(0.5), 0.5);
  EXPECT_DOUBLE_EQ(detail::smoothstep(1.0), 1.0);
  EXPECT_DOUBLE_EQ(detail::smoothstep(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(detail::smoothstep(2.0), 1.0);
}

// n = 0.1, fov 50, 16:9: half height 0.1 tan 25 = 0.0466308; 0.01 + 0.0466308^2 (1 + 3.16049)
// = 0.0190466; sqrt = 0.138009.
TEST(NearPlaneSphere, EnclosesTheNearPlaneRectangle) {
  EXPECT_NEAR(detail::nearPlaneSphereRadius(0.1, 50.0, 16.0 / 9.0), 0.138009, 1e-6);
  // a square 90 degree frustum: half extents n, n: sqrt(n^2 + 2 n^2) = n sqrt(3)
  EXPECT_NEAR(detail::nearPlaneSphereRadius(1.0, 90.0, 1.0), std::sqrt(3.0), 1e-12);
}

}  // namespace
}  // namespace gamecam
