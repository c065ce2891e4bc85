// The swept-sphere line of sight's equations with numbers worked by hand: sweep hits, the
// desired-distance hysteresis, the limit along the line, the free capsules and their clamp,
// the velocity after a clamp, the pivot's slerp and smoothstep, the near-plane sphere, the
// pull-in spring, the distance it keeps and the look-ahead's extrapolation.
#include "line_of_sight.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "angles.h"
#include "integrator.h"
#include "line_of_sight_stage.h"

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

// The capsule around (0,0,0)-(2,0,0), radius 0.5, holds the X axis up to x = 2.5. From x = 1
// towards x = 3.6 the boundary is at t = 1.5 / 2.6 = 0.5769 of the segment; bisection to 1/256
// keeps the largest held t on that grid, 147/256: x = 1 + 2.6 x 147/256 = 2.49297 (less a
// clearance asked for).
TEST(Capsule, FreeAlongASegmentEndsWhereTheCapsulesStopHoldingIt) {
  const FreeCapsule c[1] = {{{0, 0, 0}, {2, 0, 0}, 0.5}};
  expectNear(detail::freeAlongSegment({1, 0, 0}, {3.6, 0, 0}, c, 1),
             {1.0 + 2.6 * 147.0 / 256.0, 0, 0}, 1e-12);
  expectNear(detail::freeAlongSegment({1, 0, 0}, {2.2, 0.3, 0}, c, 1), {2.2, 0.3, 0}, 0.0);
  expectNear(detail::freeAlongSegment({3, 0, 0}, {4, 0, 0}, c, 1), {3, 0, 0}, 0.0);  // from out
  expectNear(detail::freeAlongSegment({3, 0, 0}, {9, 0, 0}, c, 0), {9, 0, 0}, 0.0);  // none
  // 0.1 m short of where the capsules end: x = 2.49297 - 0.1; to a held `to`, none short
  expectNear(detail::freeAlongSegment({1, 0, 0}, {3.6, 0, 0}, c, 1, 0.1),
             {1.0 + 2.6 * 147.0 / 256.0 - 0.1, 0, 0}, 1e-12);
  expectNear(detail::freeAlongSegment({1, 0, 0}, {2.2, 0.3, 0}, c, 1, 0.1), {2.2, 0.3, 0}, 0.0);
  // no nearer than `from`: 2 m short of an end 1.49 m away
  expectNear(detail::freeAlongSegment({1, 0, 0}, {3.6, 0, 0}, c, 1, 2.0), {1, 0, 0}, 0.0);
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

namespace gamecam::detail {
namespace {

// 6 m pulled in at omega 15 with at most 800 m/s^2, sub-steps of 1/240 s.
TEST(PullIn, ReachesItsTargetFastWithBoundedAccelerationAndNoOvershoot) {
  PullIn p{9.0, 0.0};
  const double h = 1.0 / 240.0;
  double previousRate = 0.0, t = 0.0, reached = -1.0;
  for (int i = 0; i < 240; ++i, t += h) {
    p = pulledIn(p, 3.0, 15.0, 800.0, h);
    ASSERT_LE(std::abs(p.rate - previousRate) / h, 800.0 + 1e-9) << "step " << i;
    ASSERT_GE(p.distance, 3.0 - 1e-9) << "step " << i;  // critically damped: no overshoot
    previousRate = p.rate;
    if (reached < 0.0 && p.distance < 3.01) reached = t;
  }
  EXPECT_GT(reached, 0.0);
  EXPECT_LT(reached, 0.65);  // 6 m to within 1 cm in 0.61 s
  const PullIn inactive = pulledIn(PullIn{}, 3.0, 15.0, 800.0, h);
  EXPECT_EQ(inactive.distance, kNoLimit);
}

// 60 m in at 300 m/s^2: a saturated spring (the rate omega e / 2 = 450 m/s at the start) would
// fly past. It speeds up at 300 m/s^2 until the braking curve sqrt(2 240 x) meets it,
// 600 (60 - x) = 480 x at x = 33.3 m, 126.5 m/s, and brakes at 240 m/s^2: there in about
// 126.5 / 300 + 126.5 / 240 = 0.95 s, a centimetre or so past at most.
TEST(PullIn, BrakesInTimeOnALongPullIn) {
  PullIn p{63.0, 0.0};
  const double h = 1.0 / 240.0;
  double previousRate = 0.0, fastest = 0.0, reached = -1.0;
  for (int i = 0; i < 240 * 3; ++i) {
    p = pulledIn(p, 3.0, 15.0, 300.0, h);
    ASSERT_LE(std::abs(p.rate - previousRate) / h, 300.0 + 1e-9) << "step " << i;
    ASSERT_GE(p.distance, 3.0 - 0.02) << "step " << i;
    previousRate = p.rate;
    fastest = std::max(fastest, -p.rate);
    if (reached < 0.0 && p.distance < 3.01) reached = i * h;
  }
  EXPECT_NEAR(fastest, 126.5, 3.0);
  EXPECT_GT(reached, 0.0);
  EXPECT_LT(reached, 1.2);
}

TEST(KeepWithinDistance, MovesTheCameraTowardsTheFocusAndCutsItsOutwardVelocity) {
  Eigen::Vector3d p(-5, 0, 0), v(-3, 1, 0);
  EXPECT_TRUE(keepWithinDistance(p, v, {0, 0, 0}, {0, 0, 0}, 4.0, -2.0));
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(-4, 0, 0)));
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d(2, 1, 0)));  // outward (-x) rate cut to -2 m/s
  EXPECT_FALSE(keepWithinDistance(p, v, {0, 0, 0}, {0, 0, 0}, 4.5, 0.0));  // inside: unchanged
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(-4, 0, 0)));
}

