// The thesis's claims about the physical camera, each as a test that fails if
// the claim breaks: no overshoot at default tuning, a documented settle time,
// no jump on a mode switch, no yaw reversal behind a fast spin, continuity
// across the +-180 degree seam, the first update and snapToDesired as cuts.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

using test::expectNear;
using test::headingVector;

struct StepResponse {
  double overshootFraction = 0.0;  // of the step
  double settleSeconds = 0.0;      // last time the error exceeded 1 cm
};

// The player teleports 5 m along +X; the camera follows. 60 Hz, default tuning.
StepResponse measureStep(const CameraSettings& settings, int hz) {
  GameCamera camera(settings);
  const float dt = 1.0f / hz;
  camera.update(dt, {0, 0, 0}, headingVector(0), PadInput{});
  const float start = camera.pose().position.x();
  const float goal = start + 5.0f;
  StepResponse r;
  for (int i = 1; i <= hz * 6; ++i) {
    camera.update(dt, {5, 0, 0}, headingVector(0), PadInput{});
    const float x = camera.pose().position.x();
    r.overshootFraction = std::max(r.overshootFraction, double(x - goal) / 5.0);
    if (std::abs(x - goal) > 0.01f) r.settleSeconds = i * double(dt);
  }
  return r;
}

// Documented in the README: at default tuning a 5 m step settles within 1 cm in
// 1.4 s (+- 0.1 s) with no overshoot.
TEST(StepResponse, DoesNotOvershootAndSettlesWithin1cmInTheDocumentedTime) {
  for (int hz : {30, 60, 144}) {
    const StepResponse r = measureStep(CameraSettings{}, hz);
    std::printf("step response at %d Hz: overshoot %.4f %%, settles within 1 cm in %.3f s\n", hz,
                100.0 * r.overshootFraction, r.settleSeconds);
    EXPECT_LT(r.overshootFraction, 0.01) << hz << " Hz";
    EXPECT_NEAR(r.settleSeconds, 1.4, 0.1) << hz << " Hz";
  }
}

TEST(StepResponse, AnUnderdampedSettingDoesOvershoot) {
  CameraSettings s;
  s.dampingRatio = 0.3f;  // the check above would catch a broken friction term
  EXPECT_GT(measureStep(s, 60).overshootFraction, 0.2);
}

TEST(StepResponse, HigherStiffnessSettlesFaster) {
  CameraSettings s;
  s.stiffnessScale = 4.0f;  // omega doubles: settle time halves
  const StepResponse r = measureStep(s, 60);
  EXPECT_LT(r.overshootFraction, 0.01);
  EXPECT_NEAR(r.settleSeconds, 1.4 / 2, 0.08);
}

// Every frame's displacement must be explained by the velocities at its ends.
void expectNoJumps(GameCamera& camera, float dt, int frames, const Eigen::Vector3f& player,
                   const Eigen::Vector3f& orientation, float* firstFrameMove = nullptr) {
  for (int i = 0; i < frames; ++i) {
    const Eigen::Vector3f before = camera.pose().position;
    const float vBefore = camera.velocity().linear.norm();
    camera.update(dt, player, orientation, PadInput{});
    const float moved = (camera.pose().position - before).norm();
    const float vAfter = camera.velocity().linear.norm();
    if (i == 0 && firstFrameMove) *firstFrameMove = moved;
    // The speed can peak between two frames: allow 10 % over the larger end speed.
    ASSERT_LE(moved, std::max(vBefore, vAfter) * dt * 1.1f + 1e-4f) << "frame " << i;
  }
}

TEST(ModeSwitch, MovesTheCameraContinuouslyBetweenAllModes) {
  const float dt = 1.0f / 60;
  const CamMode order[] = {CamMode::ThirdPerson, CamMode::Isometric,   CamMode::FirstPerson,
                           CamMode::ThirdPerson, CamMode::FirstPerson, CamMode::Isometric,
                           CamMode::ThirdPerson};
  GameCamera camera;
  camera.update(dt, {2, 1, 2}, headingVector(30), PadInput{});
  for (size_t k = 0; k < sizeof(order) / sizeof(order[0]); ++k) {
    const CamMode m = order[k];
    const Eigen::Vector3f before = camera.pose().position;
    camera.setMode(m);
    float firstMove = 0;
    expectNoJumps(camera, dt, 240, {2, 1, 2}, headingVector(30), &firstMove);
    EXPECT_LT(firstMove, 0.1f);  // the desired pose jumps metres; the camera does not
    // and it arrives: within 1 cm after 4 s
    EXPECT_LT((camera.pose().position - camera.desiredPose().position).norm(), 0.01f);
    if (k > 0) {  // every switch really moved the camera
      EXPECT_GT((camera.pose().position - before).norm(), 1.0f) << "switch " << k;
    }
  }
}

