// Tests of GamePad::GetState, the installed source and GamePadState's button queries.
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include <gamecam/game/gamepad.h>

namespace gamecam::game {
namespace {

/// A source that reports one fixed raw state for player one.
class FixedSource : public GamePadSource {
 public:
  explicit FixedSource(GamePadState s) : state_(s) {}
  void BeginFrame(std::int64_t frame) override { lastFrame = frame; }
  GamePadState GetRawState(PlayerIndex player) const override {
    return player == PlayerIndex::One ? state_ : GamePadState{};
  }
  std::int64_t lastFrame = -1;

 private:
  GamePadState state_;
};

class GamePadTest : public ::testing::Test {
 protected:
  void TearDown() override { GamePad::SetSource(nullptr); }
};

TEST_F(GamePadTest, WithNoSourceEveryPadIsDisconnectedAndAtRest) {
  GamePad::SetSource(nullptr);
  for (PlayerIndex p :
       {PlayerIndex::One, PlayerIndex::Two, PlayerIndex::Three, PlayerIndex::Four}) {
    const GamePadState s = GamePad::GetState(p);
    EXPECT_FALSE(s.IsConnected);
    EXPECT_EQ(s.ThumbSticks.Left, Eigen::Vector2f::Zero());
    EXPECT_EQ(s.Buttons.A, ButtonState::Released);
    EXPECT_TRUE(s.IsButtonUp(Buttons::A));
  }
  GamePad::BeginFrame(3);  // harmless without a source
}

TEST_F(GamePadTest, GetStateAppliesIndependentAxesByDefault) {
  GamePadState raw;
  raw.IsConnected = true;
  raw.ThumbSticks.Left = {0.5f, 0.1f};
  GamePad::SetSource(std::make_shared<FixedSource>(raw));
  const GamePadState s = GamePad::GetState(PlayerIndex::One);
  EXPECT_TRUE(s.IsConnected);
  EXPECT_NEAR(s.ThumbSticks.Left.x(), 8534.5f / 24918.0f, 1e-6f);
  EXPECT_EQ(s.ThumbSticks.Left.y(), 0.0f);
  const GamePadState rawRead = GamePad::GetState(PlayerIndex::One, GamePadDeadZone::None);
  EXPECT_FLOAT_EQ(rawRead.ThumbSticks.Left.y(), 0.1f);
  EXPECT_FALSE(GamePad::GetState(PlayerIndex::Two).IsConnected);
}

TEST_F(GamePadTest, BeginFrameReachesTheInstalledSource) {
  auto source = std::make_shared<FixedSource>(GamePadState{});
  GamePad::SetSource(source);
  EXPECT_EQ(GamePad::Source(), source);
  GamePad::BeginFrame(42);
  EXPECT_EQ(source->lastFrame, 42);
}

TEST_F(GamePadTest, EachThreadHasItsOwnSource) {
  auto mine = std::make_shared<FixedSource>(GamePadState{});
  GamePad::SetSource(mine);
  std::shared_ptr<GamePadSource> seenThere = mine;
  auto theirs = std::make_shared<FixedSource>(GamePadState{});
  std::thread other([&] {
    seenThere = GamePad::Source();  // nothing installed on this thread yet
    GamePad::SetSource(theirs);
    GamePad::BeginFrame(7);
    GamePad::SetSource(nullptr);
  });
  other.join();
  EXPECT_EQ(seenThere, nullptr);
  EXPECT_EQ(GamePad::Source(), mine);  // untouched by the other thread
  EXPECT_EQ(theirs->lastFrame, 7);
  EXPECT_EQ(mine->lastFrame, -1);
}

TEST(GamePadState, IsButtonDownNeedsEveryButtonOfTheSet) {
  GamePadState s;
  s.IsConnected = true;
  SetButton(s, Buttons::A, ButtonState::Pressed);
  SetButton(s, Buttons::DPadLeft, ButtonState::Pressed);
  EXPECT_EQ(s.Buttons.A, ButtonState::Pressed);
  EXPECT_EQ(s.DPad.Left, ButtonState::Pressed);
  EXPECT_TRUE(s.IsButtonDown(Buttons::A));
  EXPECT_TRUE(s.IsButtonDown(Buttons::A | Buttons::DPadLeft));
  EXPECT_FALSE(s.IsButtonDown(Buttons::A | Buttons::B));
  EXPECT_TRUE(s.IsButtonUp(Buttons::A | Buttons::B));
  EXPECT_FALSE(s.IsButtonUp(Buttons::A));
}

TEST(GamePadState, TriggersCountAsButtonsAboveTheXInputThreshold) {
  GamePadState s;
  s.Triggers.Left = 0.11f;   // below 30/255 = 0.1176
  s.Triggers.Right = 0.12f;  // above
  EXPECT_TRUE(s.IsButtonUp(Buttons::LeftTrigger));
  EXPECT_TRUE(s.IsButtonDown(Buttons::RightTrigger));
}

TEST(GamePadState, EveryScriptableButtonHasItsOwnField) {
  const Buttons all[] = {Buttons::A,
                         Buttons::B,
                         Buttons::X,
                         Buttons::Y,
                         Buttons::Back,
                         Buttons::Start,
                         Buttons::BigButton,
                         Buttons::LeftShoulder,
                         Buttons::RightShoulder,
                         Buttons::LeftStick,
                         Buttons::RightStick,
                         Buttons::DPadUp,
                         Buttons::DPadDown,
                         Buttons::DPadLeft,
                         Buttons::DPadRight};
  for (Buttons b : all) {
    GamePadState s;
    SetButton(s, b, ButtonState::Pressed);
    EXPECT_EQ(s.DownButtons(), b) << static_cast<unsigned>(b);
  }
}

}  // namespace
}  // namespace gamecam::game
