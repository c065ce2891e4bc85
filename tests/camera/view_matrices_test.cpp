// The OpenGL view and projection matrices of the camera's pose.
#include "view_matrices.h"

#include <gtest/gtest.h>

#include "camera_test_util.h"
#include "control_routines.h"

namespace gamecam {
namespace {

using test::headingVector;

TEST(ViewMatrix, MapsTheEyeToTheOriginAndForwardToMinusZ) {
  const Eigen::Vector3d eye(1, 2, 3);
  const Eigen::Vector3d fwd = detail::lookDirection(90.0, 0.0);  // +Z
  const Eigen::Matrix4d v = detail::lookAlong(eye, fwd);
  const Eigen::Vector4d e = v * Eigen::Vector4d(1, 2, 3, 1);
  EXPECT_NEAR(e.head<3>().norm(), 0.0, 1e-12);
  const Eigen::Vector4d ahead = v * Eigen::Vector4d(1, 2, 8, 1);  // 5 m ahead
  EXPECT_NEAR(ahead.x(), 0.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
  EXPECT_NEAR(ahead.z(), -5.0, 1e-12);
  const Eigen::Vector4d up = v * Eigen::Vector4d(1, 3, 3, 1);  // world up stays up
  EXPECT_NEAR(up.y(), 1.0, 1e-12);
  // Looking along +Z with +Y up, screen right is world -X.
  const Eigen::Vector4d right = v * Eigen::Vector4d(0, 2, 3, 1);
  EXPECT_NEAR(right.x(), 1.0, 1e-12);
}

// fov 90 deg, aspect 2: f = 1/tan(45) = 1, m00 = 0.5; near 1, far 3:
// m22 = (3 + 1)/(1 - 3) = -2, m23 = 2*3*1/(1 - 3) = -3.
TEST(ProjectionMatrix, IsTheOpenGLPerspective) {
  const Eigen::Matrix4d p = detail::perspective(90.0, 2.0, 1.0, 3.0);
  EXPECT_NEAR(p(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(p(1, 1), 1.0, 1e-12);
  EXPECT_NEAR(p(2, 2), -2.0, 1e-12);
  EXPECT_NEAR(p(2, 3), -3.0, 1e-12);
  EXPECT_EQ(p(3, 2), -1.0);
  const Eigen::Vector4d nearPoint = p * Eigen::Vector4d(0, 0, -1, 1);
  EXPECT_NEAR(nearPoint.z() / nearPoint.w(), -1.0, 1e-12);
  const Eigen::Vector4d farPoint = p * Eigen::Vector4d(0, 0, -3, 1);
  EXPECT_NEAR(farPoint.z() / farPoint.w(), 1.0, 1e-12);
}

TEST(GameCameraMatrices, ThirdPersonPutsThePlayerAtTheScreenCentre) {
  GameCamera camera;
  camera.initialize(800.0f / 600.0f, 50.0f);
  camera.update(1.0f / 60, {3, 1, -2}, headingVector(-60.0f), PadInput{});
  const Eigen::Vector4f clip =
      camera.projectionMatrix() * camera.viewMatrix() * Eigen::Vector4f(3, 1, -2, 1);
  EXPECT_NEAR(clip.x() / clip.w(), 0.0f, 1e-5f);
  EXPECT_NEAR(clip.y() / clip.w(), 0.0f, 1e-5f);
  EXPECT_GT(clip.w(), 0.0f);
  // 50 deg vertical fov: 1/tan(25 deg) = 2.1445069.
  EXPECT_NEAR(camera.projectionMatrix()(1, 1), 2.1445069f, 1e-5f);
  EXPECT_NEAR(camera.projectionMatrix()(0, 0), 2.1445069f * 0.75f, 1e-5f);
}

}  // namespace
}  // namespace gamecam
