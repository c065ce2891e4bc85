// The demo game's frame composition: when the player is hidden from the main view
// (first person, or a camera pushed into the player's capsule), the HUD's shot line, and
// when the director's picture is drawn anew.
#include "frame_composer.h"

#include <gtest/gtest.h>

#include "ground_truth.h"

namespace gamecam::game {
namespace {

// The near-plane sphere of a camera with vertical fov 50 deg, aspect 16:9 and near 0.1 m:
// half-height 0.1 tan 25 deg = 0.0466308 m, half-width 16/9 of that, 0.0828992 m, so the
// near rectangle's corners are sqrt(0.1^2 + 0.0828992^2 + 0.0466308^2) = 0.138010 m away.
float nearRadius() { return nearPlaneSphereRadius(0.1f, 50.0f, 16.0f / 9.0f); }

constexpr float kRadius = 0.35f, kHeight = 1.8f;  // the capsule's axis: y 0.35 .. 1.45 m
constexpr float kReach = kRadius + 0.138010f;     // 0.488010 m from the axis

TEST(EyeInsidePlayer, HoldsWithinTheNearPlanesReachOfTheCapsulesSide) {
  const Eigen::Vector3f feet(2.0f, 0.0f, -3.0f);
  const float near = nearRadius();
  EXPECT_TRUE(eyeInsidePlayer(feet + Eigen::Vector3f(0, 1.0f, 0), near, feet, kRadius, kHeight))
      << "on the axis";
  EXPECT_TRUE(eyeInsidePlayer(feet + Eigen::Vector3f(kReach - 0.005f, 1.0f, 0), near, feet, kRadius,
                              kHeight))
      << "0.483 m from the axis: the near plane may cut the side";
  EXPECT_FALSE(eyeInsidePlayer(feet + Eigen::Vector3f(kReach + 0.005f, 1.0f, 0), near, feet,
                               kRadius, kHeight))
      << "0.493 m from the axis";
  EXPECT_FALSE(eyeInsidePlayer(feet + Eigen::Vector3f(0, 1.0f, 8.0f), near, feet, kRadius, kHeight))
      << "a third-person camera 8 m away";
}

TEST(EyeInsidePlayer, MeasuresFromTheCapsulesRoundEnds) {
  const Eigen::Vector3f feet(0.0f, 0.5f, 0.0f);  // axis y 0.85 .. 1.95 m
  const float near = nearRadius();
  EXPECT_TRUE(eyeInsidePlayer({0, 1.95f + kReach - 0.005f, 0}, near, feet, kRadius, kHeight));
  EXPECT_FALSE(eyeInsidePlayer({0, 1.95f + kReach + 0.005f, 0}, near, feet, kRadius, kHeight));
  // Diagonally above the top: 0.3 m up and 0.3 m out from the axis' end is 0.424 m.
  EXPECT_TRUE(eyeInsidePlayer({0.3f, 2.25f, 0}, near, feet, kRadius, kHeight));
  // ... and 0.36 m each way is 0.509 m.
  EXPECT_FALSE(eyeInsidePlayer({0.36f, 2.31f, 0}, near, feet, kRadius, kHeight));
  EXPECT_TRUE(eyeInsidePlayer({0, 0.85f - kReach + 0.005f, 0}, near, feet, kRadius, kHeight));
  EXPECT_FALSE(eyeInsidePlayer({0, 0.85f - kReach - 0.005f, 0}, near, feet, kRadius, kHeight));
}

TEST(EyeInsidePlayer, UsesTheRadiusAloneWithoutANearSphere) {
  const Eigen::Vector3f feet(0, 0, 0);
  EXPECT_TRUE(eyeInsidePlayer({0.34f, 1.0f, 0}, 0.0f, feet, kRadius, kHeight));
  EXPECT_FALSE(eyeInsidePlayer({0.36f, 1.0f, 0}, 0.0f, feet, kRadius, kHeight));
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
  s.nearRadius = nearRadius();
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

TEST(FrameComposer, ShowsTheShotsJudgementAsTheHudsLastLine) {
  const render::SceneData scene;
  FrameComposerOptions options;
  options.overlay = true;
  FrameComposer composer(scene, options);
  GameCamera camera = flatCamera();
  FrameState s;
  s.camera = &camera;
  s.playerRadius = kRadius;
  s.playerHeight = kHeight;
  s.nearRadius = nearRadius();
  s.playerFeet = {0.0f, -1.2f, 0.0f};
  s.shotJudged = true;
  s.seenFraction = 16.0f / 17.0f;
  s.screenHeight = 0.254f;
  ASSERT_FALSE(composer.compose(s).hud.lines.empty());
  EXPECT_EQ(composer.compose(s).hud.lines.back().text, "good shot  seen  94 %  height  25 %");
  s.shotFaults = kShotInside | kShotUnseen;
  EXPECT_EQ(composer.compose(s).hud.lines.back().text,
            "BAD SHOT: camera inside player  seen  94 %  height  25 %")
      << "inside says so first: the main view then leaves the player out";
  s.shotFaults = kShotUnseen | kShotClose;
  s.seenFraction = 0.0f;
  s.screenHeight = 12.0f;
  EXPECT_EQ(composer.compose(s).hud.lines.back().text,
            "BAD SHOT: player unseen, too close  seen   0 %  height 999 %");
  s.shotFaults = kShotClose;
  EXPECT_EQ(composer.compose(s).hud.lines.back().text,
            "BAD SHOT: player too close  seen   0 %  height 999 %");
  s.shotFaults = kShotUnseen;
  EXPECT_EQ(composer.compose(s).hud.lines.back().text,
            "BAD SHOT: player unseen  seen   0 %  height 999 %");
  s.shotJudged = false;
  EXPECT_EQ(composer.compose(s).hud.lines.back().text, "first person: shot not judged");
}

TEST(FrameComposer, RedrawsTheDirectorsPictureEverySecondFrameFromEachKeyFrame) {
  const render::SceneData scene;
  FrameComposerOptions options;
  options.overlay = true;
  options.frameRate = 25.0;  // one second: 25 frames, odd, so the count restarts at each
  FrameComposer composer(scene, options);
  GameCamera camera = flatCamera();
  FrameState s;
  s.camera = &camera;
  auto redraws = [&](std::int64_t frame) {
    s.frame = frame;
    return composer.compose(s).director.redraw;
  };
  EXPECT_TRUE(redraws(0));
  EXPECT_FALSE(redraws(1));
  EXPECT_TRUE(redraws(2));
  EXPECT_TRUE(redraws(24));
  EXPECT_TRUE(redraws(25)) << "a key frame, where a segment may start";
  EXPECT_FALSE(redraws(26));
  EXPECT_TRUE(redraws(25 * 101));
  EXPECT_FALSE(redraws(25 * 101 + 3));
  options.directorEvery = 1;  // as one renderer drawing several games' frames needs
  FrameComposer every(scene, options);
  s.frame = 1;
  EXPECT_TRUE(every.compose(s).director.redraw);
}

}  // namespace
}  // namespace gamecam::game
