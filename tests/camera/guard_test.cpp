// The guard's stages with numbers worked by hand: the contact plane, the gradual push out of a
// start contact, the plane kept after later stages, and the motion limit; and through
// GameCamera, that a snap forgets what was found from the old place.
#include "guard.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "camera_test_util.h"
#include "control_routines.h"
#include "motion_limit.h"

namespace gamecam::detail {
namespace {

constexpr double kDt = 1.0 / 60.0;

using test::expectNear;

GuardSettings settings() {
  GuardSettings s;
  s.radius = 0.16f;
  s.extrapolate = 1.0f;
  s.rescueSpeed = 12.0f;
  s.rescueAcceleration = 200.0f;
  s.brakeAcceleration = 3600.0f;  // a camera at 60 m/s stops within 0.5 m: the sweep is the
                                  // extrapolation's, the plane stops it unbraked
  return s;
}

// From the origin towards (1, 0, 0): extrapolated once, the sweep ends at (2, 0, 0).
TEST(Guard, PublishesTheNextMotionExtendedByTheExtrapolation) {
  Guard guard;
  guard.publish(true, {0, 0, 0}, {1, 0, 0}, kDt, settings());
  const SphereSweep s = guard.sweep();
  EXPECT_FLOAT_EQ(s.to.x(), 2.0f);
  EXPECT_FLOAT_EQ(s.radius, 0.16f);
  guard.publish(false, {0, 0, 0}, {1, 0, 0}, kDt, settings());
  EXPECT_FLOAT_EQ(guard.sweep().radius, 0.0f) << "disabled: nothing to test";
}

// 1 m in an update of 0.02 s is 50 m/s; braking at 1000 m/s^2 it needs 50^2 / 2000 = 1.25 m to
// stop: the sweep goes that far beyond the next position, to x = 2.25 (not the extrapolation's 2);
// at 0.02 m an update (1 m/s) the extrapolation's is further.
TEST(Guard, AFastCamerasSweepReachesAsFarAsItNeedsToStop) {
  GuardSettings s = settings();
  s.brakeAcceleration = 1000.0f;
  Guard guard;
  guard.publish(true, {0, 0, 0}, {1, 0, 0}, 0.02, s);
  EXPECT_NEAR(guard.sweep().to.x(), 2.25f, 1e-6f);
  guard.publish(true, {0, 0, 0}, {0.02, 0, 0}, 0.02, s);
  EXPECT_NEAR(guard.sweep().to.x(), 0.04f, 1e-6f);
}

// That sweep meets a wall 2 m on (normal -X): the plane x = 2. The camera integrated to x = 0.8
// at 50 m/s is 1.2 m from it; slowing by a*dt = 20 m/s an update and moving on at the slower
// speed it stops there from v with v^2 / 2000 + v * 0.01 = 1.2, v = sqrt(10^2 + 2400) - 10 = 40
// m/s: braked to 40 m/s, its 5 m/s along the wall kept. At 44 m/s it is left alone: the plane
// stops that within the motion limit (2,250 m/s^2 * 0.02 s = 45 m/s); at 30 m/s too.
TEST(Guard, SlowsACameraFlyingAtAContactSoItCanStopOnItsPlane) {
  GuardSettings s = settings();
  s.brakeAcceleration = 1000.0f;
  s.maxAcceleration = 2250.0f;
  for (const double speed : {50.0, 44.0, 30.0}) {
    Guard guard;
    guard.publish(true, {0, 0, 0}, {1, 0, 0}, 0.02, s);
    guard.report(2.0, {-1, 0, 0});
    Body body;
    body.position = {0.8, 0, 0};
    body.velocity = {speed, 0, 5};
    EXPECT_EQ(guard.constrain(body, 0.02, s), speed > 45.0) << speed;
    EXPECT_NEAR(body.velocity.x(), speed > 45.0 ? 40.0 : speed, 1e-9);
    EXPECT_NEAR(body.velocity.z(), 5.0, 1e-12);
    EXPECT_NEAR(body.position.x(), 0.8, 1e-12) << "only its velocity changes";
  }
}

// A wall met 0.5 m along the sweep, normal -X: the camera integrated to x = 1 at 60 m/s is put
// back on the plane x = 0.5 and loses the 60 m/s into it, not its 5 m/s along it.
TEST(Guard, StopsTheCameraAtTheContactsPlaneAndKeepsItsSlide) {
  Guard guard;
  guard.publish(true, {0, 0, 0}, {1, 0, 0}, kDt, settings());
  guard.report(0.5, {-1, 0, 0});
  Body body;
  body.position = {1, 0, 0};
  body.velocity = {60, 0, 5};
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  EXPECT_NEAR(body.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(body.velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(body.velocity.z(), 5.0, 1e-12);
  // a later stage carries it to x = 0.9: the plane still holds
  body.position = {0.9, 0, 0.2};
  EXPECT_TRUE(guard.keepPlane(body));
  EXPECT_NEAR(body.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(body.position.z(), 0.2, 1e-12);
  // on the free side nothing moves
  body.position = {0.3, 0, 0};
  EXPECT_FALSE(guard.keepPlane(body));
  EXPECT_NEAR(body.position.x(), 0.3, 1e-12);
  guard.reset();
  body.position = {0.9, 0, 0};
  EXPECT_FALSE(guard.keepPlane(body)) << "a reset forgets the plane";
}

TEST(Guard, LeavesAClearMotionAlone) {
  Guard guard;
  guard.publish(true, {0, 0, 0}, {1, 0, 0}, kDt, settings());
  guard.report(2.0, {0, 0, 0});  // the sweep's whole length: clear
  Body body;
  body.position = {1, 0, 0};
  EXPECT_FALSE(guard.constrain(body, kDt, settings()));
  EXPECT_FALSE(guard.keepPlane(body));
  EXPECT_EQ(body.position.x(), 1.0);
}

// Touching the floor (normal +Y) at the sweep's start, four updates at rest: the way out's speed
// grows by 200 m/s^2 x 1/60 s = 3.333 m/s an update up to 12 m/s, so the camera rises
// 0.0556, 0.1111, 0.1667 then 0.2 m (12/60): at 0.0556, 0.1667, 0.3333, 0.5333 m.
TEST(Guard, MovesACameraTouchingGeometryOutAtARampedSpeed) {
  Guard guard;
  Body body;
  const double expected[] = {0.05556, 0.16667, 0.33333, 0.53333};
  for (double y : expected) {
    guard.publish(true, body.position, body.position + Eigen::Vector3d(1, 0, 0), kDt, settings());
    guard.report(0.0, {0, 1, 0});
    EXPECT_TRUE(guard.constrain(body, kDt, settings()));
    EXPECT_NEAR(body.position.y(), y, 1e-5);
  }
  // clear again: the ramp starts from zero next time
  guard.publish(true, body.position, body.position + Eigen::Vector3d(1, 0, 0), kDt, settings());
  guard.report(2.0, {0, 0, 0});
  EXPECT_FALSE(guard.constrain(body, kDt, settings()));
  guard.publish(true, body.position, body.position + Eigen::Vector3d(1, 0, 0), kDt, settings());
  guard.report(0.0, {0, 1, 0});
  guard.constrain(body, kDt, settings());
  EXPECT_NEAR(body.position.y(), 0.53333 + 0.05556, 1e-5);
}

// Touching at the start (normal +Y) while another stage (the line of sight's rescue) moved the
// camera 0.3 m down into the floor this update: the way out still takes it 3.333 m/s x 1/60 s =
// 0.0556 m above where it started, the plane going out with it (before, the plane through the
// start held it at y = 0 however long the rescue pulled: 60 frames 0.13 m deep on a level).
TEST(Guard, AWayOutIsNotUndoneByAnotherStagesMoveIn) {
  Guard guard;
  Body body;
  guard.publish(true, body.position, body.position + Eigen::Vector3d(0, -1, 0), kDt, settings());
  guard.report(0.0, {0, 1, 0});
  body.position.y() = -0.3;
  body.velocity = {0, -12, 0};
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  EXPECT_NEAR(body.position.y(), 0.05556, 1e-5);
  EXPECT_NEAR(body.velocity.y(), 0.0, 1e-12);
}

// A sweep from y = 0.5 down meets the floor 0.5 m along (normal +Y): the plane y = 0 holds the
// sphere touching the floor. The next sweep starts there and touches at its start with the same
// normal: that is the touch, not a camera inside, so the plane stays at y = 0 (pushed to 0.0556
// it would come back the update after: a camera on a roof over the player jittered 5.6 cm at
// 30 Hz). A start contact with another normal (a second face, a corner) is a camera inside:
// out by 0.1111 m (the ramp's second update) past where it started, the floor's plane held too
// (an inside corner): from (0, -0.3, 0) out of the new plane to (0.210667, -0.019111, 0), then
// onto the floor, (0.210667, 0, 0).
TEST(Guard, ASphereHeldTouchingAFaceIsNotPushedOffIt) {
  Guard guard;
  Body body;
  body.position = {0, 0.5, 0};
  guard.publish(true, body.position, {0, -0.5, 0}, kDt, settings());
  guard.report(0.5, {0, 1, 0});
  body.position.y() = -0.2;
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  EXPECT_NEAR(body.position.y(), 0.0, 1e-12);
  guard.publish(true, body.position, {0, -1, 0}, kDt, settings());
  guard.report(0.0, {0, 1, 0});
  body.position.y() = -0.3;
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  EXPECT_NEAR(body.position.y(), 0.0, 1e-12);
  guard.publish(true, body.position, {0, -1, 0}, kDt, settings());
  guard.report(0.0, {0.6, 0.8, 0});
  body.position = {0, -0.3, 0};
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  expectNear(body.position, {0.210667, 0, 0}, 1e-6);
}

// The first sweep, from (0.5, 0, 0.5) towards -X, meets the wall whose sphere-centre plane is
// x = 0 (normal +X) 0.5 m on: a body integrated to (-0.3, 0, z) is held on it at (0, 0, z).
void holdOnTheWall(Guard& guard, Body& body, double z) {
  guard.publish(true, {0.5, 0, 0.5}, {-0.5, 0, 0.5}, kDt, settings());
  guard.report(0.5, {1, 0, 0});
  body.position = {-0.3, 0, z};
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  EXPECT_NEAR(body.position.x(), 0.0, 1e-12);
}

// An inside corner: a wall whose sphere-centre plane is x = 0 (normal +X) and a floor-like face
// with z = 0 (normal +Z). The first sweep meets the wall at (0, 0, 0.5): the camera is held on
// x = 0 at (0, 0, 0.4). The next, from there down -Z, meets the second face at (0, 0, 0): both
// planes hold, so a body integrated to (-0.2, 0, -0.3) at (-5, 1, -5) m/s ends at (0, 0, 0)
// with (0, 1, 0) m/s. One plane at a time, it stayed 0.2 m into the wall (x = -0.2) moving on
// into it at 5 m/s.
TEST(Guard, KeepsBothFacesOfAnInsideCorner) {
  Guard guard;
  Body body;
  holdOnTheWall(guard, body, 0.4);
  guard.publish(true, body.position, {0, 0, -0.1}, kDt, settings());  // extrapolated to z = -0.6
  guard.report(0.4, {0, 0, 1});
  body.position = {-0.2, 0, -0.3};
  body.velocity = {-5, 1, -5};
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  expectNear(body.position, {0, 0, 0}, 1e-12);
  expectNear(body.velocity, {0, 1, 0}, 1e-12);
  // a later stage carries it into the corner again: both still hold
  body.position = {-0.1, 0.2, -0.1};
  EXPECT_TRUE(guard.keepPlane(body));
  expectNear(body.position, {0, 0.2, 0}, 1e-12);
}

// A wedge of 70 deg: the wall x = 0 (normal +X) and a face through the origin with normal
// n = (cos 110, 0, sin 110) = (-0.3420, 0, 0.9397). From (0, 0, 0.5) along -n the sphere meets
// it 0.5 sin 110 = 0.4698 m on. A body at (-0.1, 0.3, -0.2) pushed out of that face, to
// (-0.1526, 0.3, -0.0555), lies behind the wall; pushed out of the wall, to (0, 0.3, -0.0555),
// behind the face again: it goes to the nearest point of the line the two share, the Y axis,
// (0, 0.3, 0), and its velocity (-1, 2, -1) m/s along that line, (0, 2, 0).
TEST(Guard, PutsACameraInASharpWedgeOnItsCrease) {
  Guard guard;
  Body body;
  holdOnTheWall(guard, body, 0.5);
  const double a = 110.0 * 3.14159265358979323846 / 180.0;
  const Eigen::Vector3d n(std::cos(a), 0, std::sin(a));
  guard.publish(true, body.position, Eigen::Vector3d(0, 0, 0.5) - n * 0.25, kDt, settings());
  guard.report(0.5 * std::sin(a), n);
  body.position = {-0.1, 0.3, -0.2};
  body.velocity = {-1, 2, -1};
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  expectNear(body.position, {0, 0.3, 0}, 1e-9);
  expectNear(body.velocity, {0, 2, 0}, 1e-9);
}

// An outside corner: a block with x < 0, z > 0, its faces' sphere-centre planes x = 0 (normal
// +X, for z > 0) and z = -0.16 (normal -Z, for x < 0). Held on x = 0 at (0, 0, 0.5), then come
// down to (0, 0, -0.3), the camera sweeps round towards (-0.6, 0, 0.1) and meets the second face
// at (-0.21, 0, -0.16): behind the wall's plane, so the wall's face ends there and its plane is
// let go: a body integrated to (-0.5, 0, 0) is put only on z = -0.16, at (-0.5, 0, -0.16).
TEST(Guard, LetsACameraGoRoundAnOutsideCorner) {
  Guard guard;
  Body body;
  holdOnTheWall(guard, body, 0.5);
  guard.publish(true, {0, 0, -0.3}, {-0.3, 0, -0.1}, kDt,
                settings());  // extrapolated: (-0.6, 0, 0.1)
  guard.report(0.35 * std::sqrt(0.52), {0, 0, -1});
  body.position = {-0.5, 0, 0};
  EXPECT_TRUE(guard.constrain(body, kDt, settings()));
  expectNear(body.position, {-0.5, 0, -0.16}, 1e-9);
}

// A slot: after the wall x = 0 (normal +X) the sweep meets the facing wall x = 0.3 (normal -X):
// the old plane is let go (held between both, a slot narrower than the sphere would shake it):
// a body integrated to (-0.1, 0, 0.5), on the free side of the new plane, stays there.
TEST(Guard, LetsGoOfAFacingWallInASlot) {
  Guard guard;
  Body body;
  holdOnTheWall(guard, body, 0.5);
  guard.publish(true, {0, 0, 0.5}, {0.25, 0, 0.5}, kDt, settings());  // extrapolated to x = 0.5
  guard.report(0.3, {-1, 0, 0});
  body.position = {-0.1, 0, 0.5};
  EXPECT_FALSE(guard.constrain(body, kDt, settings()));
  expectNear(body.position, {-0.1, 0, 0.5}, 1e-12);
}

// dt 0.01 s, at most 3000 m/s^2: the velocity changes by at most 30 m/s an update.
TEST(MotionLimit, BoundsTheChangeOfVelocityBetweenUpdates) {
  MotionLimit limit;
  limit.reset();  // at rest
  Body body;
  limit.begin(body);
  body.position = {1, 0, 0};  // 100 m/s from rest: held to 30 m/s, 0.3 m
  EXPECT_TRUE(limit.limit(body, 0.01, 3000.0));
  EXPECT_NEAR(body.position.x(), 0.3, 1e-12);
  EXPECT_NEAR(body.velocity.x(), 30.0, 1e-9);
  limit.begin(body);
  body.position = {0.8, 0, 0};  // 50 m/s: a change of 20, free
  EXPECT_FALSE(limit.limit(body, 0.01, 3000.0));
  EXPECT_NEAR(body.position.x(), 0.8, 1e-12);
  limit.begin(body);  // stopped dead: only to 20 m/s, 0.2 m on
  EXPECT_TRUE(limit.limit(body, 0.01, 3000.0));
  EXPECT_NEAR(body.position.x(), 1.0, 1e-12);
  // the change is bounded as a vector: (20, 0, 0) to (20, 40, 0) becomes (20, 30, 0)
  limit.begin(body);
  body.position += Eigen::Vector3d(0.2, 0.4, 0);
  EXPECT_TRUE(limit.limit(body, 0.01, 3000.0));
  EXPECT_NEAR(limit.lastVelocity().x(), 20.0, 1e-9);
  EXPECT_NEAR(limit.lastVelocity().y(), 30.0, 1e-9);
  // an update it does not apply to is taken as it is
  limit.begin(body);
  body.position += Eigen::Vector3d(0, -5, 0);
  limit.track(body, 0.01);
  EXPECT_NEAR(limit.lastVelocity().y(), -500.0, 1e-9);
}

}  // namespace
}  // namespace gamecam::detail

namespace gamecam {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Two cameras follow a player walking along +X; one's guard then finds it touching a floor (its
// motion sweep's contact at 0, normal up) and the game snaps both to their desired poses. The
// next update starts there for both: the old contact (found from the old place) does not push
// the one up.
TEST(GuardedCamera, ASnapForgetsTheContactFoundFromTheOldPlace) {
  GameCamera touched;
  GameCamera clear;
  for (GameCamera* c : {&touched, &clear}) {
    c->initialize(16.0f / 9.0f, 50.0f);
    c->setAvoidance(Avoidance::Guard);
    c->setTpcAngle(0.0f);
    c->setTpcDistance(8.0f);
  }
  const Eigen::Vector3f look(1, 0, 0);
  Eigen::Vector3f player(0, 1.2f, 0);
  for (int i = 0; i < 30; ++i) {
    player.x() += 3.0f / 60;
    touched.update(1.0f / 60, player, look, PadInput{});
    clear.update(1.0f / 60, player, look, PadInput{});
  }
  ASSERT_GT(touched.sphereSweep(SweepKind::Motion).radius, 0.0f);
  touched.setSweepResult(SweepKind::Motion, 0.0f, Eigen::Vector3f(0, 1, 0));
  touched.snapToDesired();
  clear.snapToDesired();
  player.x() += 3.0f / 60;
  touched.update(1.0f / 60, player, look, PadInput{});
  clear.update(1.0f / 60, player, look, PadInput{});
  EXPECT_LT((touched.pose().position - clear.pose().position).norm(), 1e-4f);
}

// The line of sight's desired sweep touches 0.5 m from the player (its sweep to the camera and
// the view probes, from where the player will be, find their lines clear): a line blocked
// nearer than a framed shot gives no
// shot however far the camera is pulled in, so under the search the line of sight pulls it in
// no further than where the player would fill the picture (about 2.6 m at 30 deg here), not to
// 0.5 m, and the search is left to swing. The line of sight alone pulls it in to the contact.
// Answers the camera's queries: the desired sweep touching `at` m out, the rest clear.
void answerWithTheDesiredLineBlocked(GameCamera& camera, float at) {
  const SphereSweep d = camera.sphereSweep(SweepKind::Desired);
  camera.setSweepResult(SweepKind::Desired, std::min(at, (d.to - d.from).norm()));
  const SphereSweep c = camera.sphereSweep(SweepKind::Current);
  camera.setSweepResult(SweepKind::Current, (c.to - c.from).norm());
  const SphereSweep m = camera.sphereSweep(SweepKind::Motion);
  if (m.radius > 0) camera.setSweepResult(SweepKind::Motion, (m.to - m.from).norm());
  for (int p = 0; p < camera.viewProbeCount(); ++p) {
    const ViewProbe& probe = camera.viewProbe(p);
    camera.setViewProbeResult(p, (probe.to - probe.from).norm(), 0u);
  }
}

double distanceAfterBlockedLines(Avoidance avoidance) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setAvoidance(avoidance);
  camera.setTpcAngle(30.0f);
  camera.setTpcDistance(8.0f);
  const Eigen::Vector3f focus(0, 1.2f, 0);
  for (int i = 0; i < 180; ++i) {
    camera.update(1.0f / 60, focus, Eigen::Vector3f(1, 0, 0), PadInput{});
    answerWithTheDesiredLineBlocked(camera, 0.5f);
  }
  return (camera.pose().position - focus).norm();
}

TEST(GuardedCamera, IsNotPulledInNearerThanAFramedShotUnderTheSearch) {
  const double searched = distanceAfterBlockedLines(Avoidance::Smart);
  EXPECT_GT(searched, 2.0);
  EXPECT_LT(searched, 3.5);
  EXPECT_LT(distanceAfterBlockedLines(Avoidance::LineOfSight), 0.8);
}

// Switched to first person, the camera flies into the head on a 0.8 s path (enterTime). Its
// motion sweep touching geometry 0.2 s in (contact 0, normal +X) ends the flight at once: the
// next update puts the camera in the head (the routine's first-person position, F + the offset
// (0, 1.5, 0) here, at rest), where a path followed on would have gone through the wall. Without
// the contact it is still more than 3 m out.
double distanceFromHeadAfterAContact(bool contact) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setAvoidance(Avoidance::Smart);
  camera.setTpcDistance(8.0f);
  const Eigen::Vector3f player(0, 0, 0), look(1, 0, 0);
  for (int i = 0; i < 60; ++i) camera.update(1.0f / 60, player, look, PadInput{});
  camera.setMode(CamMode::FirstPerson);
  for (int i = 0; i < 12; ++i) {
    camera.update(1.0f / 60, player, look, PadInput{});
    const SphereSweep m = camera.sphereSweep(SweepKind::Motion);
    if (m.radius > 0) {
      camera.setSweepResult(SweepKind::Motion, contact && i == 11 ? 0.0f : (m.to - m.from).norm(),
                            Eigen::Vector3f(1, 0, 0));
    }
  }
  camera.update(1.0f / 60, player, look, PadInput{});
  return (camera.pose().position - Eigen::Vector3f(0, 1.5f, 0)).norm();
}

TEST(GuardedCamera, AFlightIntoTheHeadThatMeetsGeometryEndsInTheHead) {
  EXPECT_LT(distanceFromHeadAfterAContact(true), 1e-5);
  EXPECT_GT(distanceFromHeadAfterAContact(false), 3.0);
}

// Answers every sweep and view probe the camera published with `contact(from, to, radius)`
// (metres from `from`; the sweeps' normal +X, every sight target seen).
template <typename Contact>
void answerAll(GameCamera& camera, const Contact& contact) {
  for (SweepKind k : {SweepKind::Desired, SweepKind::Current, SweepKind::Motion}) {
    const SphereSweep w = camera.sphereSweep(k);
    if (w.radius > 0) {
      camera.setSweepResult(k, contact(w.from, w.to, w.radius), Eigen::Vector3f(1, 0, 0));
    }
  }
  for (int p = 0; p < camera.viewProbeCount(); ++p) {
    const ViewProbe& probe = camera.viewProbe(p);
    camera.setViewProbeResult(p, contact(probe.from, probe.to, probe.radius), 0u);
  }
}

float clearContact(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float) {
  return (to - from).norm();
}

// A camera under Smart 8 m behind the player at 30 deg, the line of sight's desired sweep
// touching 0.5 m out (the view probes clear: the camera waits about 2.6 m out,
// IsNotPulledInNearerThanAFramedShotUnderTheSearch), switches to first person. The flight into the
// head is followed exactly from where the camera is: its first update moves it by the
// smootherstep's start, k(1/48) = 9.0e-5 of the ~2.5 m way, not on to the line of sight's limit
// (0.588 m from the focus), which would have taken it through what blocks the line in one update.
TEST(GuardedCamera, AFlightIntoTheHeadIsNotPulledInThroughABlockedLine) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setAvoidance(Avoidance::Smart);
  camera.setTpcAngle(30.0f);
  camera.setTpcDistance(8.0f);
  const Eigen::Vector3f focus(0, 1.2f, 0), look(1, 0, 0);
  for (int i = 0; i < 180; ++i) {
    camera.update(1.0f / 60, focus, look, PadInput{});
    answerWithTheDesiredLineBlocked(camera, 0.5f);
  }
  const Eigen::Vector3f before = camera.pose().position;
  ASSERT_GT((before - focus).norm(), 2.0f);
  camera.setMode(CamMode::FirstPerson);
  camera.update(1.0f / 60, focus, look, PadInput{});
  EXPECT_LT((camera.pose().position - before).norm(), 1e-3f);
}

// The player walks along +X at 3 m/s; the camera (Smart) switches to first person. The flight
// in goes with the player from its first update, so that update's motion sweep reaches
// 3 m/s x 1/60 s = 0.05 m along +X, doubled by the extrapolation (1 update): 0.1 m, plus the
// smootherstep's 2.3e-4 of the way in per update (the body itself has not moved yet: a sweep
// by the body's velocity alone would be 0 m long).
TEST(GuardedCamera, TheFirstUpdateOfTheFlightIntoTheHeadSweepsThePlayersMotion) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setAvoidance(Avoidance::Smart);
  camera.setTpcDistance(8.0f);
  const Eigen::Vector3f look(1, 0, 0);
  Eigen::Vector3f player(0, 1.2f, 0);
  const auto walk = [&] {
    player.x() += 3.0f / 60;
    camera.update(1.0f / 60, player, look, PadInput{});
    answerAll(camera, clearContact);
  };
  for (int i = 0; i < 60; ++i) walk();
  camera.setMode(CamMode::FirstPerson);
  walk();
  const SphereSweep m = camera.sphereSweep(SweepKind::Motion);
  ASSERT_GT(m.radius, 0.0f);
  EXPECT_NEAR(m.to.x() - m.from.x(), 0.1f, 0.005f);
}

