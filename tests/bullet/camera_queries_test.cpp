// CameraQueries against real Bullet worlds of primitives: one answer() per frame answers each
// query type a GameCamera publishes (ray, sphere, line-of-sight sweeps, the guard's motion
// sweep, view probes), with the figures worked by hand, and the filter keeps the player's own
// capsule and ignored objects out of every one of them.
#include <gtest/gtest.h>

#include <gamecam/bullet/camera_queries.h>

#include "bullet_world.h"

namespace gamecam::bullet {
namespace {

using test::BulletWorld;
using V = Eigen::Vector3f;

constexpr int kGlass = 64;

// A wall whose near face is x = -5, behind a player at the origin facing +X.
void addWall(BulletWorld& w) { w.addBox({-6, -10, -10}, {-5, 10, 10}); }

// Third person at angle 0, distance 8: the desired position (-8, 0, 0) for a focus at the origin.
GameCamera flatCamera(Avoidance strategies, const V& focus = {0, 0, 0}) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);  // near-plane sphere 0.138 m
  camera.setAvoidance(strategies);
  camera.setTpcAngle(0.0f);
  camera.setTpcDistance(8.0f);
  camera.update(1.0f / 60, focus, {1, 0, 0}, PadInput{});
  return camera;
}

QueryFilter IgnoringGlass() {
  QueryFilter f;
  f.mask = btBroadphaseProxy::AllFilter ^ kGlass;
  return f;
}

TEST(CameraQueries, AnswerTheRayWithTheNearestFaceTheFilterLetsThrough) {
  BulletWorld w;
  addWall(w);
  w.addBox({-2.5f, -10, -10}, {-2, 10, 10}, kGlass, btBroadphaseProxy::AllFilter);
  GameCamera seesGlass = flatCamera(Avoidance::Ray);
  const QueryReport all = CameraQueries(w.world).answer(seesGlass);
  EXPECT_TRUE(all.rayTested);
  EXPECT_NEAR(all.rayHit, 2.0f, 1e-3f);
  GameCamera camera = flatCamera(Avoidance::Ray);
  const QueryReport r = CameraQueries(w.world, IgnoringGlass()).answer(camera);
  EXPECT_NEAR(r.rayHit, 5.0f, 1e-3f);
  EXPECT_EQ(r.sweepsTested, 0);
  EXPECT_EQ(r.probesTested, 0);
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_NEAR(camera.desiredPose().position.x(), -(5.0f - camera.settings().ray.margin), 1e-3f);
}

TEST(CameraQueries, AnswerNothingForAvoidanceNone) {
  BulletWorld w;
  addWall(w);
  GameCamera camera = flatCamera(Avoidance::None);
  const QueryReport r = CameraQueries(w.world).answer(camera);
  EXPECT_FALSE(r.rayTested);
  EXPECT_EQ(r.sweepsTested, 0);
  EXPECT_FALSE(r.sphereReported);
}

// Two boxes meeting at a corner, faces x = 1 and z = 1; a first-person camera's sphere of
// radius 0.3 at (0.8, 0, 0.8): nearest points (1, 0, 0.8) and (0.8, 0, 1), C_avg (0.9, 0, 0.9).
TEST(CameraQueries, AnswerTheSphereWithTheMeanNearestPoint) {
  BulletWorld w;
  w.addBox({1, -2, -3}, {2, 2, 3});
  w.addBox({-3, -2, 1}, {3, 2, 2});
  GameCamera camera;
  camera.setAvoidance(Avoidance::Sphere);
  camera.setMode(CamMode::FirstPerson);
  camera.setFpcOffset({0, 0, 0});
  camera.update(1.0f / 60, {0.8f, 0, 0.8f}, {1, 0, 0}, PadInput{});
  ASSERT_NEAR(camera.boundingSphere().radius, 0.3f, 1e-6f);
  const QueryReport r = CameraQueries(w.world).answer(camera);
  ASSERT_TRUE(r.sphereReported);
  EXPECT_EQ(r.sphereContacts, 2);
  EXPECT_EQ(r.substeps, 1);
  EXPECT_NEAR((r.avgPoint - V(0.9f, 0, 0.9f)).norm(), 0.0f, 2e-3f);
  EXPECT_NEAR((r.substep - V(0.8f, 0, 0.8f)).norm(), 0.0f, 1e-5f);
}

