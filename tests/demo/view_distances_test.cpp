// viewDistancesFor: rooms keep the defaults their goldens were rendered with; kilometre-scale
// levels push fog, ground, far plane and the director's far plane out to their size.
#include "view_distances.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace gamecam::game {
namespace {

render::SceneData Box(float x, float z) {
  render::SceneData s;
  s.boundsMin = Eigen::Vector3f(-x / 2, 0, -z / 2);
  s.boundsMax = Eigen::Vector3f(x / 2, 30, z / 2);
  return s;
}

TEST(ViewDistances, ALevelUpTo400MetresAcrossKeepsTheDefaults) {
  const ViewDistances d = viewDistancesFor(Box(62, 62));
  const ViewDistances defaults;
  EXPECT_EQ(d.farPlane, defaults.farPlane);
  EXPECT_EQ(d.fogStart, 60.0f);
  EXPECT_EQ(d.fogEnd, 400.0f);
  EXPECT_EQ(d.groundRadius, 500.0f);
  EXPECT_EQ(d.directorFarPlane, 2000.0f);
  EXPECT_EQ(viewDistancesFor(Box(280, 280)).fogEnd, 400.0f) << "396 m across";
}

TEST(ViewDistances, AKilometreTrackSeesItsFarSideThroughTheFogBeforeTheFarPlane) {
  const ViewDistances d = viewDistancesFor(Box(2315, 1549));  // TORCS street-1
  const float across = std::hypot(2315.0f, 1549.0f);
  EXPECT_FLOAT_EQ(d.fogEnd, across);
  EXPECT_FLOAT_EQ(d.fogStart, 0.15f * across);
  EXPECT_FLOAT_EQ(d.farPlane, 1.25f * across);
  EXPECT_GT(d.farPlane, d.fogEnd) << "the clip lies in total fog";
  EXPECT_GE(d.groundRadius, d.fogEnd);
  EXPECT_GT(d.directorFarPlane, d.farPlane);
}

TEST(ViewDistances, BoundsThatAreNotFiniteKeepTheDefaults) {
  render::SceneData s;
  s.boundsMin = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  s.boundsMax = -s.boundsMin;
  EXPECT_EQ(viewDistancesFor(s).fogEnd, 400.0f);
}

}  // namespace
}  // namespace gamecam::game
