// The swept-sphere line of sight through GameCamera's interface: the sweeps it publishes, the
// pull-in on a reported contact, the hysteresis (hold, release, no flicker), the clamp that
// never leaves the camera behind a reported blocker and does not bounce, a closed loop against
// a wall the test answers analytically, the pivot on a mode switch, bad reports.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

using test::expectNear;
using test::headingVector;

constexpr float kDt = 1.0f / 64.0f;  // exact in binary: hold and release times come out exact
const Eigen::Vector3f kOrigin(0, 0, 0);

// Third person at angle 0 (or `angle`), distance 8, 16:9: the player at the origin facing +X
// has its desired position at (-8, 0, 0); the near-plane sphere is 0.138 m.
GameCamera flatCamera(CameraSettings s = CameraSettings{}, float angle = 0.0f) {
  GameCamera camera(s);
  camera.setAvoidance(Avoidance::LineOfSight);
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setTpcAngle(angle);
  camera.setTpcDistance(8.0f);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  return camera;
}

float length(const SphereSweep& s) { return (s.to - s.from).norm(); }

// Reports both sweeps as clear (the length itself).
void reportClear(GameCamera& camera) {
  for (SweepKind k : {SweepKind::Desired, SweepKind::Current}) {
    camera.setSweepResult(k, length(camera.sphereSweep(k)));
  }
}

TEST(SmartCamera, PublishesBothSweepsFromThePlayersFocus) {
  GameCamera camera = flatCamera();
  const SphereSweep d = camera.sphereSweep(SweepKind::Desired);
  expectNear(d.from, {0, 0, 0}, 1e-6f);
  expectNear(d.to, {-8, 0, 0}, 1e-5f);
  EXPECT_FLOAT_EQ(d.radius, 0.3f);
  const SphereSweep c = camera.sphereSweep(SweepKind::Current);
  expectNear(c.from, {0, 0, 0}, 1e-6f);
  expectNear(c.to, {-8, 0, 0}, 1e-5f);  // at rest at its desired position: predicted there
  EXPECT_FLOAT_EQ(c.radius, 0.2f);
}

TEST(SmartCamera, PredictsTheCurrentSweepsEndOneUpdateAhead) {
  GameCamera camera = flatCamera();
  camera.setTpcDistance(20.0f);  // desired jumps to (-20, 0, 0): the camera starts moving -X
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  const Eigen::Vector3f predicted = camera.sphereSweep(SweepKind::Current).to;
  const float now = camera.pose().position.x();
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  EXPECT_LT(predicted.x(), now - 0.01f);                           // ahead of where it was...
  EXPECT_NEAR(predicted.x(), camera.pose().position.x(), 0.002f);  // ...where it then is
}

// A player walking +X at 5 m/s (0.078125 m per update): the look-ahead starts lookAheadTime
// (0.3 s) ahead of the focus, 1.5 m, and ends as far ahead of the desired position.
TEST(SmartCamera, PublishesTheLookAheadFromWhereThePlayerWillBe) {
  GameCamera camera = flatCamera();
  camera.update(kDt, {0.078125f, 0, 0}, headingVector(0), PadInput{});
  const SphereSweep path = camera.sphereSweep(SweepKind::Path);
  expectNear(path.from, {0.078125f, 0, 0}, 1e-5f);
  expectNear(path.to, {0.078125f + 1.5f, 0, 0}, 1e-4f);
  const SphereSweep ahead = camera.sphereSweep(SweepKind::Ahead);
  expectNear(ahead.from, {0.078125f + 1.5f, 0, 0}, 1e-4f);
  expectNear(ahead.to, {0.078125f + 1.5f - 8.0f, 0, 0}, 1e-4f);
  EXPECT_FLOAT_EQ(ahead.radius, 0.3f);
}