TEST(KeepAtDistance, HoldsTheCameraOnAnArmOfTheGivenLengthAndRate) {
  Eigen::Vector3d p(0, 3, 0), v(1, 0, 0);
  keepAtDistance(p, v, {0, 1, 0}, {0, 2, 0}, 1.5, 0.5);  // the focus rises at 2 m/s
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0, 2.5, 0)));
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d(1, 2.5, 0)));  // along the arm: 2 + 0.5 m/s
}

TEST(ExtrapolatedOffset, SwingsATurningOffsetOnItsCircle) {
  // 10 deg per update, 3 updates ahead: 30 deg further, the length growing 0.1 m per update
  const double a = 10.0 * kDegToRad;
  const Eigen::Vector3d previous(-8, 0, 0);
  const Eigen::Vector3d current = Eigen::Vector3d(-std::cos(a), 0, -std::sin(a)) * 8.1;
  const Eigen::Vector3d e = extrapolatedOffset(previous, current, 3.0);
  const double b = 40.0 * kDegToRad;
  EXPECT_TRUE(e.isApprox(Eigen::Vector3d(-std::cos(b), 0, -std::sin(b)) * 8.4, 1e-9));
  EXPECT_TRUE(extrapolatedOffset(current, current, 3.0).isApprox(current));  // at rest
  // at most a quarter turn
  const Eigen::Vector3d q = extrapolatedOffset(previous, current, 100.0);
  EXPECT_NEAR(std::acos(q.normalized().dot(current.normalized())), 0.5 * kPi, 1e-9);
}

TEST(LimitedDisplacement, ShortensOnlyLongerDisplacements) {
  EXPECT_TRUE(limitedDisplacement({3, 4, 0}, 10.0).isApprox(Eigen::Vector3d(3, 4, 0)));
  EXPECT_TRUE(limitedDisplacement({30, 40, 0}, 10.0).isApprox(Eigen::Vector3d(6, 8, 0)));
}

}  // namespace
}  // namespace gamecam::detail

