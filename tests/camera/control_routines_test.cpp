// The three control routines' desired poses (thesis 3.4), pinned with numbers
// worked by hand, through the free functions and through GameCamera.
#include "control_routines.h"

#include <cmath>

#include <gtest/gtest.h>

#include "angles.h"
#include "camera_test_util.h"

namespace gamecam {
namespace {

using detail::DesiredPose;
using test::expectNear;
using test::headingVector;

const Eigen::Vector3d kPlayer(1.0, 2.0, 3.0);

void expectPose(const DesiredPose& d, const Eigen::Vector3d& p, double yaw, double pitch) {
  EXPECT_NEAR(d.position.x(), p.x(), 1e-9);
  EXPECT_NEAR(d.position.y(), p.y(), 1e-9);
  EXPECT_NEAR(d.position.z(), p.z(), 1e-9);
  EXPECT_NEAR(d.yawDeg, yaw, 1e-9);
  EXPECT_NEAR(d.pitchDeg, pitch, 1e-9);
}

// cos 30 = 0.8660254037844386, so 8 * cos 30 = 6.928203230275509 and 8 * sin 30 = 4.
TEST(ThirdPersonRoutine, KeepsDistanceAndAngleBehindPlayerAtHeadingZero) {
  expectPose(detail::thirdPersonPose(kPlayer, 0.0, 30.0, 8.0), {1.0 - 6.928203230275509, 6.0, 3.0},
             0.0, -30.0);
}

TEST(ThirdPersonRoutine, RotatesTheOffsetWithTheHeading) {
  expectPose(detail::thirdPersonPose(kPlayer, 90.0, 30.0, 8.0), {1.0, 6.0, 3.0 - 6.928203230275509},
             90.0, -30.0);
  expectPose(detail::thirdPersonPose(kPlayer, -90.0, 30.0, 8.0),
             {1.0, 6.0, 3.0 + 6.928203230275509}, -90.0, -30.0);
  expectPose(detail::thirdPersonPose(kPlayer, 45.0, 0.0, 2.0),
             {1.0 - std::sqrt(2.0), 2.0, 3.0 - std::sqrt(2.0)}, 45.0, 0.0);
}

TEST(ThirdPersonRoutine, GivesTheSamePositionOnBothSidesOfThe180Seam) {
  const DesiredPose a = detail::thirdPersonPose(kPlayer, 180.0, 30.0, 8.0);
  const DesiredPose b = detail::thirdPersonPose(kPlayer, -180.0, 30.0, 8.0);
  expectPose(a, {1.0 + 6.928203230275509, 6.0, 3.0}, 180.0, -30.0);
  EXPECT_NEAR((a.position - b.position).norm(), 0.0, 1e-9);
}

TEST(ThirdPersonRoutine, LooksExactlyAtThePlayer) {
  for (double yaw : {-170.0, -45.0, 0.0, 33.0, 179.0}) {
    const DesiredPose d = detail::thirdPersonPose(kPlayer, yaw, 25.0, 6.0);
    const Eigen::Vector3d toPlayer = (kPlayer - d.position).normalized();
    EXPECT_NEAR((detail::lookDirection(d.yawDeg, d.pitchDeg) - toPlayer).norm(), 0.0, 1e-12);
  }
}

TEST(FirstPersonRoutine, AddsTheOffsetRotatedByThePlayersHeading) {
  // Default offset (0, 1.5, 0) is vertical: the heading does not matter.
  expectPose(detail::firstPersonPose(kPlayer, 90.0, 0.0, {0.0, 1.5, 0.0}), {1.0, 3.5, 3.0}, 90.0,
             0.0);
  // 1 m forward at heading 90 is +Z; 1 m right at heading 90 is -X.
  expectPose(detail::firstPersonPose(kPlayer, 90.0, 10.0, {1.0, 0.0, 0.0}), {1.0, 2.0, 4.0}, 90.0,
             10.0);
  expectPose(detail::firstPersonPose(kPlayer, 90.0, 0.0, {0.0, 0.0, 1.0}), {0.0, 2.0, 3.0}, 90.0,
             0.0);
  expectPose(detail::firstPersonPose(kPlayer, 180.0, 0.0, {1.0, 0.5, 0.0}), {0.0, 2.5, 3.0}, 180.0,
             0.0);
}

TEST(FirstPersonRoutine, TakesYawAndPitchFromTheOrientation) {
  EXPECT_NEAR(detail::playerYawDeg({0.0, 0.0, 1.0}, 0.0), 90.0, 1e-12);
  EXPECT_NEAR(detail::playerYawDeg({-1.0, 0.0, 0.0}, 0.0), 180.0, 1e-12);
  EXPECT_NEAR(detail::playerYawDeg({-1.0, 0.0, -1e-9}, 0.0), -180.0, 1e-6);
  EXPECT_NEAR(detail::playerYawDeg({1.0, 0.0, -1.0}, 0.0), -45.0, 1e-12);
  EXPECT_NEAR(detail::playerPitchDeg({1.0, 1.0, 0.0}), 45.0, 1e-12);
  EXPECT_NEAR(detail::playerPitchDeg({0.0, -2.0, 2.0}), -45.0, 1e-12);
  // Straight up: the yaw is kept, the pitch is limited.
  EXPECT_NEAR(detail::playerYawDeg({0.0, 1.0, 0.0}, 37.0), 37.0, 1e-12);
  EXPECT_NEAR(detail::playerPitchDeg({0.0, 1.0, 0.0}), 89.9, 1e-12);
}

// L = (-1, -1, -1)/sqrt(3): 60 * L = -34.64101615137754 per axis,
// yaw = atan2(-1, -1) = -135, pitch = asin(-1/sqrt(3)) = -35.26438968275465.
TEST(IsometricRoutine, LooksAlongTheLookDirectionAtThePlayer) {
  const Eigen::Vector3d l = Eigen::Vector3d(-1.0, -1.0, -1.0).normalized();
  expectPose(detail::isometricPose(kPlayer, l, 60.0, 0.0),
             {1.0 + 34.64101615137754, 2.0 + 34.64101615137754, 3.0 + 34.64101615137754}, -135.0,
             -35.26438968275465);
}

TEST(IsometricRoutine, TakesTheYawNearestToTheCurrentCameraYaw) {
  const Eigen::Vector3d l = Eigen::Vector3d(-1.0, -1.0, -1.0).normalized();
  EXPECT_NEAR(detail::isometricPose(kPlayer, l, 60.0, 200.0).yawDeg, 225.0, 1e-9);
  EXPECT_NEAR(detail::isometricPose(kPlayer, l, 60.0, -700.0).yawDeg, -855.0, 1e-9);
}

TEST(IsometricRoutine, HandlesAVerticalLookDirection) {
  const DesiredPose d = detail::isometricPose(kPlayer, {0.0, -1.0, 0.0}, 40.0, 123.0);
  expectPose(d, {1.0, 42.0, 3.0}, 123.0, -89.9);
  EXPECT_TRUE(d.position.allFinite());
}

TEST(GameCameraDesiredPose, FollowsTheActiveRoutineOnTheFirstUpdate) {
  GameCamera camera;
  camera.setTpcAngle(30.0f);
  camera.setTpcDistance(8.0f);
  camera.update(1.0f / 60.0f, {1, 2, 3}, headingVector(90.0f), PadInput{});
  expectNear(camera.desiredPose().position, {1.0f, 6.0f, 3.0f - 6.9282032f}, 1e-5f);
  expectNear(camera.pose().position, camera.desiredPose().position, 1e-6f);
  EXPECT_NEAR(camera.pose().yawDeg, 90.0f, 1e-5f);
  EXPECT_NEAR(camera.pose().pitchDeg, -30.0f, 1e-5f);
}

TEST(GameCameraDesiredPose, KeepsTheDesiredYawContinuousAcrossThe180Seam) {
  GameCamera camera;
  camera.update(1.0f / 60.0f, {0, 0, 0}, headingVector(179.0f), PadInput{});
  camera.update(1.0f / 60.0f, {0, 0, 0}, headingVector(-179.0f), PadInput{});
  EXPECT_NEAR(camera.desiredPose().yawDeg, 181.0f, 1e-3f);
  camera.update(1.0f / 60.0f, {0, 0, 0}, headingVector(-90.0f), PadInput{});
  EXPECT_NEAR(camera.desiredPose().yawDeg, 270.0f, 1e-3f);
}

TEST(GameCameraDesiredPose, IsometricIgnoresThePlayersOrientation) {
  GameCamera camera;
  camera.setMode(CamMode::Isometric);
  camera.setIcDistance(60.0f);
  camera.update(1.0f / 60.0f, {0, 0, 0}, headingVector(10.0f), PadInput{});
  const CameraPose a = camera.desiredPose();
  camera.update(1.0f / 60.0f, {0, 0, 0}, headingVector(150.0f), PadInput{});
  const CameraPose b = camera.desiredPose();
  expectNear(a.position, {34.641016f, 34.641016f, 34.641016f}, 1e-4f);
  expectNear(b.position, a.position, 1e-6f);
  EXPECT_NEAR(a.yawDeg, b.yawDeg, 1e-5f);
  EXPECT_NEAR(detail::wrap180(a.yawDeg - (-135.0)), 0.0, 1e-4);
}

}  // namespace
}  // namespace gamecam