// The line now is clear, but the look-ahead meets a roof 4 m out: the distance is pulled in
// before the line is blocked, smoothly (no update moves the camera 0.5 m) and fast.
TEST(SmartCamera, PullsInSmoothlyBeforeTheLineOfSightIsBlocked) {
  GameCamera camera = flatCamera();
  const std::uint64_t cuts = camera.diagnostics().lineOfSightCuts;
  Eigen::Vector3f before = camera.pose().position;
  for (int k = 0; k < 40; ++k) {  // 0.625 s
    reportClear(camera);
    camera.setSweepResult(SweepKind::Ahead, 4.0f);
    camera.setSweepResult(SweepKind::Path, length(camera.sphereSweep(SweepKind::Path)));
    camera.update(kDt, kOrigin, headingVector(0), PadInput{});
    ASSERT_FLOAT_EQ(camera.lineOfSightLimit(), 4.0f) << "update " << k;
    ASSERT_LT((camera.pose().position - before).norm(), 0.5f) << "update " << k;
    before = camera.pose().position;
  }
  EXPECT_NEAR(camera.pose().position.x(), -4.0f, 0.01f);  // there within 0.625 s
  EXPECT_EQ(camera.diagnostics().lineOfSightCuts, cuts);
}

// Walking into a wall 1 m ahead: the predicted focus lies beyond it, where the player will never
// be, so a look-ahead that started there tells nothing.
TEST(SmartCamera, IgnoresALookAheadFromPastWhereThePlayersPathIsBlocked) {
  GameCamera camera = flatCamera();
  camera.update(kDt, {0.078125f, 0, 0}, headingVector(0), PadInput{});
  camera.setSweepResult(SweepKind::Desired, length(camera.sphereSweep(SweepKind::Desired)));
  camera.setSweepResult(SweepKind::Current, length(camera.sphereSweep(SweepKind::Current)));
  camera.setSweepResult(SweepKind::Path, 0.7f);    // the path meets the wall
  camera.setSweepResult(SweepKind::Ahead, 0.05f);  // back through the wall
  camera.update(kDt, {0.15625f, 0, 0}, headingVector(0), PadInput{});
  EXPECT_EQ(camera.lineOfSightLimit(), std::numeric_limits<float>::infinity());
  // the next look-ahead starts no further than the path was free (0.7 of 1.5 m)
  const SphereSweep ahead = camera.sphereSweep(SweepKind::Ahead);
  EXPECT_NEAR(ahead.from.x() - 0.15625f, 0.7f, 1e-3f);
}

TEST(SmartCamera, PullsTheDesiredDistanceInAtOnceOnAContact) {
  GameCamera camera = flatCamera();
  camera.setSweepResult(SweepKind::Desired, 5.0f);  // blocked 5 m behind the player
  camera.setSweepResult(SweepKind::Current, 8.0f);  // the camera's own line is clear
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  EXPECT_FLOAT_EQ(camera.lineOfSightLimit(), 5.0f);
  expectNear(camera.desiredPose().position, {-5, 0, 0}, 1e-5f);
  EXPECT_EQ(camera.diagnostics().lineOfSightClamps, 0u);  // in the current sweep's free capsule
}

// releaseDelay 0.25 s = 16 updates of 1/64 s, releaseRate 4 m/s = 1/16 m per update.
TEST(SmartCamera, HoldsAPulledInDistanceForTheDelayThenReleasesItAtTheRate) {
  CameraSettings s;
  s.lineOfSight.releaseDelay = 0.25f;
  s.lineOfSight.releaseRate = 4.0f;
  GameCamera camera = flatCamera(s);
  camera.setSweepResult(SweepKind::Desired, 5.0f);
  camera.setSweepResult(SweepKind::Current, 8.0f);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  ASSERT_FLOAT_EQ(camera.lineOfSightLimit(), 5.0f);
  for (int k = 1; k <= 63; ++k) {
    reportClear(camera);
    camera.update(kDt, kOrigin, headingVector(0), PadInput{});
    const float expected = k < 16 ? 5.0f : 5.0f + 0.0625f * (k - 15);
    if (k < 63) {
      ASSERT_FLOAT_EQ(camera.lineOfSightLimit(), expected) << "update " << k;
      ASSERT_NEAR(camera.desiredPose().position.x(), -expected, 1e-5f) << "update " << k;
    }
  }
  // update 63 reaches 5 + 48/16 = 8 m, the full distance: the limit is lifted
  EXPECT_EQ(camera.lineOfSightLimit(), std::numeric_limits<float>::infinity());
  expectNear(camera.desiredPose().position, {-8, 0, 0}, 1e-5f);
}