TEST(CameraQueries, SubstepTheSphereThroughAThinWall) {
  BulletWorld w;
  w.addBox({4.9f, -5, -5}, {5.1f, 5, 5});
  CameraQueries queries(w.world);
  GameCamera camera;
  camera.setAvoidance(Avoidance::Sphere);
  camera.setMode(CamMode::FirstPerson);
  camera.setFpcOffset({0, 0, 0});
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  queries.answer(camera);  // remembers the start
  camera.update(1.0f / 60, {10, 0, 0}, {1, 0, 0}, PadInput{});
  camera.snapToDesired();  // 10 m through the wall in one frame
  const QueryReport r = queries.answer(camera);
  ASSERT_TRUE(r.sphereReported);
  // 34 sub-steps of 10/34 m: the first within 0.3 m of x = 4.9 is k = 16 (x = 4.706)
  EXPECT_EQ(r.substeps, 34);
  EXPECT_NEAR(r.substep.x(), 10.0f * 16 / 34, 1e-4f);
  EXPECT_NEAR(r.avgPoint.x(), 4.9f, 1e-3f);
  queries.reset();
  camera.update(1.0f / 60, {10, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_EQ(queries.answer(camera).substeps, 1) << "after reset(): no previous centre";
}

// The line of sight's sweeps from the focus along -X to (-8, 0, 0): the desired one (radius
// 0.3) touches the face 4.7 m out, the current one (0.2) 4.8 m out. The player's capsule around
// the focus is in the world too: seen, every sweep starts inside it (0 m); left out, 4.7 / 4.8.
TEST(CameraQueries, AnswerTheSweepsAndLeaveThePlayerOut) {
  BulletWorld w;
  addWall(w);
  btTransform at = btTransform::getIdentity();
  w.add(std::make_unique<btCapsuleShape>(0.35f, 1.1f), at, btBroadphaseProxy::CharacterFilter,
        btBroadphaseProxy::AllFilter);
  GameCamera seesPlayer = flatCamera(Avoidance::LineOfSight);
  const QueryReport inside = CameraQueries(w.world).answer(seesPlayer);
  EXPECT_EQ(inside.desiredSweepContact, 0.0f);
  QueryFilter camera;
  camera.mask = btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::CharacterFilter;
  GameCamera cam = flatCamera(Avoidance::LineOfSight);
  const QueryReport r = CameraQueries(w.world, camera).answer(cam);
  EXPECT_EQ(r.sweepsTested, 3);  // desired, current, look-ahead (at rest: no path)
  EXPECT_NEAR(r.desiredSweepContact, 4.7f, 1e-3f);
  EXPECT_NEAR(r.currentSweepContact, 4.8f, 1e-3f);
  EXPECT_NEAR(r.aheadSweepContact, 4.7f, 1e-3f);
  cam.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_NEAR(cam.lineOfSightLimit(), 4.7f, 1e-3f);
}

TEST(CameraQueries, AnswerClearSweepsWithTheirLength) {
  BulletWorld w;
  w.addBox({50, -1, -1}, {51, 1, 1});
  GameCamera camera = flatCamera(Avoidance::LineOfSight);
  const QueryReport r = CameraQueries(w.world).answer(camera);
  EXPECT_EQ(r.sweepsTested, 3);
  EXPECT_EQ(r.desiredSweepContact, -1.0f);
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_EQ(camera.lineOfSightLimit(), std::numeric_limits<float>::infinity());
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 0u);
}

// The smart camera: its view probes (each a sweep and 7 sight segments from where it stopped)
// and the guard's motion sweep. With glass between the player and a target the camera ignores,
// the answers are those of the world without the glass.
TEST(CameraQueries, AnswerTheViewProbesAndTheMotionSweep) {
  BulletWorld w;
  addWall(w);
  GameCamera camera = flatCamera(Avoidance::Smart, {0, 1.2f, 0});
  camera.update(1.0f / 60, {0, 1.2f, 0}, {1, 0, 0}, PadInput{});  // the search starts
  ASSERT_GE(camera.viewProbeCount(), 1);
  GameCamera same = camera;
  const QueryReport r = CameraQueries(w.world).answer(camera);
  EXPECT_EQ(r.probesTested, camera.viewProbeCount());
  EXPECT_EQ(r.probeRays, 7 * camera.viewProbeCount());
  EXPECT_GE(r.sweepsTested, 3);                 // the line of sight's and the guard's
  const ViewProbe& user = camera.viewProbe(0);  // straight back, 8 m: stops 4.7 m out
  EXPECT_NEAR(*sphereSweep(w.world, user.from, user.to, user.radius), 4.7f, 1e-3f);
  EXPECT_GT(r.motionSweepContact, -1.0f - 1e-6f);

  BulletWorld glassy;
  addWall(glassy);
  glassy.addBox({-1.5f, -10, -10}, {-1, 10, 10}, kGlass, btBroadphaseProxy::AllFilter);
  const QueryReport ignoring = CameraQueries(glassy.world, IgnoringGlass()).answer(same);
  EXPECT_EQ(ignoring.probesTested, r.probesTested);
  EXPECT_EQ(ignoring.desiredSweepContact, r.desiredSweepContact);
  EXPECT_EQ(ignoring.motionSweepContact, r.motionSweepContact);
  GameCamera seen = flatCamera(Avoidance::Smart, {0, 1.2f, 0});
  seen.update(1.0f / 60, {0, 1.2f, 0}, {1, 0, 0}, PadInput{});
  const QueryReport glass = CameraQueries(glassy.world).answer(seen);
  EXPECT_NEAR(glass.desiredSweepContact, 0.7f, 1e-3f);  // the glass's face x = -1, 0.3 m off
}

// The guard's sweep: the camera's motion over the next update, published while the player
// walks. A 0.1 m cube centred on the sweep's end is met a radius and 0.05-0.087 m (its face to
// its corner) before the end, or at once when the motion is shorter than that.
TEST(CameraQueries, AnswerTheMotionSweep) {
  GameCamera camera = flatCamera(Avoidance::Smart);
  BulletWorld empty;
  CameraQueries none(empty.world);
  for (int i = 1; i <= 30; ++i) {
    camera.update(1.0f / 60, {0.1f * i, 0, 0}, {1, 0, 0}, PadInput{});
    none.answer(camera);
  }
  const SphereSweep motion = camera.sphereSweep(SweepKind::Motion);
  ASSERT_GT(motion.radius, 0.0f);
  const float length = (motion.to - motion.from).norm();
  ASSERT_GT(length, 0.0f);
  BulletWorld w;
  w.addBox(motion.to - V::Constant(0.05f), motion.to + V::Constant(0.05f));
  const QueryReport r = CameraQueries(w.world).answer(camera);
  const float latest = std::max(0.0f, length - motion.radius - 0.05f);
  const float earliest = std::max(0.0f, length - motion.radius - 0.0867f);
  EXPECT_GE(r.motionSweepContact, earliest - 1e-3f);
  EXPECT_LE(r.motionSweepContact, latest + 1e-3f);
  EXPECT_EQ(r.motionSweepContact,
            sphereSweepHit(w.world, motion.from, motion.to, motion.radius)->distance);
}

}  // namespace
}  // namespace gamecam::bullet
