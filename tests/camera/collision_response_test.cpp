// The penalty force of a reported sphere contact (eqs. 4.12-4.13) and its
// degenerate cases, through the free function and through GameCamera.
#include "collision_response.h"

#include <cmath>

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

using test::headingVector;

// r = 0.3, k = 200. C 0.1 m along +X: D = +X, F = -X * (0.2 * 200 / 0.3) = -133.333...
TEST(PenaltyForce, PushesAwayFromTheContactInProportionToTheDepth) {
  const Eigen::Vector3d f = detail::penaltyForce({0.1, 0, 0}, {0, 0, 0}, 0.3, 200.0);
  EXPECT_NEAR(f.x(), -133.33333333333334, 1e-9);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.z(), 0.0, 1e-12);
  // Contact 0.2 m below the centre of a sphere at (1, 1, 1): 0.1 m deep, pushes up.
  const Eigen::Vector3d g = detail::penaltyForce({1, 0.8, 1}, {1, 1, 1}, 0.3, 200.0);
  EXPECT_NEAR(g.y(), 66.66666666666667, 1e-9);
  // Diagonal contact at distance 0.15 (3-4-5 triangle scaled): direction (0.6, 0.8, 0).
  const Eigen::Vector3d d = detail::penaltyForce({0.09, 0.12, 0}, {0, 0, 0}, 0.3, 100.0);
  EXPECT_NEAR(d.x(), -0.6 * 50.0, 1e-9);
  EXPECT_NEAR(d.y(), -0.8 * 50.0, 1e-9);
}

TEST(PenaltyForce, GivesNoForceInTheDegenerateCases) {
  EXPECT_EQ(detail::penaltyForce({1, 1, 1}, {1, 1, 1}, 0.3, 200.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(detail::penaltyForce({0.3, 0, 0}, {0, 0, 0}, 0.3, 200.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(detail::penaltyForce({0.5, 0, 0}, {0, 0, 0}, 0.3, 200.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(detail::penaltyForce({0.1, 0, 0}, {0, 0, 0}, 0.0, 200.0), Eigen::Vector3d::Zero());
}

TEST(GameCameraCollision, ABoundingSphereReportPushesTheCameraAway) {
  CameraSettings s;
  s.sphere.radius = 0.5f;
  GameCamera a(s), b(s);
  for (GameCamera* c : {&a, &b}) c->update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  const BoundingSphere sphere = b.boundingSphere();
  EXPECT_FLOAT_EQ(sphere.radius, 0.5f);
  // A surface 0.25 m below the camera.
  b.setCollisionParameter(sphere.center - Eigen::Vector3f(0, 0.25f, 0), sphere.center);
  a.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  b.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  // Penalty 200 * 0.25/0.5 = 100 m/s^2 upward over 1/60 s.
  EXPECT_GT(b.pose().position.y(), a.pose().position.y());
  // Over 4 sub-steps of 1/240 s with friction decay d = exp(-12/240) and impulse
  // g = (1 - d)/12 per step: v = 100 g (1 + d + d^2 + d^3) = 1.5110 m/s (the spring's
  // reaction to the few millimetres moved is < 5 mm/s).
  const double d = std::exp(-12.0 / 240.0), g = (1.0 - d) / 12.0;
  EXPECT_NEAR(b.velocity().linear.y(), 100.0 * g * (1 + d + d * d + d * d * d), 5e-3);
  EXPECT_NEAR(b.velocity().linear.x(), a.velocity().linear.x(), 1e-6f);
  EXPECT_EQ(b.boundingSphere().center, b.pose().position);
}

}  // namespace
}  // namespace gamecam
