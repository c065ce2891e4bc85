// The way back along the player's trail: trail points every 0.5 m of the focus's travel (a new
// trail after a 5 m jump), the retrace starting after 0.5 s outside the line of sight's free
// space and ending after 0.1 s inside, the trail probe from the camera searching the newest
// reachable trail point (back 0, 1, 3, 7 ... points while none is known, then halfway to the
// oldest found blocked), and no target nearer the player than asked; from a roof over the trail
// the point raised to the camera's height with a free way down and across.
#include "retrace.h"

#include <gtest/gtest.h>

namespace gamecam::detail {
namespace {

constexpr double kDt = 1.0 / 60.0;

// A straight trail along +X at focus height 1.5 m: points at x = 0, 0.5, ..., 0.5 (n - 1).
Retrace walked(int n) {
  Retrace r;
  for (int i = 0; i < n; ++i) r.record(Eigen::Vector3d(0.5 * i, 1.5, 0.0));
  return r;
}

// Keeps `r` outside the free space until it starts.
void trap(Retrace& r) {
  for (int i = 0; i < 30; ++i) r.track(true, true, kDt);  // 0.5 s
  ASSERT_TRUE(r.active());
}

// The trail point the published probe goes to (x of a point of walked()), -1 when none.
double probedX(Retrace& r, const Eigen::Vector3d& camera) {
  r.publish(camera);
  return r.probeCount() == 1 ? double(r.probe().to.x()) : -1.0;
}

// Answers the published probe: clear, or blocked half way.
void answer(Retrace& r, bool clear) {
  const double length = (r.probe().to - r.probe().from).norm();
  r.report(clear ? length : 0.5 * length);
}

TEST(Retrace, RecordsATrailPointEveryHalfMetreOfTravel) {
  Retrace r;
  r.record(Eigen::Vector3d(0, 1.5, 0));
  r.record(Eigen::Vector3d(0.3, 1.5, 0));  // 0.3 m: not yet
  r.record(Eigen::Vector3d(0.6, 1.5, 0));  // 0.6 m from the first: a point
  trap(r);
  // the newest point is probed first: x = 0.6 (0.3 was not kept)
  EXPECT_DOUBLE_EQ(probedX(r, Eigen::Vector3d(0, 1.5, 5)), 0.6f);
  answer(r, false);
  EXPECT_DOUBLE_EQ(probedX(r, Eigen::Vector3d(0, 1.5, 5)), 0.0);  // one back: the first
}

TEST(Retrace, StartsOnlyAfterHalfASecondOutsideTheFreeSpace) {
  Retrace r = walked(4);
  for (int i = 0; i < 29; ++i) r.track(true, true, kDt);  // 0.483 s
  EXPECT_FALSE(r.active());
  r.track(true, false, kDt);  // back inside: the count restarts
  for (int i = 0; i < 29; ++i) r.track(true, true, kDt);
  EXPECT_FALSE(r.active());
  r.track(true, true, kDt);  // 30 updates = 0.5 s in a row
  EXPECT_TRUE(r.active());
}

TEST(Retrace, DoesNotStartWithoutATrailOrWhenDisabled) {
  Retrace none;
  for (int i = 0; i < 60; ++i) none.track(true, true, kDt);
  EXPECT_FALSE(none.active());
  Retrace r = walked(4);
  for (int i = 0; i < 60; ++i) r.track(false, true, kDt);
  EXPECT_FALSE(r.active());
}

TEST(Retrace, SearchesBackDoublingThenHalvesTowardsTheNewestReachable) {
  Retrace r = walked(20);  // points 0 .. 19 at x = 0 .. 9.5
  trap(r);
  const Eigen::Vector3d camera(0, 1.5, 5);
  // none reachable yet: points 19, 18, 16, 12 (back 0, 1, 3, 7)
  EXPECT_DOUBLE_EQ(probedX(r, camera), 9.5);
  answer(r, false);
  EXPECT_DOUBLE_EQ(probedX(r, camera), 9.0);
  answer(r, false);
  EXPECT_DOUBLE_EQ(probedX(r, camera), 8.0);
  answer(r, false);
  EXPECT_DOUBLE_EQ(probedX(r, camera), 6.0);
  answer(r, true);  // point 12 reachable: the target
  Eigen::Vector3d to;
  ASSERT_TRUE(r.target(Eigen::Vector3d(9.5, 1.5, 0), 0.0, to));
  EXPECT_DOUBLE_EQ(to.x(), 6.0);
  // then halfway between 12 and the oldest blocked, 16: point 14 (x 7), clear; 15 (x 7.5)
  EXPECT_DOUBLE_EQ(probedX(r, camera), 7.0);
  answer(r, true);
  EXPECT_DOUBLE_EQ(probedX(r, camera), 7.5);
  answer(r, false);
  EXPECT_EQ(probedX(r, camera), -1.0);  // 14 reachable, 15 blocked: nothing between
  ASSERT_TRUE(r.target(Eigen::Vector3d(9.5, 1.5, 0), 0.0, to));
  EXPECT_DOUBLE_EQ(to.x(), 7.0);
}

TEST(Retrace, TriesBlockedPointsAgainAfterAQuarterSecond) {
  Retrace r = walked(4);  // x = 0 .. 1.5
  trap(r);
  const Eigen::Vector3d camera(0, 1.5, 5);
  EXPECT_DOUBLE_EQ(probedX(r, camera), 1.5);
  answer(r, true);
  EXPECT_EQ(probedX(r, camera), -1.0);  // the newest is reached: nothing newer
  r.record(Eigen::Vector3d(2.0, 1.5, 0));
  EXPECT_DOUBLE_EQ(probedX(r, camera), 2.0);
  answer(r, false);
  EXPECT_EQ(probedX(r, camera), -1.0);
  for (int i = 0; i < 15; ++i) r.track(true, true, kDt);  // 0.25 s
  EXPECT_DOUBLE_EQ(probedX(r, camera), 2.0);              // asked again
}

TEST(Retrace, TargetsNoPointNearerThePlayerThanAsked) {
  Retrace r = walked(10);  // x = 0 .. 4.5; the player at the newest
  trap(r);
  const Eigen::Vector3d camera(4.5, 1.5, 5);
  EXPECT_DOUBLE_EQ(probedX(r, camera), 4.5);
  answer(r, true);
  Eigen::Vector3d to;
  ASSERT_TRUE(r.target(Eigen::Vector3d(4.5, 1.5, 0), 2.2, to));
  EXPECT_DOUBLE_EQ(to.x(), 2.0);  // 2.5 m back along the trail: the newest >= 2.2 m away
  EXPECT_FALSE(r.target(Eigen::Vector3d(4.5, 1.5, 0), 10.0, to));  // none that far
}

// The probe published now, from and to.
void probed(Retrace& r, const Eigen::Vector3d& camera, Eigen::Vector3d& from, Eigen::Vector3d& to) {
  r.publish(camera);
  ASSERT_EQ(r.probeCount(), 1);
  from = r.probe().from.cast<double>();
  to = r.probe().to.cast<double>();
}

TEST(Retrace, FromARoofGoesAcrossToARaisedPointWithAFreeWayDown) {
  Retrace r = walked(4);  // x = 0 .. 1.5 at 1.5 m, under a roof from x = 0.5 on
  trap(r);
  const Eigen::Vector3d camera(1.5, 4.0, 0);  // on the roof, 2.5 m above the newest point
  // every trail point blocked (x 1.5, 1.0 and 0: back 0, 1, 3): none left to try
  for (double x : {1.5, 1.0, 0.0}) {
    EXPECT_DOUBLE_EQ(probedX(r, camera), x);
    answer(r, false);
  }
  Eigen::Vector3d from, to;
  // the way down from the newest raised to 4 m: through the roof
  probed(r, camera, from, to);
  EXPECT_EQ(from, Eigen::Vector3d(1.5, 4.0, 0));
  EXPECT_EQ(to, Eigen::Vector3d(1.5, 1.5, 0));
  answer(r, false);
  probed(r, camera, from, to);  // one back, x = 1: through the roof
  EXPECT_EQ(from, Eigen::Vector3d(1.0, 4.0, 0));
  answer(r, false);
  probed(r, camera, from, to);  // three back, x = 0: clear of the roof
  EXPECT_EQ(from, Eigen::Vector3d(0.0, 4.0, 0));
  EXPECT_EQ(to, Eigen::Vector3d(0.0, 1.5, 0));
  EXPECT_FALSE(r.reachedAny());
  answer(r, true);
  probed(r, camera, from, to);  // then the way across, from the camera at its height
  EXPECT_EQ(from, camera);
  EXPECT_EQ(to, Eigen::Vector3d(0.0, 4.0, 0));
  answer(r, true);
  EXPECT_TRUE(r.reachedAny());
  Eigen::Vector3d target;
  const Eigen::Vector3d focus(1.5, 1.5, 0);
  ASSERT_TRUE(r.target(focus, 1.0, target));  // 2.92 m from the focus
  EXPECT_EQ(target, Eigen::Vector3d(0.0, 4.0, 0));
  EXPECT_FALSE(r.target(focus, 3.0, target));  // not nearer than asked
  r.publish(camera);
  EXPECT_EQ(r.probeCount(), 0);  // found: nothing more until the retry
  // there, after 0.25 s: the point below is reachable, and the target
  for (int i = 0; i < 15; ++i) r.track(true, true, kDt);
  const Eigen::Vector3d there(0.0, 4.0, 0);
  for (double x : {1.5, 1.0}) {
    EXPECT_DOUBLE_EQ(probedX(r, there), x);
    answer(r, false);
  }
  EXPECT_DOUBLE_EQ(probedX(r, there), 0.0);
  answer(r, true);
  ASSERT_TRUE(r.target(focus, 1.0, target));
  EXPECT_EQ(target, Eigen::Vector3d(0.0, 1.5, 0));
}

TEST(Retrace, RaisesNoPointForACameraLessThanHalfAMetreAboveIt) {
  Retrace r = walked(2);  // x = 0, 0.5 at 1.5 m
  trap(r);
  const Eigen::Vector3d camera(0.5, 1.99, 5);  // 0.49 m above
  for (double x : {0.5, 0.0}) {
    EXPECT_DOUBLE_EQ(probedX(r, camera), x);
    answer(r, false);
  }
  r.publish(camera);
  EXPECT_EQ(r.probeCount(), 0);
  r.publish(Eigen::Vector3d(0.5, 2.01, 5));  // 0.51 m above: the newest raised
  EXPECT_EQ(r.probeCount(), 1);
}

TEST(Retrace, EndsAfterATenthOfASecondInsideTheFreeSpace) {
  Retrace r = walked(4);
  trap(r);
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(r.track(true, false, kDt));  // 0.083 s
  EXPECT_TRUE(r.active());
  EXPECT_TRUE(r.track(true, false, kDt));  // 0.1 s: ends, reported once
  EXPECT_FALSE(r.active());
  EXPECT_FALSE(r.track(true, false, kDt));
}

TEST(Retrace, GivesUpAfterEightSeconds) {
  Retrace r = walked(4);
  trap(r);
  int updates = 0;
  while (!r.track(true, true, kDt)) ++updates;
  EXPECT_NEAR((updates + 1) * kDt, kRetraceMaxTime, kDt);
  EXPECT_FALSE(r.active());
}

TEST(Retrace, AJumpOfTheFocusStartsANewTrail) {
  Retrace r = walked(4);                  // x = 0 .. 1.5
  r.record(Eigen::Vector3d(20, 1.5, 0));  // 18.5 m: a teleport
  trap(r);
  EXPECT_DOUBLE_EQ(probedX(r, Eigen::Vector3d(20, 1.5, 5)), 20.0);
  answer(r, false);
  EXPECT_EQ(probedX(r, Eigen::Vector3d(20, 1.5, 5)), -1.0);  // the old points are gone
}

TEST(Retrace, PublishesNothingWhileInactive) {
  Retrace r = walked(4);
  r.publish(Eigen::Vector3d(0, 1.5, 5));
  EXPECT_EQ(r.probeCount(), 0);
}

}  // namespace
}  // namespace gamecam::detail