// A camera under Smart, 8 m at 30 deg in third person, the eye 0.45 m above the focus (the
// demo's), the player at the focus (0, 1.2, 0) looking along +X, a wall behind it: the plane
// x = -0.5, every sweep and probe heading into it stopping where its sphere touches it, the
// others clear. It has played a second of first person and just switched to third person.
struct LeavingTheHeadBeforeAWall {
  static constexpr float kWall = -0.5f;
  const Eigen::Vector3f focus{0, 1.2f, 0}, look{1, 0, 0};
  GameCamera camera;

  explicit LeavingTheHeadBeforeAWall(const CameraSettings& settings) : camera(settings) {
    camera.initialize(16.0f / 9.0f, 50.0f);
    camera.setAvoidance(Avoidance::Smart);
    camera.setTpcAngle(30.0f);
    camera.setTpcDistance(8.0f);
    camera.setFpcOffset(Eigen::Vector3f(0, 0.45f, 0));
    camera.setMode(CamMode::FirstPerson);
    for (int i = 0; i < 60; ++i) step();
    camera.setMode(CamMode::ThirdPerson);
  }
  static float contact(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float radius) {
    const float length = (to - from).norm();
    if (!(length > 0.0f)) return 0.0f;
    const float dx = (to.x() - from.x()) / length;
    if (dx >= 0.0f) return length;
    return std::clamp((from.x() - (kWall + radius)) / -dx, 0.0f, length);
  }
  void step() {
    camera.update(1.0f / 60, focus, look, PadInput{});
    answerAll(camera, contact);
  }
};

