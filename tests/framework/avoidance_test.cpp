// Tests of the avoidance-name list and camera-mode names.
#include <iterator>

#include <gtest/gtest.h>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/camera_mode.h>

namespace gamecam::game {
namespace {

TEST(Avoidance, KnowsTheFourStrategiesOfTheInterfaceAndSmart) {
  EXPECT_TRUE(IsAvoidanceName("none"));
  EXPECT_TRUE(IsAvoidanceName("ray"));
  EXPECT_TRUE(IsAvoidanceName("sphere"));
  EXPECT_TRUE(IsAvoidanceName("ray+sphere"));
  EXPECT_TRUE(IsAvoidanceName("smart"));
  EXPECT_FALSE(IsAvoidanceName("Ray"));
  EXPECT_FALSE(IsAvoidanceName(""));
}

TEST(Avoidance, XButtonCyclesThroughEveryNameAndWrapsAround) {
  std::string_view name = kAvoidanceNames[0];
  for (std::size_t i = 1; i <= std::size(kAvoidanceNames); ++i) {
    name = NextAvoidance(name);
    EXPECT_EQ(name, kAvoidanceNames[i % std::size(kAvoidanceNames)]);
  }
  EXPECT_EQ(NextAvoidance("ray"), "sphere");
  EXPECT_EQ(NextAvoidance("no such strategy"), "none");
}

TEST(Avoidance, ListsNamesForHelpTexts) {
  EXPECT_EQ(AvoidanceNameList(), "none|ray|sphere|ray+sphere|smart");
  EXPECT_EQ(AvoidanceNameList(", "), "none, ray, sphere, ray+sphere, smart");
}

TEST(CameraMode, NamesRoundTrip) {
  for (CameraMode m : {CameraMode::FirstPerson, CameraMode::ThirdPerson, CameraMode::Isometric}) {
    EXPECT_EQ(ParseCameraMode(CameraModeName(m)), m);
  }
  EXPECT_EQ(CameraModeName(CameraMode::Isometric), "isometric");
  EXPECT_FALSE(ParseCameraMode("top_down").has_value());
}

TEST(CameraMode, YButtonCyclesFirstThirdIsometricAndBack) {
  EXPECT_EQ(NextCameraMode(CameraMode::FirstPerson), CameraMode::ThirdPerson);
  EXPECT_EQ(NextCameraMode(CameraMode::ThirdPerson), CameraMode::Isometric);
  EXPECT_EQ(NextCameraMode(CameraMode::Isometric), CameraMode::FirstPerson);
}

}  // namespace
}  // namespace gamecam::game