namespace gamecam {
namespace {

// One update's sweeps of the line from the origin to `end` (desired and current position at
// `end`) answered: the desired one touching `desired` m out, the current one `current` m out
// (negative: unanswered); the stage limits the target (held at `end`) with them, near-plane
// sphere 0.138 m. Returns the target.
detail::Target proveLine(detail::LineOfSightStage& stage, const detail::Frame& f,
                         const LineOfSightSettings& s, const Eigen::Vector3d& end, double desired,
                         double current = -1.0) {
  stage.publish(true, false, f, end, end, s);
  stage.report(SweepKind::Desired, desired);
  if (current >= 0.0) stage.report(SweepKind::Current, current);
  detail::Target target;
  target.from.position = target.to.position = end;
  std::uint64_t ignored = 0;
  stage.limitTarget(f, end, s, 0.138, detail::LineOfSightUpdate{}, target, ignored);
  return target;
}

// The guard sweeps where the next update takes the camera. Focus at rest at the origin, the
// camera at rest 5 m out on +X, its desired line blocked 3 m out: the limit is 3 m, but the
// pull-in gets there at up to 600 m/s^2 from the camera's own distance, over the next update's
// four sub-steps of 1/240 s (omega 15/s, e = -2 m: a = 2 x 15 x (-15 - rate), 450, 392.0, 339.7,
// 292.6 m/s^2): 4.99219, 4.97757, 4.95705, 4.93146 m. The camera's spring alone would move it
// 1.2 mm in the first sub-step, so the pull-in holds it from then on: the camera will be at
// x = 4.93146, not at the limit's 3 m (a sweep to there missed the wall beside the camera's
// real way: 0.13 m deep on a level).
TEST(LineOfSightStage, PredictsThePullInsDistanceNotItsLimit) {
  detail::LineOfSightStage stage;
  const LineOfSightSettings s;
  detail::Frame f;
  f.dt = 1.0 / 60.0;
  const detail::Target target = proveLine(stage, f, s, {5, 0, 0}, 3.0);
  ASSERT_TRUE(stage.pulling());
  EXPECT_NEAR(stage.limit(), 3.0, 1e-12);
  const detail::StepCoefficients c = detail::stepCoefficients(CameraSettings{}, 1.0 / 240.0);
  detail::Body body;
  body.position = {5, 0, 0};
  const Eigen::Vector3d next = stage.predictedPullIn(f, body, c, target.to.position, 4, s);
  expectNear(next, {4.93146, 0, 0}, 1e-5);
  // (the stage itself is not moved by the trial)
  EXPECT_NEAR(stage.predictedPullIn(f, body, c, target.to.position, 4, s).x(), next.x(), 1e-15);
}

// The rescue brings a camera 1 m off its tested line back at rescueAcceleration 200 m/s^2 (1/60 s
// updates: a dt = 3.3333 m/s), up to rescueSpeed 12 m/s: 3.3333, 6.6667, 10, 12 m/s, then it slows
// at that rate again, 9.4978 and 6.1644 m/s, to arrive at rest on the free capsules (the desired
// sweep's, 0.3 - 0.138 = 0.162 m round the line) with a last step of 0.0436 m, the distance left
// (2.6178 m/s). No update changes its speed by more than 1.1 a dt: stopped dead where it reached
// them, from up to 12 m/s (3.6 a dt), it had jerked the camera by 45,000-66,000 m/s^3 on the tour.
TEST(LineOfSightStage, TheRescueSpeedsUpAndSlowsDownAtItsAcceleration) {
  detail::LineOfSightStage stage;
  const LineOfSightSettings s;
  detail::Frame f;
  f.dt = 1.0 / 60.0;
  proveLine(stage, f, s, {5, 0, 0}, 5.0, 5.0);
  detail::Body body;
  body.position = {3, 1, 0};
  ASSERT_FALSE(stage.free(body.position));
  const double ramp = 200.0 / 60.0;
  std::vector<double> speeds;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d before = body.position;
    stage.rescue(body, Eigen::Vector3d::Zero(), f.dt, 12.0, 200.0);
    speeds.push_back((body.position - before).norm() / f.dt);
  }
  EXPECT_NEAR(speeds[0], ramp, 1e-9);
  EXPECT_NEAR(speeds[1], 2 * ramp, 1e-9);
  EXPECT_NEAR(speeds[2], 3 * ramp, 1e-9);
  EXPECT_NEAR(speeds[3], 12.0, 1e-9);
  EXPECT_NEAR(speeds[4], 9.497761, 1e-6);
  EXPECT_NEAR(speeds[5], 6.164427, 1e-6);
  double previous = 0.0;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    EXPECT_LE(speeds[i], 12.0 + 1e-9) << i;
    EXPECT_LE(std::abs(speeds[i] - previous), 1.1 * ramp) << i;
    previous = speeds[i];
  }
  EXPECT_EQ(speeds.back(), 0.0);  // at rest
  EXPECT_TRUE(stage.free(body.position));
  EXPECT_NEAR(body.position.x(), 3.0, 1e-9);    // straight towards the line
  EXPECT_NEAR(body.position.y(), 0.162, 1e-7);  // (0.3f: 1.2e-8 off)
}