// Before the wall (LeavingTheHeadBeforeAWall) the switch to third person finds the user's line
// (behind, 30 deg up) blocked at 0.588 m (the line of sight's floor), the camera 0.458 m out, a
// framed shot needing about 2.5 m. The way out waits in the head. The viewpoint raised by 50 deg
// (80 deg up: its 0.3 m probe meets the wall 0.2 / cos 80 = 1.152 m out) is no good shot: from
// there the head fills the picture. The swung ones are clear; after 5 updates the way out leaves
// along the one swung 90 deg, and 0.5 s after the switch the camera is 4.41 m from the focus
// beside the player, 29 deg up, in front of the wall. Given up at once instead (exitPatience 0:
// the spring takes the camera on from the head) it is held 1.43 m from the focus, short of a
// framed shot (0.57-0.72 m near the floor while the way out left at the user's 30 deg; 1.34 m
// before the framed distance from further out was estimated twice; it rises to 70 deg now).
Eigen::Vector3f offsetAfterLeavingTheHeadBeforeAWall(float exitPatience) {
  CameraSettings s;
  s.search.exitPatience = exitPatience;
  LeavingTheHeadBeforeAWall scene(s);
  for (int i = 0; i < 30; ++i) {
    scene.step();
    EXPECT_GT(scene.camera.pose().position.x(), scene.kWall) << "update " << i;
  }
  return scene.camera.pose().position - scene.focus;
}

