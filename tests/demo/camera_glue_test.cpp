// The game's half of the thesis interface against real Bullet worlds: the ray's
// t at a known wall, C_avg of a sphere touching two walls, sub-stepping, and the
// ground truth measured independently of what the camera was told.
#include <gtest/gtest.h>

#include <gamecam/bullet/camera_queries.h>

#include "box_scene.h"
#include "ground_truth.h"

namespace gamecam::game {
namespace {

// A wall whose near face is the plane x = -5 (x in [-6, -5]).
render::SceneData wallScene() {
  render::SceneData s;
  test::addBox(s, {-6, -10, -10}, {-5, 10, 10});
  return s;
}

// TPC at angle 0, distance 8: desired (-8, 0, 0) for a player at 0
GameCamera flatCamera(Avoidance strategies) {
  GameCamera camera;
  camera.setAvoidance(strategies);
  camera.setTpcAngle(0.0f);
  camera.setTpcDistance(8.0f);
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  return camera;
}

TEST(CameraGlue, ReportsTheRayHitAtAKnownWall) {
  const render::SceneData scene = wallScene();
  CollisionWorld world(scene);
  bullet::CameraQueries glue(world.bulletWorld());
  GameCamera camera = flatCamera(Avoidance::Ray);
  const bullet::QueryReport r = glue.answer(camera);
  EXPECT_TRUE(r.rayTested);
  EXPECT_NEAR(r.rayHit, 5.0f, 1e-4f);  // from the player along -X to the plane x = -5
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_NEAR(camera.desiredPose().position.x(), -(5.0f - camera.settings().ray.margin), 1e-4f);
}

TEST(CameraGlue, ReportsNothingWithAvoidanceNone) {
  const render::SceneData scene = wallScene();
  CollisionWorld world(scene);
  bullet::CameraQueries glue(world.bulletWorld());
  GameCamera camera = flatCamera(Avoidance::None);
  const bullet::QueryReport r = glue.answer(camera);
  EXPECT_FALSE(r.rayTested);
  EXPECT_EQ(r.sweepsTested, 0);
  EXPECT_FALSE(r.sphereReported);
  EXPECT_EQ(r.rayHit, -1.0f);
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_NEAR(camera.desiredPose().position.x(), -8.0f, 1e-4f);  // walks into the wall
}

// Two walls meeting at a corner: faces x = 1 and z = 1. A sphere of radius 0.3 at
// (0.8, 0, 0.8) touches both; nearest points (1, 0, 0.8) and (0.8, 0, 1); C_avg (0.9, 0, 0.9).
TEST(CameraGlue, ReportsTheMeanNearestPointOfASphereTouchingTwoWalls) {
  render::SceneData scene;
  test::addBox(scene, {1, -2, -3}, {2, 2, 3});
  test::addBox(scene, {-3, -2, 1}, {3, 2, 2});
  CollisionWorld world(scene);
  const SphereContacts c = world.sphereContacts({0.8f, 0, 0.8f}, 0.3f);
  // Each wall face is two triangles; the nearest point of each touching triangle counts.
  ASSERT_GE(c.count, 2);
  EXPECT_NEAR(c.avgPoint.x(), 0.9f, 1e-4f);
  EXPECT_NEAR(c.avgPoint.y(), 0.0f, 1e-4f);
  EXPECT_NEAR(c.avgPoint.z(), 0.9f, 1e-4f);

  // Through the glue: a first-person camera (no ray) whose sphere sits in that corner.
  GameCamera camera;
  camera.setAvoidance(Avoidance::Sphere);
  camera.setMode(CamMode::FirstPerson);
  camera.setFpcOffset({0, 0, 0});
  camera.update(1.0f / 60, {0.8f, 0, 0.8f}, {1, 0, 0}, PadInput{});
  bullet::CameraQueries glue(world.bulletWorld());
  const bullet::QueryReport r = glue.answer(camera);
  ASSERT_TRUE(r.sphereReported);
  EXPECT_NEAR(r.avgPoint.x(), 0.9f, 1e-4f);
  EXPECT_NEAR(r.avgPoint.z(), 0.9f, 1e-4f);
  EXPECT_NEAR((r.substep - Eigen::Vector3f(0.8f, 0, 0.8f)).norm(), 0.0f, 1e-5f);
  // The penalty pushes the camera out of the corner, towards -X and -Z.
  const Eigen::Vector3f before = camera.pose().position;
  camera.update(1.0f / 60, {0.8f, 0, 0.8f}, {1, 0, 0}, PadInput{});
  EXPECT_LT(camera.pose().position.x(), before.x());
  EXPECT_LT(camera.pose().position.z(), before.z());
}

TEST(CameraGlue, SubstepsAFastMoveThroughAThinWall) {
  render::SceneData scene;
  test::addBox(scene, {4.9f, -5, -5}, {5.1f, 5, 5});  // 20 cm thick at x = 5
  CollisionWorld world(scene);
  bullet::CameraQueries glue(world.bulletWorld());
  GameCamera camera;
  camera.setAvoidance(Avoidance::Sphere);
  camera.setMode(CamMode::FirstPerson);
  camera.setFpcOffset({0, 0, 0});
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  glue.answer(camera);  // remembers the start
  camera.update(1.0f / 60, {10, 0, 0}, {1, 0, 0}, PadInput{});
  camera.snapToDesired();  // jumps 10 m through the wall in one frame
  const bullet::QueryReport r = glue.answer(camera);
  ASSERT_TRUE(r.sphereReported);
  EXPECT_GT(r.substeps, 10);
  EXPECT_NEAR(r.substep.x(), 4.9f - 0.3f, 0.31f);  // caught at the wall, not at x = 10
  EXPECT_NEAR(r.avgPoint.x(), 4.9f, 0.21f);
}

TEST(GroundTruth, SeesOcclusionAndPenetrationFromTheLevelItself) {
  const render::SceneData scene = wallScene();
  CollisionWorld world(scene);
  const float r = nearPlaneSphereRadius(0.1f, 50.0f, 16.0f / 9.0f);
  // halfHeight = 0.1 tan 25 = 0.046631; sqrt(0.01 + 0.046631^2 (1 + (16/9)^2)) = 0.138010
  EXPECT_NEAR(r, 0.138010f, 1e-5f);
  const GroundTruth behind = measureGroundTruth(world, {-8, 0, 0}, {0, 0, 0}, r);
  EXPECT_TRUE(behind.occluded);
  EXPECT_EQ(behind.penetration, 0.0f);
  const GroundTruth inside = measureGroundTruth(world, {-5.5f, 0, 0}, {0, 0, 0}, r);
  EXPECT_NEAR(inside.penetration, r + 0.5f, 1e-4f);
  const GroundTruth touching = measureGroundTruth(world, {-4.9f, 0, 0}, {0, 0, 0}, r);
  EXPECT_FALSE(touching.occluded);
  EXPECT_NEAR(touching.penetration, r - 0.1f, 1e-4f);
  const GroundTruth clear = measureGroundTruth(world, {-3, 1, 0}, {0, 0, 0}, r);
  EXPECT_FALSE(clear.occluded);
  EXPECT_EQ(clear.penetration, 0.0f);
}

}  // namespace
}  // namespace gamecam::game
