// Tests of XNA's dead-zone modes against values worked by hand from XInput's constants:
// left dead zone d_L = 7849/32767, right d_R = 8689/32767; outside the dead zone an axis maps to
// (v - d) / (1 - d) = (32767 v - 7849) / (32767 - 7849) on the left stick.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <gamecam/game/gamepad_dead_zone.h>

namespace gamecam::game {
namespace {

constexpr float kTol = 1e-6f;

TEST(GamePadDeadZone, UsesXInputThresholds) {
  EXPECT_FLOAT_EQ(kLeftThumbDeadZone, 0.23953978f);
  EXPECT_FLOAT_EQ(kRightThumbDeadZone, 0.26517533f);
  EXPECT_FLOAT_EQ(kTriggerThreshold, 0.11764706f);
}

TEST(GamePadDeadZone, IndependentAxesZeroesEachAxisInsideTheDeadZone) {
  // x = 0.2 < d_L is dropped although the stick as a whole (length 0.94) is far out.
  const Eigen::Vector2f p =
      ApplyStickDeadZone({0.2f, 0.92f}, kLeftThumbDeadZone, GamePadDeadZone::IndependentAxes);
  EXPECT_EQ(p.x(), 0.0f);
  // y: (0.92 * 32767 - 7849) / 24918 = 22296.64 / 24918
  EXPECT_NEAR(p.y(), 22296.64f / 24918.0f, kTol);
}

TEST(GamePadDeadZone, IndependentAxesRescalesTheLiveRangeOntoZeroToOne) {
  const Eigen::Vector2f p =
      ApplyStickDeadZone({0.5f, -0.8f}, kLeftThumbDeadZone, GamePadDeadZone::IndependentAxes);
  EXPECT_NEAR(p.x(), 8534.5f / 24918.0f, kTol);    // (16383.5 - 7849) / 24918 = 0.342503
  EXPECT_NEAR(p.y(), -18364.6f / 24918.0f, kTol);  // -(26213.6 - 7849) / 24918 = -0.737001
  // Full deflection stays full, the threshold itself maps to 0.
  EXPECT_NEAR(ApplyAxisDeadZone(1.0f, kLeftThumbDeadZone), 1.0f, kTol);
  EXPECT_NEAR(ApplyAxisDeadZone(-1.0f, kLeftThumbDeadZone), -1.0f, kTol);
  EXPECT_EQ(ApplyAxisDeadZone(kLeftThumbDeadZone, kLeftThumbDeadZone), 0.0f);
}

TEST(GamePadDeadZone, RightStickHasTheLargerDeadZone) {
  GamePadState raw;
  raw.IsConnected = true;
  raw.ThumbSticks.Left = {0.25f, 0.5f};
  raw.ThumbSticks.Right = {0.25f, 0.5f};
  const GamePadState s = ApplyDeadZone(raw, GamePadDeadZone::IndependentAxes);
  // 0.25 is just outside d_L = 0.2395 but inside d_R = 0.2652.
  EXPECT_NEAR(s.ThumbSticks.Left.x(), (0.25f * 32767 - 7849) / 24918.0f, kTol);
  EXPECT_EQ(s.ThumbSticks.Right.x(), 0.0f);
  EXPECT_NEAR(s.ThumbSticks.Right.y(), 7694.5f / 24078.0f, kTol);  // (16383.5 - 8689) / 24078
}

TEST(GamePadDeadZone, CircularComparesTheStickLength) {
  // (0.3, 0.4) has length 0.5: rescaled to length 8534.5 / 24918 along the same direction.
  const Eigen::Vector2f p =
      ApplyStickDeadZone({0.3f, 0.4f}, kLeftThumbDeadZone, GamePadDeadZone::Circular);
  EXPECT_NEAR(p.x(), 0.6f * 8534.5f / 24918.0f, kTol);
  EXPECT_NEAR(p.y(), 0.8f * 8534.5f / 24918.0f, kTol);
  // (0.2, 0.1): length 0.224 < d_L, dropped.
  EXPECT_EQ(ApplyStickDeadZone({0.2f, 0.1f}, kLeftThumbDeadZone, GamePadDeadZone::Circular),
            Eigen::Vector2f(0.0f, 0.0f));
  // (0.2, 0.2): length 0.283 > d_L, kept, while IndependentAxes drops both axes.
  const Eigen::Vector2f diagonal =
      ApplyStickDeadZone({0.2f, 0.2f}, kLeftThumbDeadZone, GamePadDeadZone::Circular);
  EXPECT_GT(diagonal.x(), 0.0f);
  EXPECT_NEAR(diagonal.x(), diagonal.y(), kTol);
  EXPECT_EQ(ApplyStickDeadZone({0.2f, 0.2f}, kLeftThumbDeadZone, GamePadDeadZone::IndependentAxes),
            Eigen::Vector2f(0.0f, 0.0f));
}

TEST(GamePadDeadZone, CircularNormalisesResultsLongerThanOne) {
  const Eigen::Vector2f p =
      ApplyStickDeadZone({1.0f, 1.0f}, kLeftThumbDeadZone, GamePadDeadZone::Circular);
  EXPECT_NEAR(p.norm(), 1.0f, kTol);
  EXPECT_NEAR(p.x(), p.y(), kTol);
}

TEST(GamePadDeadZone, NoneKeepsRawValuesButClampsEachAxis) {
  EXPECT_EQ(ApplyStickDeadZone({0.1f, -0.05f}, kLeftThumbDeadZone, GamePadDeadZone::None),
            Eigen::Vector2f(0.1f, -0.05f));
  EXPECT_EQ(ApplyStickDeadZone({1.5f, -2.0f}, kLeftThumbDeadZone, GamePadDeadZone::None),
            Eigen::Vector2f(1.0f, -1.0f));
}

TEST(GamePadDeadZone, TriggersAreClampedNotDeadZoned) {
  GamePadState raw;
  raw.IsConnected = true;
  raw.Triggers.Left = 0.05f;
  raw.Triggers.Right = 1.5f;
  const GamePadState s = ApplyDeadZone(raw, GamePadDeadZone::IndependentAxes);
  EXPECT_FLOAT_EQ(s.Triggers.Left, 0.05f);
  EXPECT_FLOAT_EQ(s.Triggers.Right, 1.0f);
}

TEST(GamePadDeadZone, StickDirectionsFollowRawPositionsWhateverTheMode) {
  GamePadState raw;
  raw.IsConnected = true;
  raw.ThumbSticks.Left = {0.25f, -0.3f};   // right and down, past d_L
  raw.ThumbSticks.Right = {-0.25f, 0.9f};  // x inside d_R, up
  for (GamePadDeadZone mode :
       {GamePadDeadZone::None, GamePadDeadZone::IndependentAxes, GamePadDeadZone::Circular}) {
    const GamePadState s = ApplyDeadZone(raw, mode);
    EXPECT_TRUE(s.IsButtonDown(Buttons::LeftThumbstickRight | Buttons::LeftThumbstickDown));
    EXPECT_TRUE(s.IsButtonUp(Buttons::LeftThumbstickLeft));
    EXPECT_TRUE(s.IsButtonDown(Buttons::RightThumbstickUp));
    EXPECT_TRUE(s.IsButtonUp(Buttons::RightThumbstickLeft));
  }
}

TEST(GamePadDeadZone, NaNInputNeverLeavesAsNaN) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (GamePadDeadZone mode :
       {GamePadDeadZone::None, GamePadDeadZone::IndependentAxes, GamePadDeadZone::Circular}) {
    const Eigen::Vector2f p = ApplyStickDeadZone({nan, 0.5f}, kLeftThumbDeadZone, mode);
    EXPECT_FALSE(std::isnan(p.x()));
    EXPECT_FALSE(std::isnan(p.y()));
  }
}

}  // namespace
}  // namespace gamecam::game
