// The intersection ray and its corrections (eqs. 4.1-4.8 with the margin),
// through the free functions and through GameCamera's report interface.
#include "ray_correction.h"

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

using test::expectNear;
using test::headingVector;

TEST(ThirdPersonRay, RunsFromThePlayerToTheDesiredPosition) {
  const detail::RayD r = detail::thirdPersonRay({1, 2, 3}, {-2, 6, 3});
  EXPECT_NEAR((r.position - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.direction - Eigen::Vector3d(-0.6, 0.8, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.maxT, 5.0);
}

TEST(ThirdPersonRay, HitMovesTheDesiredPositionToTheHitMinusTheMargin) {
  const detail::RayD r = detail::thirdPersonRay({1, 2, 3}, {-2, 6, 3});
  const Eigen::Vector3d p = detail::correctThirdPerson(r, 2.5, 0.5);  // 2 m along (-0.6, 0.8)
  EXPECT_NEAR((p - Eigen::Vector3d(-0.2, 3.6, 3.0)).norm(), 0.0, 1e-12);
  // A hit closer than the margin puts the camera on the player, never behind it.
  EXPECT_NEAR((detail::correctThirdPerson(r, 0.2, 0.5) - r.position).norm(), 0.0, 1e-12);
  // Margin 0 reproduces the thesis (eq. 4.4).
  EXPECT_NEAR((detail::correctThirdPerson(r, 5.0, 0.0) - Eigen::Vector3d(-2, 6, 3)).norm(), 0.0,
              1e-12);
}

// L = (-1,-1,-1)/sqrt(3); maxT 5, t 2: P_des - L * 3 = P_des + sqrt(3) * (1, 1, 1).
TEST(IsometricRay, HitBacksTheCameraOffAlongItsLookDirection) {
  const Eigen::Vector3d l = Eigen::Vector3d(-1, -1, -1).normalized();
  const detail::RayD r = detail::isometricRay({10, 10, 10}, l, 5.0);
  EXPECT_DOUBLE_EQ(r.maxT, 5.0);
  EXPECT_NEAR((r.position - Eigen::Vector3d(10, 10, 10)).norm(), 0.0, 1e-12);
  const Eigen::Vector3d p = detail::correctIsometric({10, 10, 10}, l, 5.0, 2.0);
  const double s = 1.7320508075688772;
  EXPECT_NEAR((p - Eigen::Vector3d(10 + s, 10 + s, 10 + s)).norm(), 0.0, 1e-12);
}

// A third-person camera at angle 0, distance 8, player at the origin facing +X:
// desired (-8, 0, 0); the ray runs from the origin along -X with maxT 8.
GameCamera flatThirdPerson() {
  GameCamera camera;
  camera.setTpcAngle(0.0f);
  camera.setTpcDistance(8.0f);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  return camera;
}

TEST(GameCameraRay, ThirdPersonPublishesThePlayerToDesiredRay) {
  GameCamera camera = flatThirdPerson();
  const Ray r = camera.intersectionRay();
  expectNear(r.position, {0, 0, 0}, 1e-6f);
  expectNear(r.direction, {-1, 0, 0}, 1e-6f);
  EXPECT_NEAR(r.maxT, 8.0f, 1e-5f);
}

TEST(GameCameraRay, AReportedHitCorrectsTheDesiredPoseOnce) {
  GameCamera camera = flatThirdPerson();
  camera.setRayCastParameter(5.0f);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  expectNear(camera.desiredPose().position, {-4.7f, 0, 0}, 1e-5f);  // 5 - margin 0.3
  // The published ray still tests the full line of sight.
  EXPECT_NEAR(camera.intersectionRay().maxT, 8.0f, 1e-5f);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});  // no report: consumed
  expectNear(camera.desiredPose().position, {-8.0f, 0, 0}, 1e-5f);
}

TEST(GameCameraRay, IgnoresNonPositiveAndOutOfRangeParameters) {
  for (float t : {0.0f, -1.0f, 8.0f, 9.0f}) {
    GameCamera camera = flatThirdPerson();
    camera.setRayCastParameter(t);
    camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
    expectNear(camera.desiredPose().position, {-8.0f, 0, 0}, 1e-5f);
  }
  GameCamera camera = flatThirdPerson();
  camera.setRayCastParameter(8.5f);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  EXPECT_EQ(camera.diagnostics().ignoredReports, 1u);
}

TEST(GameCameraRay, ALaterNoHitReportCancelsAnEarlierHit) {
  GameCamera camera = flatThirdPerson();
  camera.setRayCastParameter(5.0f);
  camera.setRayCastParameter(-1.0f);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  expectNear(camera.desiredPose().position, {-8.0f, 0, 0}, 1e-5f);
}

TEST(GameCameraRay, IsometricHitBacksOff) {
  GameCamera camera;
  camera.setMode(CamMode::Isometric);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  const Ray r = camera.intersectionRay();
  EXPECT_NEAR(r.maxT, camera.settings().ray.icClearance, 1e-6f);
  expectNear(r.position, {34.641016f, 34.641016f, 34.641016f}, 1e-4f);
  camera.setRayCastParameter(2.0f);  // geometry 2 m in front: back off 3 m along -L
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  const float s = 34.641016f + 1.7320508f;
  expectNear(camera.desiredPose().position, {s, s, s}, 1e-4f);
}

TEST(GameCameraRay, FirstPersonPublishesNothingToTestAndIgnoresReports) {
  GameCamera camera;
  camera.setMode(CamMode::FirstPerson);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  EXPECT_EQ(camera.intersectionRay().maxT, 0.0f);
  camera.setRayCastParameter(0.5f);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  expectNear(camera.desiredPose().position, {0, 1.5f, 0}, 1e-6f);
  EXPECT_EQ(camera.diagnostics().ignoredReports, 1u);
}

TEST(GameCameraRay, AReportForThePreviousModesRayIsIgnored) {
  GameCamera camera = flatThirdPerson();
  camera.setRayCastParameter(5.0f);
  camera.setMode(CamMode::Isometric);
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  expectNear(camera.desiredPose().position, {34.641016f, 34.641016f, 34.641016f}, 1e-4f);
  EXPECT_EQ(camera.diagnostics().ignoredReports, 1u);
}

TEST(GameCameraRay, AHeldHitKeepsTheCameraInFrontOfTheBlocker) {
  GameCamera camera = flatThirdPerson();
  for (int i = 0; i < 240; ++i) {  // a wall at x = -3 stays in the line of sight for 4 s
    const Ray r = camera.intersectionRay();
    camera.setRayCastParameter((-3.0f - r.position.x()) / r.direction.x());
    camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  }
  EXPECT_NEAR(camera.pose().position.x(), -2.7f, 1e-3f);
}

}  // namespace
}  // namespace gamecam
