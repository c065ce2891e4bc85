// Bad input never aborts and never poisons the state: non-finite or invalid
// values are ignored (the last valid value kept) and counted; the camera recovers.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

using test::headingVector;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void expectFinite(const GameCamera& c) {
  EXPECT_TRUE(c.viewMatrix().allFinite());
  EXPECT_TRUE(c.projectionMatrix().allFinite());
  EXPECT_TRUE(c.pose().position.allFinite());
  EXPECT_TRUE(std::isfinite(c.pose().yawDeg));
  EXPECT_TRUE(std::isfinite(c.pose().pitchDeg));
  EXPECT_TRUE(c.desiredPose().position.allFinite());
  EXPECT_TRUE(c.intersectionRay().position.allFinite());
  EXPECT_TRUE(c.intersectionRay().direction.allFinite());
  EXPECT_TRUE(c.boundingSphere().center.allFinite());
}

GameCamera started() {
  GameCamera camera;
  camera.update(1.0f / 60, {1, 1, 1}, headingVector(0), PadInput{});
  return camera;
}

// After bad input, good input brings the camera where it would have been.
void expectRecovers(GameCamera& camera) {
  test::hold(camera, 300, 1.0f / 60, {4, 1, 1}, headingVector(90));
  GameCamera reference = started();
  test::hold(reference, 300, 1.0f / 60, {4, 1, 1}, headingVector(90));
  EXPECT_LT((camera.pose().position - reference.pose().position).norm(), 0.01f);
  EXPECT_NEAR(camera.pose().yawDeg, reference.pose().yawDeg, 0.1f);
}

TEST(BadInput, NonFinitePlayerPositionIsIgnoredAndCounted) {
  for (float bad : {kNaN, kInf, -kInf}) {
    GameCamera camera = started();
    const CameraPose before = camera.pose();
    camera.update(1.0f / 60, {bad, 0, 0}, headingVector(0), PadInput{});
    expectFinite(camera);
    EXPECT_EQ(camera.diagnostics().rejectedInputs, 1u);
    EXPECT_LT((camera.pose().position - before.position).norm(), 1e-4f);
    expectRecovers(camera);
  }
}

TEST(BadInput, NonFiniteOrZeroOrientationKeepsTheLastOne) {
  for (const Eigen::Vector3f& bad :
       {Eigen::Vector3f(kNaN, 0, 0), Eigen::Vector3f(0, kInf, 0), Eigen::Vector3f(0, 0, 0)}) {
    GameCamera camera = started();
    camera.update(1.0f / 60, {1, 1, 1}, bad, PadInput{});
    expectFinite(camera);
    EXPECT_EQ(camera.diagnostics().rejectedInputs, 1u);
    EXPECT_NEAR(camera.desiredPose().yawDeg, 0.0f, 1e-5f);
    expectRecovers(camera);
  }
}

TEST(BadInput, FirstUpdateWithANonFinitePositionDoesNotStartTheCamera) {
  GameCamera camera;
  camera.update(1.0f / 60, {kNaN, 0, 0}, headingVector(0), PadInput{});
  EXPECT_FALSE(camera.initialized());
  camera.update(1.0f / 60, {1, 1, 1}, headingVector(0), PadInput{});
  EXPECT_TRUE(camera.initialized());
  expectFinite(camera);
}

TEST(BadInput, NonPositiveOrNonFiniteElapsedTimeIsIgnored) {
  for (float dt : {0.0f, -0.1f, kNaN, kInf}) {
    GameCamera camera = started();
    camera.update(1.0f / 60, {5, 1, 1}, headingVector(0), PadInput{});
    const CameraPose before = camera.pose();
    camera.update(dt, {5, 1, 1}, headingVector(0), PadInput{});
    EXPECT_EQ(camera.pose().position, before.position) << dt;
    EXPECT_EQ(camera.diagnostics().rejectedInputs, 1u) << dt;
    expectFinite(camera);
  }
}

TEST(BadInput, ATenSecondHitchIsCappedNotExploded) {
  GameCamera camera = started();
  camera.update(1.0f / 60, {5, 1, 1}, headingVector(0), PadInput{});
  camera.update(10.0f, {5, 1, 1}, headingVector(0), PadInput{});
  EXPECT_EQ(camera.diagnostics().cappedUpdates, 1u);
  expectFinite(camera);
  // It advanced 0.25 s, not 10 s: still on its way, and no farther than the goal.
  const float remaining = (camera.pose().position - camera.desiredPose().position).norm();
  EXPECT_GT(remaining, 0.5f);
  EXPECT_LT(remaining, 5.0f);
  expectRecovers(camera);
}

