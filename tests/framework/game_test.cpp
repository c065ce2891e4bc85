// Tests of the Game loop: call order, frame counts, GameTime values, Exit, the pad per frame.
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/game/game.h>
#include <gamecam/game/gamepad.h>
#include <gamecam/game/script_events.h>
#include <gamecam/game/simulated_pad.h>

#include "test_scripts.h"

namespace gamecam::game {
namespace {

/// Records what the loop does and exits after `frames` frames.
class RecordingGame : public Game {
 public:
  explicit RecordingGame(std::int64_t frames) : frames_(frames) {}
  std::vector<std::string> calls;
  std::vector<GameTime> updates;
  std::vector<GameTime> draws;
  bool exitInInitialize = false;
  bool throwInUpdate = false;

 protected:
  void Initialize() override {
    calls.push_back("Initialize");
    if (exitInInitialize) Exit();
  }
  void LoadContent() override { calls.push_back("LoadContent"); }
  void Update(const GameTime& t) override {
    calls.push_back("Update");
    updates.push_back(t);
    if (throwInUpdate) throw std::runtime_error("boom");
    if (t.Frame + 1 == frames_) Exit();
  }
  void Draw(const GameTime& t) override {
    calls.push_back("Draw");
    draws.push_back(t);
  }
  void UnloadContent() override { calls.push_back("UnloadContent"); }

 private:
  std::int64_t frames_;
};

TEST(Game, CallsTheXnaMethodsInOrder) {
  RecordingGame game(2);
  game.Run();
  const std::vector<std::string> expected = {"Initialize", "LoadContent", "Update",       "Draw",
                                             "Update",     "Draw",        "UnloadContent"};
  EXPECT_EQ(game.calls, expected);
}

TEST(Game, RunsTheScriptsFrameCountForItsDuration) {
  // 2 s at 60 Hz: frames 0..120, t = 0 .. 2.0 inclusive.
  const Script script = testing::ScriptWithTimeline("  []\n", 60, 2.0);
  EXPECT_EQ(script.frameCount(), 121);
  RecordingGame game(script.frameCount());
  game.SetFrameRate(script.frameRate);
  game.Run();
  EXPECT_EQ(game.FramesRun(), 121);
  ASSERT_EQ(game.updates.size(), 121u);
  EXPECT_DOUBLE_EQ(game.updates.back().TotalGameTime, 2.0);
}

TEST(Game, FrameCountCoversADurationThatIsNotAWholeNumberOfSteps) {
  // 1.005 s at 60 Hz: the last frame is the first at or after 1.005 s, frame 61 (t = 1.0167).
  const Script script = testing::ScriptWithTimeline("  - {at: 1.005, press: a}\n", 60, 1.005);
  EXPECT_EQ(script.frameCount(), 62);
}

TEST(Game, GameTimeIsFrameOverRateWithAFixedElapsedStep) {
  RecordingGame game(100);
  game.SetFrameRate(30.0);
  game.Run();
  ASSERT_EQ(game.updates.size(), 100u);
  for (std::int64_t i = 0; i < 100; ++i) {
    const GameTime& t = game.updates[static_cast<std::size_t>(i)];
    EXPECT_EQ(t.Frame, i);
    EXPECT_EQ(t.TotalGameTime, static_cast<double>(i) / 30.0);  // exactly, never accumulated
    EXPECT_EQ(t.ElapsedGameTime, 1.0 / 30.0);
    EXPECT_FALSE(t.IsRunningSlowly);
  }
  EXPECT_DOUBLE_EQ(game.TargetElapsedTime(), 1.0 / 30.0);
  EXPECT_TRUE(game.IsFixedTimeStep());
}

/// Keeps only the last GameTime and exits after `frames` frames.
class LastTimeGame : public Game {
 public:
  explicit LastTimeGame(std::int64_t frames) : frames_(frames) {}
  GameTime last;

 protected:
  void Update(const GameTime& t) override {
    last = t;
    if (t.Frame + 1 == frames_) Exit();
  }

