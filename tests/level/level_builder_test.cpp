// LevelBuilder primitives are closed and wound outward, and its two outputs agree.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <gamecam/levelgen/level_builder.h>
#include <gamecam/levelgen/levels.h>

namespace gamecam::game {
namespace {

using Vd = Eigen::Vector3d;
using Vd2 = Eigen::Vector2d;

TEST(LevelBuilder, MakesClosedOutwardPrimitivesOfTheRightVolume) {
  LevelBuilder b("volumes", "one object per primitive");
  const int m = b.material("grey", Vd(0.5, 0.5, 0.5));
  b.object("box");
  b.box(Vd(1, 2, 3), Vd(3, 5, 4), m);  // 2 x 3 x 1
  b.object("wall");
  b.wall(Vd2(0, 0), Vd2(3, 4), 0.5, 1, 3, m);  // 5 long, 0.5 thick, 2 high
  b.object("stairs");
  b.stairs(Vd(0, 0, 0), Vd2(0, 1), 2, 4, 0.25, 0.5, m);  // sum of columns
  b.object("ramp");
  b.ramp(Vd(0, 0, 0), Vd2(-1, 0), 2, 6, 3, m);  // wedge: 6 * 3 / 2 * 2
  b.object("pillar");
  b.pillar(0, 0, 0, 2, 1, 16, m);  // 16-gon prism
  b.object("slab");
  const int dark = b.material("dark", Vd(0.2, 0.2, 0.2));
  b.checkerSlab(Vd(-2, -1, -2), Vd(2, 0, 2), 1.0, m, dark);
  const auto volumes = b.signedVolumes();
  EXPECT_NEAR(volumes.at("box"), 6.0, 1e-6);
  EXPECT_NEAR(volumes.at("wall"), 5.0, 1e-3);
  EXPECT_NEAR(volumes.at("stairs"), 0.5 * 2 * 0.25 * (1 + 2 + 3 + 4), 1e-6);
  EXPECT_NEAR(volumes.at("ramp"), 18.0, 1e-6);
  EXPECT_NEAR(volumes.at("pillar"), 2 * 0.5 * 16 * std::sin(2 * M_PI / 16), 1e-3);
  EXPECT_NEAR(volumes.at("slab"), 16.0, 1e-6);
}

TEST(LevelBuilder, EveryLevelObjectIsClosedAndOutward) {
  for (const std::string& name : LevelNames()) {
    for (const auto& [object, volume] : BuildLevel(name).signedVolumes()) {
      EXPECT_GT(volume, 0.1) << name << " / " << object;
    }
  }
}

TEST(LevelBuilder, ChecksTheSlabTopInTwoMaterials) {
  LevelBuilder b("checker", "2 x 2 tiles");
  const int light = b.material("light", Vd(1, 1, 1));
  const int dark = b.material("dark", Vd(0, 0, 0));
  b.checkerSlab(Vd(0, -1, 0), Vd(2, 0, 2), 1.0, light, dark);
  const render::SceneData scene = b.toSceneData();
  ASSERT_EQ(scene.materials.size(), 2u);
  std::size_t upFacing[2] = {0, 0};
  for (const auto& mesh : scene.meshes) {
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
      if (mesh.normals[mesh.indices[i]].y() > 0.99f) ++upFacing[mesh.materialIndex];
    }
  }
  EXPECT_EQ(upFacing[light], 4u);  // two tiles of two triangles each
  EXPECT_EQ(upFacing[dark], 4u);
}

TEST(LevelBuilder, SplitsFacesForDenseLevels) {
  const LevelBuilder dense = BuildDenseTour(200000);
  EXPECT_NEAR(static_cast<double>(dense.triangleCount()), 200000.0, 20000.0);
  EXPECT_EQ(dense.toSceneData().triangleCount(), dense.triangleCount());
  EXPECT_GT(dense.triangleCount(), 20 * BuildLevel("tour").triangleCount());
}

TEST(LevelBuilder, WritesTheSameTextEveryTime) {
  const LevelBuilder a = BuildLevel("tour"), b = BuildLevel("tour");
  EXPECT_EQ(a.obj(), b.obj());
  EXPECT_EQ(a.mtl(), b.mtl());
  EXPECT_THAT(a.obj(), testing::HasSubstr("mtllib tour.mtl\n"));
  EXPECT_THAT(a.obj(), testing::Not(testing::HasSubstr("-0.0000")));
  EXPECT_THAT(a.mtl(), testing::HasSubstr("newmtl ground_light\n"));
}

TEST(LevelBuilder, KeepsTheTourUnderTwentyThousandTriangles) {
  EXPECT_LT(BuildLevel("tour").triangleCount(), 20000u);
}

TEST(LevelBuilder, RefusesAnUnknownLevel) {
  EXPECT_THROW(BuildLevel("no_such_level"), std::invalid_argument);
}

}  // namespace
}  // namespace gamecam::game