TEST(SmartCamera, AFlickeringContactDoesNotFlickerTheDesiredDistance) {
  GameCamera camera = flatCamera();
  for (int k = 0; k < 128; ++k) {  // 2 s: blocked at 5 m every other update
    if (k % 2 == 0) {
      camera.setSweepResult(SweepKind::Desired, 5.0f);
      camera.setSweepResult(SweepKind::Current, length(camera.sphereSweep(SweepKind::Current)));
    } else {
      reportClear(camera);
    }
    camera.update(kDt, kOrigin, headingVector(0), PadInput{});
    ASSERT_FLOAT_EQ(camera.lineOfSightLimit(), 5.0f) << "update " << k;
  }
}

TEST(SmartCamera, ClearSweepsChangeNothingForAWalkingPlayer) {
  GameCamera thesis = flatCamera();
  GameCamera smart = flatCamera();
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3f player(0.08f * k, 0.0f, 0.02f * k);  // 5 m/s, turning a little
    const Eigen::Vector3f look = headingVector(0.3f * k);
    reportClear(smart);
    thesis.update(kDt, player, look, PadInput{});
    smart.update(kDt, player, look, PadInput{});
    ASSERT_EQ(smart.pose().position, thesis.pose().position) << "update " << k;
  }
  EXPECT_EQ(smart.diagnostics().lineOfSightClamps, 0u);
}

// The camera flies out to a new distance of 20 m; a blocker 9 m behind the player is reported
// on both sweeps while it is beyond 9 m.
TEST(SmartCamera, TheClampNeverLeavesTheCameraBehindAReportedBlockerAndDoesNotBounce) {
  GameCamera camera = flatCamera();
  camera.setTpcDistance(20.0f);
  while (camera.pose().position.x() > -8.9f) {
    reportClear(camera);
    camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  }
  ASSERT_LT(camera.velocity().linear.x(), -5.0f);  // flying out fast
  float innermost = -100.0f;
  bool clamped = false;
  for (int k = 0; k < 128; ++k) {
    camera.setSweepResult(SweepKind::Desired, 9.0f);
    camera.setSweepResult(SweepKind::Current, 9.0f);
    camera.update(kDt, kOrigin, headingVector(0), PadInput{});
    const float x = camera.pose().position.x();
    ASSERT_GE(x, -9.0f - 0.162f - 1e-5f) << "update " << k;  // inside a free capsule
    clamped = clamped || camera.diagnostics().lineOfSightClamps > 0;
    if (camera.diagnostics().lineOfSightClamps > 0 && k > 0) {
      innermost = std::max(innermost, x);
      // never back out: no bounce (the pull-in's spring settles within 5 mm of its limit)
      ASSERT_GE(x, innermost - 0.005f) << "update " << k;
    }
  }
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(camera.pose().position.x(), -9.0f, 0.01f);  // settled at the limit
  EXPECT_GE(camera.velocity().linear.x(), -1e-3f);
}

TEST(SmartCamera, AClampRemovesTheVelocityThatPushedTheCameraOut) {
  GameCamera camera = flatCamera();
  camera.setTpcDistance(20.0f);
  while (camera.pose().position.x() > -9.5f) {
    reportClear(camera);
    camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  }
  ASSERT_LT(camera.velocity().linear.x(), -5.0f);
  const std::uint64_t before = camera.diagnostics().lineOfSightClamps;
  camera.setSweepResult(SweepKind::Desired, 9.0f);
  camera.setSweepResult(SweepKind::Current, 9.0f);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  EXPECT_EQ(camera.diagnostics().lineOfSightClamps, before + 1);
  // it was beyond 9 + 0.162 m: clamped onto the end of the desired sweep's free capsule
  EXPECT_NEAR(camera.pose().position.x(), -9.162f, 1e-3f);
  EXPECT_NEAR(camera.velocity().linear.x(), 0.0f, 1e-5f);
}

// A wall fills x < -5. The test is the game: it answers each sweep analytically (the moving
// sphere first touches the wall when its centre reaches x = -5 + radius).
float wallContact(const SphereSweep& s) {
  const float len = length(s);
  const Eigen::Vector3f u = (s.to - s.from) / len;
  if (!(u.x() < 0.0f)) return len;
  const float t = (s.from.x() - (-5.0f + s.radius)) / -u.x();
  return std::clamp(t, 0.0f, len);
}