TEST(GuardedCamera, AWayOutOfTheHeadBlockedByAWallLeavesAlongAnotherLine) {
  const Eigen::Vector3f waited = offsetAfterLeavingTheHeadBeforeAWall(0.2f);
  EXPECT_NEAR(waited.norm(), 4.41, 0.05);
  EXPECT_LT(waited.z(), -0.8f * waited.norm());  // beside the player (the user's line: -X)
  EXPECT_LT(offsetAfterLeavingTheHeadBeforeAWall(0.0f).norm(), 2.0);  // a framed shot: ~2.5 m
}

// The keep-out moves a camera that came in nearer than a framed shot out along its own line,
// but only into space a sweep proved free. Under the search the current sweep is therefore
// published out to the desired distance along the camera's line (the line of sight alone:
// to where the camera will be). Settled 3 m out (every sweep and probe answered clear), the
// user zooms out to 8 m: the next current sweep runs from the focus along the camera's line to
// 8 m while the camera is still about 3 m out.
float currentSweepAfterAZoomOut(Avoidance avoidance, float& cameraDistance) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setAvoidance(avoidance);
  camera.setTpcAngle(30.0f);
  camera.setTpcDistance(3.0f);
  const Eigen::Vector3f focus(0, 1.2f, 0), look(1, 0, 0);
  for (int i = 0; i < 120; ++i) {
    camera.update(1.0f / 60, focus, look, PadInput{});
    answerAll(camera, clearContact);
  }
  camera.setTpcDistance(8.0f);
  camera.update(1.0f / 60, focus, look, PadInput{});
  cameraDistance = (camera.pose().position - focus).norm();
  const SphereSweep current = camera.sphereSweep(SweepKind::Current);
  EXPECT_LT((current.from - focus).norm(), 1e-5f);
  // along the camera's line
  EXPECT_GT(
      (current.to - current.from).normalized().dot((camera.pose().position - focus).normalized()),
      0.999f);
  return (current.to - current.from).norm();
}