TEST(ModeSwitch, TurnsTheShortWayIntoIsometric) {
  // Third person at heading 170: isometric's yaw -135 is 55 deg away the short way (225).
  GameCamera camera;
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(170), PadInput{});
  camera.setMode(CamMode::Isometric);
  test::hold(camera, 300, 1.0f / 60, {0, 0, 0}, headingVector(170));
  EXPECT_NEAR(camera.pose().yawDeg, 225.0f, 0.05f);
}

TEST(FastSpin, AtSevenHundredTwentyDegreesPerSecondTheYawVelocityNeverReverses) {
  for (int hz : {30, 60, 144}) {
    GameCamera camera;
    const float dt = 1.0f / hz;
    float yaw = 0.0f;
    camera.update(dt, {0, 0, 0}, headingVector(yaw), PadInput{});
    float maxLag = 0.0f;
    for (int i = 0; i < hz * 4; ++i) {
      yaw += 720.0f * dt;
      camera.update(dt, {0, 0, 0}, headingVector(std::fmod(yaw, 360.0f)), PadInput{});
      ASSERT_GE(camera.velocity().yawDegPerSec, 0.0f) << hz << " Hz, frame " << i;
      maxLag = std::max(maxLag, yaw - camera.pose().yawDeg);
    }
    EXPECT_GT(maxLag, 180.0f);  // it really lags more than half a turn
    EXPECT_LT(maxLag, 300.0f);
    EXPECT_NEAR(camera.desiredPose().yawDeg, yaw, 0.01f * hz);
  }
}

TEST(SeamCrossings, YawStaysContinuousAcrossHundredsOfCrossings) {
  // The player weaves around heading 180 (+-25 deg at 1 Hz) for 300 s: 600 crossings.
  GameCamera camera;
  const float dt = 1.0f / 60;
  camera.update(dt, {0, 0, 0}, headingVector(180), PadInput{});
  int crossings = 0;
  float previous = 180.0f;
  const float start = camera.pose().yawDeg;  // +-180, whichever atan2 gave
  for (int i = 1; i <= 60 * 300; ++i) {
    const float h = 180.0f + 25.0f * std::sin(2.0f * test::kPi * i * dt);
    const float wrapped = h > 180.0f ? h - 360.0f : h;  // what atan2 would give
    if ((previous > 180.0f) != (h > 180.0f)) ++crossings;
    previous = h;
    const float before = camera.pose().yawDeg;
    const float vBefore = std::abs(camera.velocity().yawDegPerSec);
    camera.update(dt, {0, 0, 0}, headingVector(wrapped), PadInput{});
    const float step = std::abs(camera.pose().yawDeg - before);
    ASSERT_LE(step,
              std::max(vBefore, std::abs(camera.velocity().yawDegPerSec)) * dt * 1.1f + 1e-3f);
    ASSERT_NEAR(camera.pose().yawDeg, start, 30.0f) << "frame " << i;  // never a 360 jump
  }
  EXPECT_GE(crossings, 500);
}

TEST(FirstUpdate, PlacesTheCameraAtItsDesiredPose) {
  GameCamera camera;
  EXPECT_FALSE(camera.initialized());
  camera.update(1.0f / 60, {50, 3, -20}, headingVector(135), PadInput{});
  EXPECT_TRUE(camera.initialized());
  expectNear(camera.pose().position, camera.desiredPose().position, 1e-6f);
  EXPECT_FLOAT_EQ(camera.pose().yawDeg, 135.0f);
  EXPECT_EQ(camera.velocity().linear, Eigen::Vector3f::Zero());
}

TEST(SnapToDesired, CutsToTheDesiredPoseWithZeroVelocity) {
  GameCamera camera;
  camera.update(1.0f / 60, {0, 0, 0}, headingVector(0), PadInput{});
  camera.update(1.0f / 60, {10, 0, 0}, headingVector(90), PadInput{});
  EXPECT_GT((camera.pose().position - camera.desiredPose().position).norm(), 1.0f);
  camera.snapToDesired();
  expectNear(camera.pose().position, camera.desiredPose().position, 1e-6f);
  EXPECT_FLOAT_EQ(camera.pose().yawDeg, camera.desiredPose().yawDeg);
  EXPECT_EQ(camera.velocity().linear, Eigen::Vector3f::Zero());
  const Eigen::Vector4f clip = camera.projectionMatrix() * camera.viewMatrix() *
                               Eigen::Vector4f(10, 0, 0, 1);  // the player, centred at once
  EXPECT_NEAR(clip.x() / clip.w(), 0.0f, 1e-4f);
}

}  // namespace
}  // namespace gamecam