TEST(SmartCamera, StaysOutOfAWallThePlayerBacksInto) {
  GameCamera smart = flatCamera({}, 30.0f);
  GameCamera thesis = flatCamera({}, 30.0f);
  Eigen::Vector3f player(10, 0, 0);
  for (GameCamera* c : {&smart, &thesis}) {  // start behind the player at x = 10, clear
    c->update(kDt, player, headingVector(0), PadInput{});
    c->snapToDesired();
  }
  float thesisMinX = 100.0f;
  for (int k = 0; k < 5 * 64; ++k) {
    if (player.x() > -4.6f) player.x() -= 5.0f * kDt;  // backs up at 5 m/s to 0.4 m off
    smart.update(kDt, player, headingVector(0), PadInput{});
    thesis.update(kDt, player, headingVector(0), PadInput{});
    for (SweepKind kind : {SweepKind::Desired, SweepKind::Current}) {
      const SphereSweep s = smart.sphereSweep(kind);
      if (length(s) > 0.0f) smart.setSweepResult(kind, wallContact(s));
    }
    // never more than 1 cm of the near-plane sphere (0.138 m) inside the wall
    ASSERT_GE(smart.pose().position.x(), -5.0f + 0.138f - 0.01f) << "update " << k;
    thesisMinX = std::min(thesisMinX, thesis.pose().position.x());
  }
  EXPECT_LT(thesisMinX, -6.0f);  // the thesis's camera ends up inside the wall
  EXPECT_GE(smart.pose().position.x(), -5.0f + 0.3f - 0.01f);  // settled at the clearance
}

// Third person (angle 30) to isometric at the same 8 m along (1, 1, 1)/sqrt(3): the pivot
// keeps the desired position 8 m from the player; half way through (0.5 s, smoothstep 0.5) its
// direction is the normalised sum of u0 = (-cos 30, sin 30, 0) and u1.
TEST(SmartCamera, PivotsAroundThePlayerOnASwitchToIsometric) {
  GameCamera smart = flatCamera({}, 30.0f);  // at rest at the third-person position
  smart.setIcDistance(8.0f);
  GameCamera thesis = flatCamera({}, 30.0f);
  thesis.setIcDistance(8.0f);
  for (int k = 0; k < 64; ++k) {
    reportClear(smart);
    smart.update(kDt, kOrigin, headingVector(0), PadInput{});
    thesis.update(kDt, kOrigin, headingVector(0), PadInput{});
  }
  smart.setMode(CamMode::Isometric);
  thesis.setMode(CamMode::Isometric);
  const Eigen::Vector3f u0(-std::sqrt(3.0f) / 2, 0.5f, 0);
  const Eigen::Vector3f u1 = Eigen::Vector3f::Ones() / std::sqrt(3.0f);
  float smartMin = 100.0f, thesisMin = 100.0f;
  for (int k = 1; k <= 3 * 64; ++k) {
    reportClear(smart);
    smart.update(kDt, kOrigin, headingVector(0), PadInput{});
    thesis.update(kDt, kOrigin, headingVector(0), PadInput{});
    ASSERT_NEAR(smart.desiredPose().position.norm(), 8.0f, 1e-4f) << "update " << k;
    if (k == 32) {
      expectNear(smart.desiredPose().position, 8.0f * (u0 + u1).normalized(), 1e-4f);
    }
    smartMin = std::min(smartMin, smart.pose().position.norm());
    thesisMin = std::min(thesisMin, thesis.pose().position.norm());
  }
  expectNear(smart.pose().position, 8.0f * u1, 0.01f);  // arrived
  EXPECT_LT(thesisMin, 5.5f);             // the straight flight cuts past the player (5.0 m)
  EXPECT_GT(smartMin, thesisMin + 1.0f);  // the pivot stays well out
}

TEST(SmartCamera, WhilePivotingTheLimitFollowsTheContactWithoutHolding) {
  GameCamera camera = flatCamera({}, 30.0f);
  reportClear(camera);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  camera.setMode(CamMode::Isometric);
  reportClear(camera);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});  // the switch: pivot starts
  camera.setSweepResult(SweepKind::Desired, 3.0f);            // the turning line is blocked...
  camera.setSweepResult(SweepKind::Current, length(camera.sphereSweep(SweepKind::Current)));
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  EXPECT_FLOAT_EQ(camera.lineOfSightLimit(), 3.0f);
  reportClear(camera);  // ...and clear again one update later: no hold while pivoting, the
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});  // release ramps at once at the
  // pivot's mean distance rate, here releaseRate (4 m/s: both ends are 8 m out): a ramp, so the
  // spring's force never steps
  EXPECT_FLOAT_EQ(camera.lineOfSightLimit(), 3.0f + 4.0f * kDt);
  // the same out of a pivot holds (releaseDelay)
  GameCamera still = flatCamera();
  still.setSweepResult(SweepKind::Desired, 3.0f);
  still.update(kDt, kOrigin, headingVector(0), PadInput{});
  reportClear(still);
  still.update(kDt, kOrigin, headingVector(0), PadInput{});
  EXPECT_FLOAT_EQ(still.lineOfSightLimit(), 3.0f);
}