// arrivingSpeed at 100 m/s^2 in 0.1 s updates (10 m/s an update, x = distance / 1 m): 6 m, x = 6,
// 10 (sqrt(12.25) - 1/2) = 30 m/s (30, 20, 10 m/s cover 6 m); 3 m: 20 m/s; 1 m: 10 m/s; less
// than 1 m still 10 m/s (it arrives); nothing left: 10 m/s.
TEST(ArrivingSpeed, IsTheFastestThatStopsInTimeWorkedByHand) {
  EXPECT_NEAR(detail::arrivingSpeed(6.0, 0.1, 100.0), 30.0, 1e-9);
  EXPECT_NEAR(detail::arrivingSpeed(3.0, 0.1, 100.0), 20.0, 1e-9);
  EXPECT_NEAR(detail::arrivingSpeed(1.0, 0.1, 100.0), 10.0, 1e-9);
  EXPECT_NEAR(detail::arrivingSpeed(0.2, 0.1, 100.0), 10.0, 1e-9);
  EXPECT_NEAR(detail::arrivingSpeed(0.0, 0.1, 100.0), 10.0, 1e-9);
  EXPECT_NEAR(detail::arrivingSpeed(-1.0, 0.1, 100.0), 10.0, 1e-9);
}

// smootherstep 6x^5 - 15x^4 + 10x^3 and its slope 30 x^2 (1 - x)^2: at 1/2, 1/2 and 1.875; at
// 1/4, 0.103515625 and 30 (3/16)^2 = 1.0546875; flat at and beyond both ends.
TEST(Smootherstep, HasTheSlopeWorkedByHand) {
  EXPECT_DOUBLE_EQ(detail::smootherstep(0.5), 0.5);
  EXPECT_DOUBLE_EQ(detail::smootherstepSlope(0.5), 1.875);
  EXPECT_DOUBLE_EQ(detail::smootherstep(0.25), 0.103515625);
  EXPECT_DOUBLE_EQ(detail::smootherstepSlope(0.25), 1.0546875);
  for (double x : {-1.0, 0.0, 1.0, 2.0}) EXPECT_EQ(detail::smootherstepSlope(x), 0.0) << x;
  // the slope is the derivative: central differences agree
  for (double x = 0.05; x < 1.0; x += 0.1) {
    const double h = 1e-6;
    EXPECT_NEAR(detail::smootherstepSlope(x),
                (detail::smootherstep(x + h) - detail::smootherstep(x - h)) / (2 * h), 1e-8)
        << x;
  }
}

}  // namespace
}  // namespace gamecam
