// The shot-quality judge on hand-worked pictures: a 16:9 camera with a 50 deg vertical field of
// view (tan 25 deg = 0.466308) looking at a capsule of radius 0.35 m and height 1.8 m with its
// feet at the origin, in real Bullet worlds made of boxes.
#include "shot_quality.h"

#include <cmath>

#include <gtest/gtest.h>

#include "box_scene.h"
#include "ground_truth.h"

namespace gamecam::game {
namespace {

PlayerCapsule capsule() { return PlayerCapsule{{0, 0, 0}, 0.35f, 1.8f}; }

// A level camera at `eye` looking along +X (its right is +Z), OpenGL look-at.
ShotView lookingAlongX(const Eigen::Vector3f& eye) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  ShotView v;
  v.eye = eye;
  v.projection = camera.projectionMatrix();
  v.view << 0, 0, 1, -eye.z(), 0, 1, 0, -eye.y(), -1, 0, 0, eye.x(), 0, 0, 0, 1;
  return v;
}

ShotSubject subject(CamMode mode) {
  ShotSubject s;
  s.capsule = capsule();
  s.focus = {0, 1.2f, 0};
  s.nearRadius = nearPlaneSphereRadius(0.1f, 50.0f, 16.0f / 9.0f);
  s.mode = mode;
  return s;
}

TEST(ShotSamples, LieOnTheAxisTheSilhouetteEdgesTheCrownAndTheFeet) {
  const auto s = shotSamples(capsule(), {-8, 1.2f, 0}, {0, 0, 1});
  const float heights[5] = {0.35f, 0.625f, 0.9f, 1.175f, 1.45f};  // r .. h - r in 4 steps
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR((s[i] - Eigen::Vector3f(0, heights[i], 0)).norm(), 0.0f, 1e-6f) << i;
    // seen from -X the silhouette edges are across the line of sight: +-0.9 r along Z
    EXPECT_NEAR((s[5 + i] - Eigen::Vector3f(0, heights[i], -0.315f)).norm(), 0.0f, 1e-6f) << i;
    EXPECT_NEAR((s[10 + i] - Eigen::Vector3f(0, heights[i], 0.315f)).norm(), 0.0f, 1e-6f) << i;
  }
  EXPECT_NEAR((s[15] - Eigen::Vector3f(0, 1.8f, 0)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR(s[16].norm(), 0.0f, 1e-6f);
}

TEST(ShotSamples, UseTheCamerasRightVectorStraightAbove) {
  const auto s = shotSamples(capsule(), {0, 9, 0}, {1, 0, 0});
  EXPECT_NEAR(std::abs(s[5].x()), 0.315f, 1e-6f);
  EXPECT_NEAR(s[5].z(), 0.0f, 1e-6f);
}

TEST(ShotFrustum, EndsAtThePicturesEdgesAndTheNearPlane) {
  const ShotView v = lookingAlongX({-8, 1.2f, 0});
  // 8 m ahead the picture is 8 tan 25 = 3.7305 m above and below the centre, 16/9 of that wide
  EXPECT_TRUE(inFrustum(v, {0, 1.2f + 3.72f, 0}));
  EXPECT_FALSE(inFrustum(v, {0, 1.2f + 3.74f, 0}));
  EXPECT_TRUE(inFrustum(v, {0, 1.2f, 6.62f}));
  EXPECT_FALSE(inFrustum(v, {0, 1.2f, 6.64f}));
  EXPECT_FALSE(inFrustum(v, {-8.05f, 1.2f, 0})) << "before the near plane (0.1 m)";
  EXPECT_TRUE(inFrustum(v, {-7.85f, 1.2f, 0}));
  EXPECT_FALSE(inFrustum(v, {-9, 1.2f, 0})) << "behind the eye";
}

TEST(ShotScreenHeight, IsTheOutlinesExtentInPictureHeights) {
  // The end spheres (r 0.35, centres 0.35 and 1.45 m up) from y up and w deep span tan-heights
  // (y w +- r sqrt(y^2 + w^2 - r^2)) / (w^2 - r^2). Level at mid height 8 m away: y = -+0.55,
  // w = 8: -+(4.4 + 0.35 * 8.011242) / 63.8775 = -+0.112777, so 0.225555 / (2 tan 25) = 0.24185
  // (feet to crown alone: 1.8 / (2 * 8 * tan 25) = 0.24125)
  EXPECT_NEAR(screenHeight(lookingAlongX({-8, 0.9f, 0}), capsule()), 0.24185f, 1e-4f);
  // 1 m away: -+(0.55 + 0.35 * 1.086278) / 0.8775 = -+1.060054, so 2.27329 (the crown and feet
  // alone: 1.930)
  EXPECT_NEAR(screenHeight(lookingAlongX({-1, 0.9f, 0}), capsule()), 2.2733f, 1e-3f);
  EXPECT_FLOAT_EQ(screenHeight(lookingAlongX({0.5f, 0.9f, 0}), capsule()), 9.99f)
      << "behind the camera";
  EXPECT_FLOAT_EQ(screenHeight(lookingAlongX({-0.4f, 0.9f, 0}), capsule()), 9.99f)
      << "the spheres reach the near plane (0.4 - 0.35 < 0.1 m)";
}

TEST(ShotScreenHeight, OfTheOpenSpaceThirdPersonShot) {
  const Eigen::Matrix4f p = lookingAlongX({0, 0, 0}).projection;
  // 8 m at 30 deg: the eye at focus + (-6.928, 4, 0) pitched -30 deg. The lower sphere lies
  // 8.425 m deep and 0.736122 m down (t -0.129262 .. -0.045787), the upper 7.875 m deep and
  // 0.216506 m up (t -0.016958 .. 0.072053): (0.072053 + 0.129262) / (2 tan 25) = 0.21586
  EXPECT_NEAR(openSpaceScreenHeight(capsule(), {0, 1.2f, 0}, 8.0f, 30.0f, p), 0.21586f, 1e-4f);
  // 1 m at 30 deg: 1.425 m deep and 0.736122 down (t -0.836848 ..), 0.875 m deep and 0.216506
  // up (.. 0.746628): 1.58348 / 0.932616 = 1.69789
  EXPECT_NEAR(openSpaceScreenHeight(capsule(), {0, 1.2f, 0}, 1.0f, 30.0f, p), 1.6979f, 1e-3f);
  // so the user's 1 m allows 1.1 x 1.69789, and 8 m allows the rule's 0.8
  EXPECT_NEAR(allowedScreenHeight(capsule(), {0, 1.2f, 0}, 1.0f, 30.0f, p), 1.8677f, 1e-3f);
  EXPECT_FLOAT_EQ(allowedScreenHeight(capsule(), {0, 1.2f, 0}, 8.0f, 30.0f, p), 0.8f);
}

TEST(ShotScreenHeight, CountsAHeadSeenFromCloseAboveAsBigAsItLooks) {
  const Eigen::Matrix4f p = lookingAlongX({0, 0, 0}).projection;
  // 1 m at 75 deg the crown and feet lie nearly along the line of sight (0.5503 picture heights
  // between them) while the head fills the picture: the lower sphere 1.821037 m deep and
  // 0.219996 m down spans t -0.32277 .. 0.071886, the upper one 0.758519 m deep and 0.064705 m
  // up -0.414124 .. 0.630883: (0.630883 + 0.414124) / (2 tan 25) = 1.12051
  EXPECT_NEAR(openSpaceScreenHeight(capsule(), {0, 1.2f, 0}, 1.0f, 75.0f, p), 1.1205f, 1e-3f);
  // 1.5 m: (0.345664 + 0.250227) / 0.932616 = 0.63895
  EXPECT_NEAR(openSpaceScreenHeight(capsule(), {0, 1.2f, 0}, 1.5f, 75.0f, p), 0.6389f, 1e-3f);
}

TEST(JudgeShot, SeesTheWholePlayerInOpenSpace) {
  render::SceneData scene;
  test::addBox(scene, {-20, -5, -20}, {20, -0.01f, 20});  // a floor just under the feet
  const CollisionWorld world(scene);
  const ShotQuality q =
      judgeShot(world, lookingAlongX({-8, 0.9f, 0}), subject(CamMode::ThirdPerson));
  EXPECT_TRUE(q.judged);
  EXPECT_FLOAT_EQ(q.seenFraction, 1.0f);
  EXPECT_NEAR(q.screenHeight, 0.24185f, 1e-4f);
  EXPECT_FLOAT_EQ(q.allowedHeight, 0.8f);
  EXPECT_FALSE(q.bad());
}

TEST(JudgeShot, CountsSamplesBehindALowWallAsUnseen) {
  // a wall x -4 .. -3.8 up to 1 m between the eye (0.9 m up, 8 m back) and the player: the line
  // to a sample at height y crosses x = -4 at 0.45 + y / 2 and x = -3.8 at 0.4275 + 0.525 y, so
  // every sample below 1.09 m is hidden: feet, and 0.35, 0.625, 0.9 m on the three columns
  render::SceneData scene;
  test::addBox(scene, {-4, -1, -5}, {-3.8f, 1.0f, 5});
  const CollisionWorld world(scene);
  const ShotQuality q =
      judgeShot(world, lookingAlongX({-8, 0.9f, 0}), subject(CamMode::ThirdPerson));
  EXPECT_NEAR(q.seenFraction, 7.0f / 17.0f, 1e-6f);
  EXPECT_EQ(q.faults, unsigned(kShotUnseen));
  // a wall up to 0.6 m hides the feet only: 16 of 17 seen, a good shot
  render::SceneData low;
  test::addBox(low, {-4, -1, -5}, {-3.8f, 0.6f, 5});
  const CollisionWorld lowWorld(low);
  const ShotQuality g =
      judgeShot(lowWorld, lookingAlongX({-8, 0.9f, 0}), subject(CamMode::ThirdPerson));
  EXPECT_NEAR(g.seenFraction, 16.0f / 17.0f, 1e-6f);
  EXPECT_FALSE(g.bad());
}

TEST(JudgeShot, SeesPastAWallNearerThanTheNearPlane) {
  // the eye 5 cm inside a thin wall (x -8.1 .. -7.95): the near plane (0.1 m ahead) lies beyond
  // it, so the picture shows the player whole, and so does the judgement
  render::SceneData scene;
  test::addBox(scene, {-8.1f, -1, -5}, {-7.95f, 5, 5});
  const CollisionWorld world(scene);
  EXPECT_FLOAT_EQ(
      judgeShot(world, lookingAlongX({-8, 0.9f, 0}), subject(CamMode::ThirdPerson)).seenFraction,
      1.0f);
  // 0.2 m inside a thicker one (x -8.3 .. -7.8) the wall reaches past the near plane
  render::SceneData thick;
  test::addBox(thick, {-8.3f, -1, -5}, {-7.8f, 5, 5});
  const CollisionWorld thickWorld(thick);
  EXPECT_FLOAT_EQ(judgeShot(thickWorld, lookingAlongX({-8, 0.9f, 0}), subject(CamMode::ThirdPerson))
                      .seenFraction,
                  0.0f);
  // the sight line starts on the near plane: 0.1 m along the view axis towards the sample
  const Eigen::Vector3f start = sightStart(lookingAlongX({-8, 0.9f, 0}), {0, 0.9f, 0}, 0.1f);
  EXPECT_NEAR((start - Eigen::Vector3f(-7.9f, 0.9f, 0)).norm(), 0.0f, 1e-5f);
}

TEST(JudgeShot, FaultsACameraTooCloseOrInsideAndJudgesNoFirstPerson) {
  render::SceneData scene;
  test::addBox(scene, {50, -1, -1}, {51, 1, 1});  // far away
  const CollisionWorld world(scene);
  // 1 m away: 2.27 picture heights, over the 0.8 allowed for the user's 8 m
  const ShotQuality close =
      judgeShot(world, lookingAlongX({-1, 0.9f, 0}), subject(CamMode::ThirdPerson));
  EXPECT_EQ(close.faults & kShotClose, unsigned(kShotClose));
  // 1.5 m away, (0.55 * 1.5 + 0.35 sqrt(0.3025 + 2.25 - 0.1225)) / 2.1275 = 0.644231, so 1.38155:
  // too close for the user's 8 m, but the user's own 1 m asks for such a shot (1.1 x 1.69789
  // allowed)
  EXPECT_EQ(
      judgeShot(world, lookingAlongX({-1.5f, 0.9f, 0}), subject(CamMode::ThirdPerson)).faults &
          kShotClose,
      unsigned(kShotClose));
  ShotSubject near = subject(CamMode::ThirdPerson);
  near.tpcDistance = 1.0f;
  EXPECT_EQ(judgeShot(world, lookingAlongX({-1.5f, 0.9f, 0}), near).faults & kShotClose, 0u);
  // isometric shots are not framed
  EXPECT_EQ(judgeShot(world, lookingAlongX({-1, 0.9f, 0}), subject(CamMode::Isometric)).faults &
                kShotClose,
            0u);
  // 0.4 m from the axis is within 0.35 + 0.138 of it: inside
  const ShotQuality inside =
      judgeShot(world, lookingAlongX({-0.4f, 0.9f, 0}), subject(CamMode::Isometric));
  EXPECT_EQ(inside.faults & kShotInside, unsigned(kShotInside));
  const ShotQuality fp =
      judgeShot(world, lookingAlongX({-0.4f, 0.9f, 0}), subject(CamMode::FirstPerson));
  EXPECT_FALSE(fp.judged);
  EXPECT_FALSE(fp.bad());
  EXPECT_STREQ(shotFaultName(kShotUnseen | kShotClose), "unseen+close");
  EXPECT_STREQ(shotFaultName(kShotGood), "-");
}

}  // namespace
}  // namespace gamecam::game
