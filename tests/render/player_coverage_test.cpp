// The player's pixel coverage on real Mesa contexts: a capsule of radius 0.35 m and height
// 1.8 m with its feet at the origin, seen from 8 m along +X by a 50 deg, 16:9 camera at
// 640 x 360: 360 / (2 tan 25 deg) = 386.0 pixels per radian near the centre, so 48.25 pixels
// per metre at 8 m. Walls are boxes of the level; the expected fractions are worked from the
// geometry in each test.
#include <cmath>

#include <gtest/gtest.h>

#include <gamecam/render/png_io.h>
#include <gamecam/render/renderer.h>

#include "coverage_pass.h"
#include "test_scenes.h"

namespace gamecam::render {
namespace {

constexpr int kW = 640, kH = 360;
constexpr float kPi = 3.14159265f;
constexpr float kR = 0.35f, kHeight = 1.8f;
const float kFocalPx = float(kH) / (2.0f * std::tan(25.0f * kPi / 180.0f));  // 386.0

// The capsule seen from `eye` looking along +X, horizontally.
Frame capsuleFrom(const Eigen::Vector3f& eye) {
  Frame f;
  f.main.view = lookAt(eye, eye + Eigen::Vector3f::UnitX());
  f.main.projection = perspective(50.0f, float(kW) / float(kH), 0.1f, 500.0f);
  f.player.feetPosition = {0, 0, 0};
  f.player.radius = kR;
  f.player.height = kHeight;
  return f;
}

// Shifts the picture by `ndc` picture half-widths to the left (an off-centre lens): what lay
// at NDC x = ndc now lies at the centre.
void shiftPicture(Frame& f, float ndc) {
  Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
  t(0, 3) = -ndc;
  f.main.projection = t * f.main.projection;
}

SceneData wall(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  SceneData s;
  Material m;
  m.name = "wall";
  s.materials.push_back(m);
  testing::addBox(s, 0.5f * (lo + hi), 0.5f * (hi - lo), 0, "wall");
  return s;
}

struct Counter {
  std::unique_ptr<Backend> backend = createBackend("auto", kW, kH);
  Renderer renderer{*backend};
  explicit Counter(const SceneData& scene) { renderer.upload(scene); }
  PlayerCoverage count(const Frame& f, const std::string& maskName = "") {
    if (maskName.empty()) return renderer.playerCoverage(f);
    Image mask;
    const PlayerCoverage c = renderer.playerCoverage(f, &mask);
    writePng(testing::outputPath("coverage_" + maskName + ".png"), mask);
    return c;
  }
};

long whitePixels(const Image& image) {
  long n = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) n += image.rgba[i] == 255;
  return n;
}

TEST(PlayerCoverage, ACapsuleAloneIsWhollySeenAndCoversItsProjectedArea) {
  Counter c{SceneData{}};
  const PlayerCoverage cov = c.count(capsuleFrom({-8, 0.9f, 0}), "alone");
  EXPECT_EQ(cov.visible, cov.alone);
  EXPECT_DOUBLE_EQ(cov.fraction(), 1.0);
  // A rectangle 2r x (h - 2r) and a disc of radius r, 8 m away: (0.77 + 0.3848) m^2 x
  // 48.25^2 = 2688 pixels; the 24-sided mesh inside the true capsule covers about 1 % less.
  const double area = (2 * kR * (kHeight - 2 * kR) + kPi * kR * kR) * std::pow(kFocalPx / 8, 2);
  EXPECT_NEAR(double(cov.alone), 0.99 * area, 0.02 * area) << "area " << area;
}

TEST(PlayerCoverage, CountsWhatTheMaskShows) {
  Counter c{wall({-4, -1, -5}, {-3.8f, 0.9f, 5})};
  Image mask;
  const PlayerCoverage cov = c.renderer.playerCoverage(capsuleFrom({-8, 0.9f, 0}), &mask);
  writePng(testing::outputPath("coverage_mask_half_wall.png"), mask);
  EXPECT_GT(cov.visible, 500);
  EXPECT_EQ(whitePixels(mask), cov.visible);
}

TEST(PlayerCoverage, HalfBehindALowWallIsHalfSeen) {
  // The eye at the capsule's mid height (0.9 m) and a wall topping at 0.9 m: the line to any
  // point below 0.9 m crosses the wall, to any point above it passes over. The horizontal
  // plane through the eye is a mirror plane of the capsule and meets the picture in its
  // middle row boundary: exactly half the pixels, up to the mesh's symmetry.
  Counter c{wall({-4, -1, -5}, {-3.8f, 0.9f, 5})};
  const PlayerCoverage cov = c.count(capsuleFrom({-8, 0.9f, 0}), "half_low_wall");
  EXPECT_NEAR(cov.fraction(), 0.5, 0.005) << cov.visible << " of " << cov.alone;
}

TEST(PlayerCoverage, HalfBehindAWallsEdgeIsHalfSeen) {
  // A tall wall whose vertical edge at z = 0 is in line with the eye and the capsule's axis:
  // it hides z < 0 (the picture's left half of the capsule) and nothing of z > 0.
  Counter c{wall({-4, -1, -5}, {-3.8f, 3, 0})};
  const PlayerCoverage cov = c.count(capsuleFrom({-8, 0.9f, 0}), "half_wall_edge");
  EXPECT_NEAR(cov.fraction(), 0.5, 0.01) << cov.visible << " of " << cov.alone;
}

TEST(PlayerCoverage, AWallHidingTheLowerHalfOfTheFeetHidesHalfTheirDisc) {
  // The eye at 0.35 m, the centre of the lower hemisphere, on the optical axis 8 m away, and a
  // wall topping at 0.35 m: what is hidden is the half of that sphere below the axis, whose
  // picture is half a disc of radius f r / sqrt(d^2 - r^2) (the cylinder lies above):
  // pi 0.1225 386^2 / 63.88 / 2 = 448.8 pixels, about 1.5 % less for the 12-ring mesh.
  Counter c{wall({-4, -1, -5}, {-3.8f, 0.35f, 5})};
  const PlayerCoverage cov = c.count(capsuleFrom({-8, 0.35f, 0}), "lower_feet");
  const double hidden = 0.5 * kPi * kR * kR * kFocalPx * kFocalPx / (64.0 - kR * kR);
  EXPECT_NEAR(double(cov.alone - cov.visible), 0.985 * hidden, 0.02 * hidden);
  EXPECT_GT(cov.fraction(), 0.8);
}

TEST(PlayerCoverage, HalfOutsideThePictureIsHalfSeen) {
  // The capsule straight ahead, its picture mirror-symmetric about the centre column; the
  // picture shifted by one half-width puts that column on its left edge.
  Counter c{SceneData{}};
  const PlayerCoverage centred = c.count(capsuleFrom({-8, 0.9f, 0}));
  Frame f = capsuleFrom({-8, 0.9f, 0});
  shiftPicture(f, -1.0f);
  const PlayerCoverage cut = c.count(f, "half_outside");
  EXPECT_NEAR(cut.fraction(), 0.5, 0.01) << cut.visible << " of " << cut.alone;
  EXPECT_NEAR(double(cut.alone), double(centred.alone), 0.002 * double(centred.alone));
}

TEST(PlayerCoverage, ACapsuleBesideThePictureIsCountedButNotSeen) {
  // Two picture widths to the right and to the left: all of it off the picture, and at the
  // same pixel density as when it is on it.
  Counter c{SceneData{}};
  const PlayerCoverage centred = c.count(capsuleFrom({-8, 0.9f, 0}));
  for (float shift : {4.0f, -4.0f, 12.0f}) {
    Frame f = capsuleFrom({-8, 0.9f, 0});
    shiftPicture(f, shift);
    const PlayerCoverage off = c.count(f);
    EXPECT_EQ(off.visible, 0) << shift;
    EXPECT_NEAR(double(off.alone), double(centred.alone), 0.002 * double(centred.alone)) << shift;
  }
}

TEST(PlayerCoverage, WhatTheNearPlaneCutsOffCountsInNeither) {
  Counter c{SceneData{}};
  // the eye inside the capsule: every front face faces away, nothing is counted
  const PlayerCoverage inside = c.count(capsuleFrom({0, 0.9f, 0}));
  EXPECT_EQ(inside.alone, 0);
  EXPECT_EQ(inside.visible, 0);
  EXPECT_DOUBLE_EQ(inside.fraction(), 0.0);
  // 0.42 m from the axis the eye sees the side between 0.35 and r^2 / 0.42 = 0.292 m in front
  // of the axis, 0.13 .. 0.18 m to either side (56 deg off the axis: turn to look there); the
  // near plane, 0.1 m ahead, cuts into that band
  Frame f = capsuleFrom({-0.42f, 0.9f, 0});
  f.main.view = lookAt({-0.42f, 0.9f, 0}, {-0.3f, 0.9f, 0.18f});
  const PlayerCoverage cut = c.count(f, "near_cut");
  f.main.projection = perspective(50.0f, float(kW) / float(kH), 0.02f, 500.0f);
  const PlayerCoverage whole = c.count(f, "near_whole");
  EXPECT_GT(cut.visible, 0);
  EXPECT_LE(cut.visible, cut.alone);
  EXPECT_LT(cut.alone, whole.alone * 9 / 10) << "the near plane cuts part of it off";
  EXPECT_LT(cut.visible, whole.visible);
}

TEST(PlayerCoverage, LeavesThePictureInTheColourBufferAlone) {
  Counter c{testing::richScene()};
  Frame f = testing::richFrame(kW, kH);
  Image before, after;
  c.renderer.render(f, before);
  const PlayerCoverage cov = c.renderer.playerCoverage(f);
  c.backend->readPixels(after);
  EXPECT_GT(cov.alone, 0);
  EXPECT_EQ(before.rgba, after.rgba);
  // and the next frame draws as if no count had been made
  Image again;
  c.renderer.render(f, again);
  EXPECT_EQ(before.rgba, again.rgba);
}

TEST(PlayerCoverage, CountsThePlayerTheMainViewHides) {
  Counter c{SceneData{}};
  Frame f = capsuleFrom({-8, 0.9f, 0});
  const PlayerCoverage shown = c.count(f);
  f.player.inMainView = false;
  f.player.visible = false;
  const PlayerCoverage hidden = c.count(f);
  EXPECT_EQ(hidden.alone, shown.alone);
  EXPECT_EQ(hidden.visible, shown.visible);
}

TEST(CoverageTiles, CoverTheBoxInFrontOfTheNearPlane) {
  const Frame f = capsuleFrom({-8, 0.9f, 0});
  const Eigen::Matrix4f vp = f.main.projection * f.main.view;
  const Eigen::Vector3f lo(-kR, 0, -kR), hi(kR, kHeight, kR);
  const detail::TileRange centred = detail::coverageTiles(vp, lo, hi);
  EXPECT_EQ(centred.firstX, 0);
  EXPECT_EQ(centred.lastX, 0);
  EXPECT_EQ(centred.firstY, 0);
  EXPECT_EQ(centred.lastY, 0);
  // 8 m ahead the picture's right edge is 8 tan 25 16/9 = 6.632 m to the right (+Z)
  const Eigen::Vector3f edge(0, 0, 6.632f);
  const detail::TileRange right = detail::coverageTiles(vp, lo + edge, hi + edge);
  EXPECT_EQ(right.firstX, 0);
  EXPECT_EQ(right.lastX, 1);
  EXPECT_EQ(right.lastY, 0);
  EXPECT_TRUE(
      detail::coverageTiles(vp, lo - Eigen::Vector3f(9, 0, 0), hi - Eigen::Vector3f(9, 0, 0))
          .empty())
      << "behind the eye";
}

}  // namespace
}  // namespace gamecam::render