TEST(GuardedCamera, UnderTheSearchTheCurrentSweepReachesOutToTheDesiredDistance) {
  float searched = 0.0f, alone = 0.0f;
  EXPECT_NEAR(currentSweepAfterAZoomOut(Avoidance::Smart, searched), 8.0f, 1e-3f);
  EXPECT_LT(searched, 3.5f);
  EXPECT_LT(currentSweepAfterAZoomOut(Avoidance::LineOfSight | Avoidance::Guard, alone), 3.5f);
  EXPECT_LT(alone, 3.5f);
}

// On the way out of the head the aim turns with exitAimStiffness (6400/s^2) instead of the
// search's aimStiffness (1600). Before the wall (LeavingTheHeadBeforeAWall) the view turns from
// level down to the player while the way out waits in the head, then follows the camera out
// along the line swung 90 deg. The angle between the view and the focus 2 updates after the
// switch: 16.3 deg (71.0 with 400); 6 updates (0.1 s) after it 0.57 deg, and 33.0 with 400 (6.9
// with 1600, the default before 25 Dec 2026); 17 updates (0.28 s) after it, the camera on its
// way out sideways, 0.43 against 15.1 (2.9).
// The angle (deg) between the view of `pose` and the line from it to `focus`.
double aimOffDeg(const CameraPose& pose, const Eigen::Vector3f& focus) {
  const Eigen::Vector3d forward = detail::lookDirection(pose.yawDeg, pose.pitchDeg);
  const Eigen::Vector3d toFocus = (focus - pose.position).cast<double>().normalized();
  return std::acos(std::clamp(forward.dot(toFocus), -1.0, 1.0)) / kDeg;
}

