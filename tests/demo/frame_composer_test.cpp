// The demo game's frame composition: when the player is hidden from the main view
// (first person, or a camera pushed into the player's capsule).
#include "frame_composer.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gamecam::game {
namespace {

// OpenGL perspective: vertical fov 50 deg, aspect 16:9, near 0.1 m, far 100 m. The near
// rectangle's half-height is 0.1 tan 25 deg = 0.0466308 m, its half-width 16/9 of that,
// 0.0828992 m, so its corners are sqrt(0.1^2 + 0.0828992^2 + 0.0466308^2) = 0.138010 m
// from the eye.
Eigen::Matrix4f perspective() {
  const float n = 0.1f, f = 100.0f, t = std::tan(25.0f * 3.14159265f / 180.0f);
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  p(0, 0) = 1.0f / (t * 16.0f / 9.0f);
  p(1, 1) = 1.0f / t;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2.0f * f * n / (f - n);
  p(3, 2) = -1.0f;
  return p;
}

constexpr float kRadius = 0.35f, kHeight = 1.8f;  // the capsule's axis: y 0.35 .. 1.45 m
constexpr float kReach = kRadius + 0.138010f;     // 0.488010 m from the axis

TEST(EyeInsidePlayer, HoldsWithinTheNearPlanesReachOfTheCapsulesSide) {
  const Eigen::Vector3f feet(2.0f, 0.0f, -3.0f);
  const Eigen::Matrix4f p = perspective();
  EXPECT_TRUE(eyeInsidePlayer(feet + Eigen::Vector3f(0, 1.0f, 0), p, feet, kRadius, kHeight))
      << "on the axis";
  EXPECT_TRUE(
      eyeInsidePlayer(feet + Eigen::Vector3f(kReach - 0.005f, 1.0f, 0), p, feet, kRadius, kHeight))
      << "0.483 m from the axis: the near plane may cut the side";
  EXPECT_FALSE(
      eyeInsidePlayer(feet + Eigen::Vector3f(kReach + 0.005f, 1.0f, 0), p, feet, kRadius, kHeight))
      << "0.493 m from the axis";
  EXPECT_FALSE(eyeInsidePlayer(feet + Eigen::Vector3f(0, 1.0f, 8.0f), p, feet, kRadius, kHeight))
      << "a third-person camera 8 m away";
}

TEST(EyeInsidePlayer, MeasuresFromTheCapsulesRoundEnds) {
  const Eigen::Vector3f feet(0.0f, 0.5f, 0.0f);  // axis y 0.85 .. 1.95 m
  const Eigen::Matrix4f p = perspective();
  EXPECT_TRUE(eyeInsidePlayer({0, 1.95f + kReach - 0.005f, 0}, p, feet, kRadius, kHeight));
  EXPECT_FALSE(eyeInsidePlayer({0, 1.95f + kReach + 0.005f, 0}, p, feet, kRadius, kHeight));
  // Diagonally above the top: 0.3 m up and 0.3 m out from the axis' end is 0.424 m.
  EXPECT_TRUE(eyeInsidePlayer({0.3f, 2.25f, 0}, p, feet, kRadius, kHeight));
  // ... and 0.36 m each way is 0.509 m.
  EXPECT_FALSE(eyeInsidePlayer({0.36f, 2.31f, 0}, p, feet, kRadius, kHeight));
  EXPECT_TRUE(eyeInsidePlayer({0, 0.85f - kReach + 0.005f, 0}, p, feet, kRadius, kHeight));
  EXPECT_FALSE(eyeInsidePlayer({0, 0.85f - kReach - 0.005f, 0}, p, feet, kRadius, kHeight));
}

TEST(EyeInsidePlayer, UsesTheRadiusAloneWithoutAPerspectiveProjection) {
  const Eigen::Vector3f feet(0, 0, 0);
  const Eigen::Matrix4f ortho = Eigen::Matrix4f::Identity();
  EXPECT_TRUE(eyeInsidePlayer({0.34f, 1.0f, 0}, ortho, feet, kRadius, kHeight));
  EXPECT_FALSE(eyeInsidePlayer({0.36f, 1.0f, 0}, ortho, feet, kRadius, kHeight));
}

// A third-person camera at angle 0, distance 8 behind a player at the origin looking
// along +x: its eye is at (-8, 0, 0) after the first update.
GameCamera flatCamera() {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setTpcAngle(0.0f);
  camera.setTpcDistance(8.0f);
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  return camera;
}

TEST(FrameComposer, HidesThePlayerFromTheMainViewOnlyWhenTheCameraIsInsideIt) {
  const render::SceneData scene;
  FrameComposer composer(scene, FrameComposerOptions{});
  GameCamera camera = flatCamera();
  ASSERT_NEAR(camera.pose().position.x(), -8.0f, 1e-4f);

  FrameState s;
  s.camera = &camera;
  s.playerRadius = kRadius;
  s.playerHeight = kHeight;
  s.playerFeet = {0.0f, -1.2f, 0.0f};  // where the camera looks: 8 m away
  EXPECT_TRUE(composer.compose(s).player.inMainView);
  // The same camera with the player backed into it (a wall behind the player pushed
  // the camera into its capsule).
  s.playerFeet = {-8.2f, -1.0f, 0.0f};  // the eye 0.2 m from the axis
  EXPECT_FALSE(composer.compose(s).player.inMainView);
  EXPECT_TRUE(composer.compose(s).player.visible) << "still drawn in the director's view";

  s.playerFeet = {0.0f, -1.2f, 0.0f};
  camera.setMode(CamMode::FirstPerson);
  EXPECT_FALSE(composer.compose(s).player.inMainView) << "first person";
}

TEST(FrameComposer, SaysInTheHudWhenTheCameraIsInsideThePlayer) {
  const render::SceneData scene;
  FrameComposerOptions options;
  options.overlay = true;
  FrameComposer composer(scene, options);
  GameCamera camera = flatCamera();
  FrameState s;
  s.camera = &camera;
  s.playerRadius = kRadius;
  s.playerHeight = kHeight;
  s.playerFeet = {0.0f, -1.2f, 0.0f};
  ASSERT_FALSE(composer.compose(s).hud.lines.empty());
  EXPECT_EQ(composer.compose(s).hud.lines.back().text, "player visible");
  s.playerFeet = {-8.2f, -1.0f, 0.0f};
  EXPECT_EQ(composer.compose(s).hud.lines.back().text, "camera inside player");
  s.occluded = true;
  EXPECT_EQ(composer.compose(s).hud.lines.back().text, "OCCLUDED") << "the line of sight first";
  s.occluded = false;
  camera.setMode(CamMode::FirstPerson);
  EXPECT_EQ(composer.compose(s).hud.lines.back().text, "player visible")
      << "first person is inside the player by design";
}

}  // namespace
}  // namespace gamecam::game