 private:
  std::int64_t frames_;
};

TEST(Game, TotalGameTimeDoesNotDriftOverAMillionFrames) {
  LastTimeGame game(1000001);
  game.Run();
  const GameTime& last = game.last;
  EXPECT_EQ(last.Frame, 1000000);
  EXPECT_EQ(last.TotalGameTime, 1000000.0 / 60.0);
  // Summing the step would have drifted: the loop must not do that.
  double summed = 0.0;
  for (int i = 0; i < 1000000; ++i) summed += 1.0 / 60.0;
  EXPECT_NE(summed, last.TotalGameTime);
}

TEST(Game, DrawGetsTheSameTimeAsThatFramesUpdate) {
  RecordingGame game(5);
  game.Run();
  ASSERT_EQ(game.draws.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(game.draws[i].Frame, game.updates[i].Frame);
    EXPECT_EQ(game.draws[i].TotalGameTime, game.updates[i].TotalGameTime);
  }
}

TEST(Game, ExitInUpdateStillDrawsThatFrameThenStops) {
  RecordingGame game(1);
  game.Run();
  EXPECT_EQ(game.updates.size(), 1u);
  EXPECT_EQ(game.draws.size(), 1u);
  EXPECT_TRUE(game.IsExiting());
}

TEST(Game, ExitBeforeTheLoopRunsNoFrame) {
  RecordingGame game(10);
  game.exitInInitialize = true;
  game.Run();
  EXPECT_EQ(game.FramesRun(), 0);
  const std::vector<std::string> expected = {"Initialize", "LoadContent", "UnloadContent"};
  EXPECT_EQ(game.calls, expected);
}

TEST(Game, AnExceptionInUpdateStillUnloadsContent) {
  RecordingGame game(10);
  game.throwInUpdate = true;
  EXPECT_THROW(game.Run(), std::runtime_error);
  EXPECT_EQ(game.calls.back(), "UnloadContent");
}

TEST(Game, RunsOnlyOnce) {
  RecordingGame game(1);
  game.Run();
  EXPECT_THROW(game.Run(), std::logic_error);
}

TEST(Game, RejectsNonPositiveOrNonFiniteSteps) {
  RecordingGame game(1);
  EXPECT_THROW(game.SetFrameRate(0.0), std::invalid_argument);
  EXPECT_THROW(game.SetFrameRate(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(game.SetTargetElapsedTime(-1.0), std::invalid_argument);
  EXPECT_THROW(game.SetTargetElapsedTime(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  game.SetTargetElapsedTime(0.02);
  EXPECT_DOUBLE_EQ(game.FrameRate(), 50.0);
}

/// A game that reads the pad and the script events the way the demo does.
class PadReadingGame : public Game {
 public:
  PadReadingGame(const Script& script) : events_(script), frames_(script.frameCount()) {}
  std::vector<std::int64_t> aPressedOn;
  std::vector<std::int64_t> screenshotsOn;
  std::vector<float> leftY;

 protected:
  void Update(const GameTime& t) override {
    const GamePadState pad = GamePad::GetState(PlayerIndex::One);
    if (pad.IsButtonDown(Buttons::A)) aPressedOn.push_back(t.Frame);
    leftY.push_back(pad.ThumbSticks.Left.y());
    for (const ScriptEvent& e : events_.dueAt(t.Frame)) {
      if (e.kind == ScriptEvent::Kind::Screenshot) screenshotsOn.push_back(t.Frame);
    }
    if (t.Frame + 1 == frames_) Exit();
  }

 private:
  ScriptEvents events_;
  std::int64_t frames_;
};

TEST(Game, AdvancesTheInstalledSimulatedPadEveryFrame) {
  const Script script = testing::ScriptWithTimeline(
      "  - {at: 0.5, press: a}\n"
      "  - {at: 1.0, left_stick: [0, 1], for: 0.5}\n"
      "  - {at: 2.0, screenshot: end}\n",
      60, 2.0);
  GamePad::SetSource(std::make_shared<SimulatedPad>(script));
  PadReadingGame game(script);
  game.Run();
  GamePad::SetSource(nullptr);
  EXPECT_EQ(game.aPressedOn, std::vector<std::int64_t>{30});
  ASSERT_EQ(game.leftY.size(), 121u);
  EXPECT_EQ(game.leftY[59], 0.0f);
  EXPECT_EQ(game.leftY[60], 1.0f);
  EXPECT_EQ(game.leftY[89], 1.0f);
  EXPECT_EQ(game.leftY[90], 0.0f);
  EXPECT_EQ(game.screenshotsOn, std::vector<std::int64_t>{120});  // at == duration happens
}

}  // namespace
}  // namespace gamecam::game