std::vector<double> aimErrorsLeavingTheHeadBeforeAWall(float exitAimStiffness) {
  CameraSettings s;
  s.search.exitAimStiffness = exitAimStiffness;
  LeavingTheHeadBeforeAWall scene(s);
  std::vector<double> errors;
  for (int i = 0; i < 20; ++i) {
    scene.step();
    const CameraPose p = scene.camera.pose();
    errors.push_back((scene.focus - p.position).norm() < 0.3 ? 0.0 : aimOffDeg(p, scene.focus));
  }
  return errors;
}

TEST(GuardedCamera, TheAimTurnsRoundFastOnTheWayOutOfTheHead) {
  const std::vector<double> fast =
      aimErrorsLeavingTheHeadBeforeAWall(CameraSettings{}.search.exitAimStiffness);
  const std::vector<double> slow = aimErrorsLeavingTheHeadBeforeAWall(400.0f);
  EXPECT_LT(fast[1], 20.0);
  EXPECT_LT(fast[5], 2.0);
  EXPECT_GT(slow[5], 20.0);
  EXPECT_LT(fast[16], 1.0);
  EXPECT_GT(slow[16], 10.0);
}

// A camera under Smart 3 m behind the player at 30 deg in open space (every query clear), the
// player looking along +X: after 1 s at rest the player strafes across the view at 5 m/s for
// 0.5 s and stops. The largest angle between the view and the focus from the start: 4.2 deg
// with the default aim (1600/s^2), 7.2 deg with the 400/s^2 it had before (the lag that put
// close shots' players too big or at the picture's edge).
double largestAimErrorWhileStrafing(float aimStiffness) {
  CameraSettings s;
  s.search.aimStiffness = aimStiffness;
  GameCamera camera(s);
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setAvoidance(Avoidance::Smart);
  camera.setTpcAngle(30.0f);
  camera.setTpcDistance(3.0f);
  const Eigen::Vector3f look(1, 0, 0);
  double largest = 0.0;
  Eigen::Vector3f focus(0, 1.2f, 0);
  for (int i = 0; i < 120; ++i) {
    if (i >= 60 && i < 90) focus.z() += 5.0f / 60.0f;  // 0.5 s at 5 m/s from rest, then still
    camera.update(1.0f / 60, focus, look, PadInput{});
    answerAll(camera, clearContact);
    if (i < 60) continue;
    largest = std::max(largest, aimOffDeg(camera.pose(), focus));
  }
  return largest;
}

TEST(GuardedCamera, TheAimKeepsAStrafingPlayerNearTheCentre) {
  EXPECT_LT(largestAimErrorWhileStrafing(CameraSettings{}.search.aimStiffness), 5.0);
  EXPECT_GT(largestAimErrorWhileStrafing(400.0f), 6.5);
}

}  // namespace
}  // namespace gamecam
