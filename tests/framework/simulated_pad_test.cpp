// Tests of the simulated pad's timeline semantics (simulated_pad.h), frame by frame.
#include <memory>

#include <gtest/gtest.h>

#include <gamecam/game/gamepad.h>
#include <gamecam/game/simulated_pad.h>

#include "test_scripts.h"

namespace gamecam::game {
namespace {

using testing::ScriptWithTimeline;

Eigen::Vector2f LeftAt(const SimulatedPad& pad, std::int64_t frame) {
  return pad.StateAt(frame).ThumbSticks.Left;
}
bool ADownAt(const SimulatedPad& pad, std::int64_t frame) {
  return pad.StateAt(frame).Buttons.A == ButtonState::Pressed;
}

TEST(SimulatedPad, EventAtHalfASecondLandsOnFrame30At60Hz) {
  const SimulatedPad pad(ScriptWithTimeline("  - {at: 0.5, left_stick: [0, 1]}\n"));
  EXPECT_EQ(LeftAt(pad, 29), Eigen::Vector2f(0, 0));
  EXPECT_EQ(LeftAt(pad, 30), Eigen::Vector2f(0, 1));
}

TEST(SimulatedPad, EventBetweenFramesLandsOnTheNextFrame) {
  // 0.51 s * 60 = 30.6: frame 30 (t = 0.5) is before it, frame 31 (t = 0.5167) the first after.
  const SimulatedPad pad(ScriptWithTimeline("  - {at: 0.51, left_stick: [1, 0]}\n"));
  EXPECT_EQ(LeftAt(pad, 30), Eigen::Vector2f(0, 0));
  EXPECT_EQ(LeftAt(pad, 31), Eigen::Vector2f(1, 0));
}

TEST(SimulatedPad, EventAtZeroAppliesOnTheFirstFrame) {
  const SimulatedPad pad(ScriptWithTimeline("  - {at: 0, right_stick: [0, -0.5]}\n"));
  EXPECT_EQ(pad.StateAt(0).ThumbSticks.Right, Eigen::Vector2f(0, -0.5f));
}

TEST(SimulatedPad, StickHoldsUntilALaterEventChangesIt) {
  const SimulatedPad pad(
      ScriptWithTimeline("  - {at: 0, left_stick: [0, 1]}\n"
                         "  - {at: 2, left_stick: [0.5, 0]}\n"));
  EXPECT_EQ(LeftAt(pad, 0), Eigen::Vector2f(0, 1));
  EXPECT_EQ(LeftAt(pad, 119), Eigen::Vector2f(0, 1));
  EXPECT_EQ(LeftAt(pad, 120), Eigen::Vector2f(0.5f, 0));
  EXPECT_EQ(LeftAt(pad, 599), Eigen::Vector2f(0.5f, 0));
}

TEST(SimulatedPad, ForKeepsTheControlOnlyFromAtUpToAtPlusFor) {
  // Active on frames with 1.0 <= t < 1.5: frames 60..89; neutral again on frame 90.
  const SimulatedPad pad(ScriptWithTimeline("  - {at: 1.0, right_stick: [0, 0.5], for: 0.5}\n"));
  EXPECT_EQ(pad.StateAt(59).ThumbSticks.Right, Eigen::Vector2f(0, 0));
  EXPECT_EQ(pad.StateAt(60).ThumbSticks.Right, Eigen::Vector2f(0, 0.5f));
  EXPECT_EQ(pad.StateAt(89).ThumbSticks.Right, Eigen::Vector2f(0, 0.5f));
  EXPECT_EQ(pad.StateAt(90).ThumbSticks.Right, Eigen::Vector2f(0, 0));
}

TEST(SimulatedPad, LaterEventOverridesAnEarlierForAndIsNotEndedByIt) {
  const SimulatedPad pad(
      ScriptWithTimeline("  - {at: 0, left_stick: [0, 1], for: 2}\n"
                         "  - {at: 1, left_stick: [1, 0]}\n"));
  EXPECT_EQ(LeftAt(pad, 59), Eigen::Vector2f(0, 1));
  EXPECT_EQ(LeftAt(pad, 60), Eigen::Vector2f(1, 0));
  EXPECT_EQ(LeftAt(pad, 120), Eigen::Vector2f(1, 0));  // the first event's for has no say
  EXPECT_EQ(LeftAt(pad, 500), Eigen::Vector2f(1, 0));
}

TEST(SimulatedPad, PressIsDownForExactlyOneFrame) {
  const SimulatedPad pad(ScriptWithTimeline("  - {at: 4.5, press: a}\n"));
  EXPECT_FALSE(ADownAt(pad, 269));
  EXPECT_TRUE(ADownAt(pad, 270));
  EXPECT_FALSE(ADownAt(pad, 271));
}

TEST(SimulatedPad, HoldLastsUntilRelease) {
  const SimulatedPad pad(
      ScriptWithTimeline("  - {at: 1, hold: a}\n"
                         "  - {at: 3, release: a}\n"));
  EXPECT_FALSE(ADownAt(pad, 59));
  EXPECT_TRUE(ADownAt(pad, 60));
  EXPECT_TRUE(ADownAt(pad, 179));
  EXPECT_FALSE(ADownAt(pad, 180));
}

TEST(SimulatedPad, HoldWithForReleasesByItself) {
  // interfaces.md: {at: 3.0, hold: dpad_down, for: 1.5} -> frames 180..269.
  const SimulatedPad pad(ScriptWithTimeline("  - {at: 3.0, hold: dpad_down, for: 1.5}\n"));
  EXPECT_EQ(pad.StateAt(179).DPad.Down, ButtonState::Released);
  EXPECT_EQ(pad.StateAt(180).DPad.Down, ButtonState::Pressed);
  EXPECT_EQ(pad.StateAt(269).DPad.Down, ButtonState::Pressed);
  EXPECT_EQ(pad.StateAt(270).DPad.Down, ButtonState::Released);
}

TEST(SimulatedPad, OneEventSetsSeveralControlsAndForAppliesToAllOfThem) {
  const SimulatedPad pad(ScriptWithTimeline(
      "  - {at: 1, left_stick: [0, 1], left_trigger: 0.75, hold: [x, right_shoulder], for: 1}\n"));
  const GamePadState on = pad.StateAt(60);
  EXPECT_EQ(on.ThumbSticks.Left, Eigen::Vector2f(0, 1));
  EXPECT_FLOAT_EQ(on.Triggers.Left, 0.75f);
  EXPECT_EQ(on.Buttons.X, ButtonState::Pressed);
  EXPECT_EQ(on.Buttons.RightShoulder, ButtonState::Pressed);
  const GamePadState off = pad.StateAt(120);
  EXPECT_EQ(off.ThumbSticks.Left, Eigen::Vector2f(0, 0));
  EXPECT_EQ(off.Triggers.Left, 0.0f);
  EXPECT_EQ(off.Buttons.X, ButtonState::Released);
  EXPECT_EQ(off.Buttons.RightShoulder, ButtonState::Released);
}

TEST(SimulatedPad, EveryScriptButtonNameReachesItsButton) {
  const struct {
    const char* name;
    Buttons button;
  } cases[] = {{"a", Buttons::A},
               {"b", Buttons::B},
               {"x", Buttons::X},
               {"y", Buttons::Y},
               {"back", Buttons::Back},
               {"start", Buttons::Start},
               {"left_shoulder", Buttons::LeftShoulder},
               {"right_shoulder", Buttons::RightShoulder},
               {"left_stick_button", Buttons::LeftStick},
               {"right_stick_button", Buttons::RightStick},
               {"dpad_up", Buttons::DPadUp},
               {"dpad_down", Buttons::DPadDown},
               {"dpad_left", Buttons::DPadLeft},
               {"dpad_right", Buttons::DPadRight}};
  for (const auto& c : cases) {
    const SimulatedPad pad(ScriptWithTimeline(std::string("  - {at: 0, press: ") + c.name + "}\n"));
    EXPECT_EQ(pad.StateAt(0).DownButtons(), c.button) << c.name;
    EXPECT_EQ(pad.StateAt(1).DownButtons(), Buttons::None) << c.name;
    EXPECT_EQ(ScriptButtonName(c.button), c.name);
  }
}

TEST(SimulatedPad, RightTriggerAndLaterChanges) {
  const SimulatedPad pad(
      ScriptWithTimeline("  - {at: 0, right_trigger: 1}\n"
                         "  - {at: 0.5, right_trigger: 0.25}\n"));
  EXPECT_FLOAT_EQ(pad.StateAt(29).Triggers.Right, 1.0f);
  EXPECT_FLOAT_EQ(pad.StateAt(30).Triggers.Right, 0.25f);
}

TEST(SimulatedPad, OnlyPlayerOneIsConnected) {
  SimulatedPad pad(ScriptWithTimeline("  - {at: 0, hold: a}\n"));
  pad.BeginFrame(0);
  EXPECT_TRUE(pad.GetRawState(PlayerIndex::One).IsConnected);
  EXPECT_FALSE(pad.GetRawState(PlayerIndex::Two).IsConnected);
  EXPECT_FALSE(pad.GetRawState(PlayerIndex::Four).IsConnected);
}

TEST(SimulatedPad, PacketNumberChangesExactlyWhenTheInputChanges) {
  const SimulatedPad pad(
      ScriptWithTimeline("  - {at: 0, left_stick: [0, 1]}\n"
                         "  - {at: 1, press: b}\n"));
  EXPECT_EQ(pad.StateAt(0).PacketNumber, pad.StateAt(59).PacketNumber);
  EXPECT_NE(pad.StateAt(59).PacketNumber, pad.StateAt(60).PacketNumber);  // b down
  EXPECT_NE(pad.StateAt(60).PacketNumber, pad.StateAt(61).PacketNumber);  // b up
  EXPECT_EQ(pad.StateAt(61).PacketNumber, pad.StateAt(400).PacketNumber);
}

TEST(SimulatedPad, StickValuesAreRawAndGetStateAppliesTheDeadZone) {
  auto pad =
      std::make_shared<SimulatedPad>(ScriptWithTimeline("  - {at: 0, left_stick: [0.2, 0.5]}\n"));
  GamePad::SetSource(pad);
  GamePad::BeginFrame(0);
  const GamePadState s = GamePad::GetState(PlayerIndex::One);
  EXPECT_EQ(s.ThumbSticks.Left.x(), 0.0f);                         // inside d_L
  EXPECT_NEAR(s.ThumbSticks.Left.y(), 8534.5f / 24918.0f, 1e-6f);  // rescaled
  EXPECT_FLOAT_EQ(GamePad::GetState(PlayerIndex::One, GamePadDeadZone::None).ThumbSticks.Left.x(),
                  0.2f);
  GamePad::SetSource(nullptr);
}

TEST(SimulatedPad, BeginFrameMovesTheCurrentFrameInAnyOrder) {
  SimulatedPad pad(ScriptWithTimeline("  - {at: 1, hold: y}\n"));
  EXPECT_EQ(pad.CurrentFrame(), 0);
  pad.BeginFrame(100);
  EXPECT_EQ(pad.GetRawState(PlayerIndex::One).Buttons.Y, ButtonState::Pressed);
  pad.BeginFrame(10);
  EXPECT_EQ(pad.GetRawState(PlayerIndex::One).Buttons.Y, ButtonState::Released);
  pad.BeginFrame(-5);
  EXPECT_EQ(pad.CurrentFrame(), 0);
}

TEST(SimulatedPad, FrameRateSetsTheFrameEventsLandOn) {
  // At 30 Hz, at: 0.5 is frame 15 and for: 0.1 covers frames with 0.5 <= t < 0.6: 15, 16, 17.
  const SimulatedPad pad(ScriptWithTimeline("  - {at: 0.5, hold: a, for: 0.1}\n", 30));
  EXPECT_FALSE(ADownAt(pad, 14));
  EXPECT_TRUE(ADownAt(pad, 15));
  EXPECT_TRUE(ADownAt(pad, 17));
  EXPECT_FALSE(ADownAt(pad, 18));
}

TEST(SimulatedPad, HandBuiltScriptsWithConflictsLetTheLaterEventWin) {
  Script script;
  script.frameRate = 60;
  TimelineEvent first;
  first.at = 1.0;
  first.leftStick = Eigen::Vector2f(0, 1);
  TimelineEvent second = first;
  second.leftStick = Eigen::Vector2f(1, 0);
  TimelineEvent early;  // out of order
  early.at = 0.0;
  early.leftStick = Eigen::Vector2f(-1, 0);
  script.timeline = {first, second, early};
  const SimulatedPad pad(script);
  EXPECT_EQ(LeftAt(pad, 0), Eigen::Vector2f(-1, 0));
  EXPECT_EQ(LeftAt(pad, 60), Eigen::Vector2f(1, 0));
}

}  // namespace
}  // namespace gamecam::game