TEST(SmartCamera, HoldsStillWhenTheReportIsForThePreviousModesLine) {
  GameCamera camera = flatCamera();
  reportClear(camera);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  const Eigen::Vector3f before = camera.desiredPose().position;
  const std::uint64_t ignored = camera.diagnostics().ignoredReports;
  reportClear(camera);  // answers the third-person line...
  camera.setMode(CamMode::FirstPerson);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});  // ...consumed in first person
  EXPECT_EQ(camera.diagnostics().ignoredReports, ignored + 1);
  expectNear(camera.desiredPose().position, before, 1e-6f);
  reportClear(camera);  // now the first-person line
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  expectNear(camera.desiredPose().position, camera.fpcOffset(), 1e-5f);  // the eye
}

TEST(SmartCamera, WithoutSweepReportsTheLimitIsLifted) {
  GameCamera camera = flatCamera();
  camera.setSweepResult(SweepKind::Desired, 5.0f);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  ASSERT_FLOAT_EQ(camera.lineOfSightLimit(), 5.0f);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});  // the game stopped answering
  EXPECT_EQ(camera.lineOfSightLimit(), std::numeric_limits<float>::infinity());
  expectNear(camera.desiredPose().position, {-8, 0, 0}, 1e-5f);
}

TEST(SmartCamera, RejectsAndCountsBadSweepReports) {
  GameCamera camera = flatCamera();
  const std::uint64_t rejected = camera.diagnostics().rejectedInputs;
  camera.setSweepResult(SweepKind::Desired, std::numeric_limits<float>::quiet_NaN());
  camera.setSweepResult(SweepKind::Desired, std::numeric_limits<float>::infinity());
  camera.setSweepResult(SweepKind::Current, -0.5f);
  camera.setSweepResult(static_cast<SweepKind>(7), 1.0f);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, rejected + 4);
  EXPECT_FLOAT_EQ(camera.sphereSweep(static_cast<SweepKind>(7)).radius, 0.0f);  // nothing
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});  // nothing was consumed
  EXPECT_EQ(camera.lineOfSightLimit(), std::numeric_limits<float>::infinity());
  EXPECT_TRUE(camera.pose().position.allFinite());
}

TEST(SmartCamera, CountsAReportForAnEmptySweepAsIgnored) {
  GameCamera camera = flatCamera();
  camera.setMode(CamMode::FirstPerson);
  camera.setFpcOffset({0, 0, 0});  // the eye is the focus: the desired sweep is empty
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  ASSERT_FLOAT_EQ(length(camera.sphereSweep(SweepKind::Desired)), 0.0f);
  const std::uint64_t ignored = camera.diagnostics().ignoredReports;
  camera.setSweepResult(SweepKind::Desired, 0.0f);
  camera.update(kDt, kOrigin, headingVector(0), PadInput{});
  EXPECT_EQ(camera.diagnostics().ignoredReports, ignored + 1);
}

TEST(SmartCamera, RejectsInvalidLineOfSightSettings) {
  GameCamera camera;
  const std::uint64_t rejected = camera.diagnostics().rejectedInputs;
  CameraSettings s;
  s.lineOfSight.clampRadius = -0.1f;
  camera.setSettings(s);
  s = CameraSettings{};
  s.lineOfSight.modeBlendTime = std::numeric_limits<float>::quiet_NaN();
  camera.setSettings(s);
  s = CameraSettings{};
  s.lineOfSight.releaseRate = -1.0f;
  camera.setSettings(s);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, rejected + 3);
  EXPECT_FLOAT_EQ(camera.settings().lineOfSight.clampRadius, 0.2f);
}

}  // namespace
}  // namespace gamecam