TEST(BadInput, StickValuesOutsideTheUnitRangeAreClamped) {
  GameCamera camera = started();
  PadInput pad;
  pad.rightStick = {0.0f, 7.0f};  // treated as 1: 78 deg/s
  test::hold(camera, 30, 1.0f / 60, {1, 1, 1}, headingVector(0), pad);
  EXPECT_NEAR(camera.tpcAngle(), 30.0f - 39.0f, 1e-3f);
  EXPECT_EQ(camera.diagnostics().clampedInputs, 30u);
  pad.rightStick = {kNaN, kNaN};  // keeps the last valid (1): another 39 deg
  test::hold(camera, 30, 1.0f / 60, {1, 1, 1}, headingVector(0), pad);
  EXPECT_NEAR(camera.tpcAngle(), 30.0f - 78.0f, 1e-3f);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 60u);
  expectFinite(camera);
}

TEST(BadInput, NaNRayParameterIsRejectedNegativeMeansNoHit) {
  GameCamera camera = started();
  camera.setRayCastParameter(kNaN);
  camera.setRayCastParameter(kInf);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 2u);
  camera.setRayCastParameter(-3.0f);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 2u);
  const Eigen::Vector3f desired = camera.desiredPose().position;
  camera.update(1.0f / 60, {1, 1, 1}, headingVector(0), PadInput{});
  EXPECT_LT((camera.desiredPose().position - desired).norm(), 1e-5f);
  expectFinite(camera);
}

TEST(BadInput, CollisionReportAtTheSubstepPositionGivesNoForce) {
  GameCamera camera = started();
  GameCamera reference = started();
  const Eigen::Vector3f c = camera.boundingSphere().center;
  camera.setCollisionParameter(c, c);  // C_avg == P_sub: direction unknown
  camera.update(1.0f / 60, {1, 1, 1}, headingVector(0), PadInput{});
  reference.update(1.0f / 60, {1, 1, 1}, headingVector(0), PadInput{});
  EXPECT_EQ(camera.pose().position, reference.pose().position);
  expectFinite(camera);
}

TEST(BadInput, NonFiniteCollisionReportIsRejected) {
  GameCamera camera = started();
  camera.setCollisionParameter({kNaN, 0, 0}, {0, 0, 0});
  camera.setCollisionParameter({0, 0, 0}, {0, kInf, 0});
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 2u);
  camera.update(1.0f / 60, {1, 1, 1}, headingVector(0), PadInput{});
  expectFinite(camera);
  expectRecovers(camera);
}

TEST(BadInput, InvalidSettersAndSettingsAreRejected) {
  GameCamera camera = started();
  camera.setTpcAngle(kNaN);
  camera.setTpcDistance(kInf);
  camera.setIcDistance(kNaN);
  camera.setIcLookDir({0, 0, 0});
  camera.setIcLookDir({kNaN, 1, 0});
  camera.setFpcOffset({0, kNaN, 0});
  camera.initialize(0.0f, 50.0f);
  camera.initialize(1.5f, 180.0f);
  CameraSettings s;
  s.maxSubstep = 0.0f;
  camera.setSettings(s);
  s = CameraSettings{};
  s.positionStiffness = kNaN;
  camera.setSettings(s);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 10u);
  EXPECT_FLOAT_EQ(camera.tpcAngle(), 30.0f);
  EXPECT_FLOAT_EQ(camera.settings().maxSubstep, CameraSettings{}.maxSubstep);
  camera.setTpcDistance(-5.0f);  // clamped to the minimum, not flipped
  EXPECT_FLOAT_EQ(camera.tpcDistance(), camera.settings().tpcDistanceMin);
  EXPECT_EQ(camera.diagnostics().clampedInputs, 1u);
  camera.update(1.0f / 60, {1, 1, 1}, headingVector(0), PadInput{});
  expectFinite(camera);
}

// Each settings group is checked with the whole: a bad value in the search's, the guard's or
// the subject's group is rejected as one in the top level is.
TEST(BadInput, ABadValueInAnySettingsGroupIsRejected) {
  GameCamera camera = started();
  CameraSettings s;
  s.guard.maxAcceleration = kNaN;
  camera.setSettings(s);
  s = CameraSettings{};
  s.search.probesPerUpdate = 0;
  camera.setSettings(s);
  s = CameraSettings{};
  s.subject.height = -1.0f;
  camera.setSettings(s);
  s = CameraSettings{};
  s.search.keepOutAcceleration = 0.0f;  // a keep-out that never moves
  camera.setSettings(s);
  s = CameraSettings{};
  s.guard.brakeAcceleration = 0.0f;  // a brake that never slows
  camera.setSettings(s);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 5u);
  EXPECT_FLOAT_EQ(camera.settings().guard.maxAcceleration, CameraSettings{}.guard.maxAcceleration);
  EXPECT_TRUE(CameraSettings{}.valid());
}

TEST(BadInput, ExtremeButFiniteInputStaysFinite) {
  GameCamera camera = started();
  camera.update(1.0f / 60, {1e30f, -1e30f, 1e30f}, {1e30f, 1e30f, -1e30f}, PadInput{});
  camera.update(1.0f / 60, {1, 1, 1}, {1e-30f, 0, 0}, PadInput{});
  expectFinite(camera);
  camera.snapToDesired();
  test::hold(camera, 10, 1.0f / 60, {1, 1, 1}, headingVector(0));
  expectFinite(camera);
}

}  // namespace
}  // namespace gamecam
