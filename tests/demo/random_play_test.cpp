// RandomPlayScript: valid scripts for every seed, deterministic, following the timeline rules,
// X presses only in full rounds, and the restless mix of input it promises.
#include "random_play.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/game_time.h>
#include <gamecam/game/script.h>
#include <gamecam/game/simulated_pad.h>

namespace gamecam::game {
namespace {

RandomPlayOptions Options(std::uint64_t seed, bool xPresses) {
  RandomPlayOptions o;
  o.seed = seed;
  o.duration = 120;
  o.level = "../levels/random_" + std::to_string(seed) + ".obj";
  o.spawnFeet = Eigen::Vector3d(1.25, 0.5, -3.75);
  o.spawnYawDeg = 270;
  o.xPresses = xPresses;
  o.mode = static_cast<CameraMode>(seed % 3);
  return o;
}

Script Parse(const std::string& text) {
  ScriptOptions so;
  so.checkLevelExists = false;
  return ParseScript(text, "/tmp/random_play_test/scripts/seed.yaml", so);
}

std::int64_t FrameOf(const TimelineEvent& e, int rate) { return FirstFrameAtOrAfter(e.at, rate); }

TEST(RandomPlayScript, ParsesForSeeds1To50WithAndWithoutXPresses) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    for (bool x : {false, true}) {
      const RandomPlayOptions o = Options(seed, x);
      Script s;
      ASSERT_NO_THROW(s = Parse(RandomPlayScript(o))) << "seed " << seed << " x " << x;
      EXPECT_EQ(s.level, "/tmp/random_play_test/levels/random_" + std::to_string(seed) + ".obj");
      EXPECT_EQ(s.frameCount(), 7201);
      EXPECT_EQ(s.player.position, Eigen::Vector3f(1.25f, 0.5f, -3.75f));
      EXPECT_FLOAT_EQ(s.player.yawDeg, -90.0f);
      EXPECT_EQ(s.camera.mode, o.mode);
      EXPECT_GT(s.timeline.size(), 100u) << "seed " << seed;
    }
  }
}

TEST(RandomPlayScript, KeepsTheLevelsAxisScaleRateAndResolution) {
  RandomPlayOptions o = Options(3, false);
  o.level = "/usr/share/some \"odd\" level.ifc";
  o.levelUpAxis = UpAxis::Z;
  o.levelScale = 0.01;
  o.frameRate = 30;
  o.duration = 10.5;
  o.resolution = Eigen::Vector2i(640, 360);
  o.avoidance = "ray+sphere";
  const Script s = Parse(RandomPlayScript(o));
  EXPECT_EQ(s.level, o.level);
  EXPECT_EQ(s.levelUpAxis, UpAxis::Z);
  EXPECT_DOUBLE_EQ(s.levelScale, 0.01);
  EXPECT_EQ(s.frameRate, 30);
  EXPECT_DOUBLE_EQ(s.duration, 10.5);
  EXPECT_EQ(s.resolution, Eigen::Vector2i(640, 360));
  EXPECT_EQ(s.camera.avoidance, "ray+sphere");
}

TEST(RandomPlayScript, TheSameOptionsGiveTheSameTextAndOtherSeedsOtherText) {
  EXPECT_EQ(RandomPlayScript(Options(8, true)), RandomPlayScript(Options(8, true)));
  std::set<std::string> texts;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    texts.insert(RandomPlayScript(Options(seed, true)));
  EXPECT_EQ(texts.size(), 20u);
}

TEST(RandomPlayScript, TurningOffXPressesLeavesTheRestOfTheTimelineAsItWas) {
  const Script with = Parse(RandomPlayScript(Options(5, true)));
  const Script without = Parse(RandomPlayScript(Options(5, false)));
  std::vector<double> a, b;
  for (const TimelineEvent& e : with.timeline) {
    const bool x = std::find(e.press.begin(), e.press.end(), Buttons::X) != e.press.end();
    if (!x) a.push_back(e.at);
  }
  for (const TimelineEvent& e : without.timeline) b.push_back(e.at);
  EXPECT_EQ(a, b);
}

TEST(RandomPlayScript, EventsLandOnDistinctFramesPerControlAndPressesFollowAnUpFrame) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Script s = Parse(RandomPlayScript(Options(seed, true)));
    const SimulatedPad pad(s);
    std::map<std::string, std::int64_t> lastFrame;  // per control
    double previous = 0;
    for (const TimelineEvent& e : s.timeline) {
      ASSERT_GE(e.at, previous) << "seed " << seed << " line " << e.line;
      previous = e.at;
      ASSERT_LE(e.at, s.duration);
      const std::int64_t f = FrameOf(e, s.frameRate);
      // Each event lands exactly on the frame its time names (whole microseconds, rounded
      // down), and never sets a control on the frame it was last set.
      EXPECT_NEAR(e.at, s.frameTime(f), 1e-6) << "seed " << seed << " line " << e.line;
      std::vector<std::string> controls;
      if (e.leftStick) controls.push_back("left_stick");
      if (e.rightStick) controls.push_back("right_stick");
      for (Buttons b : e.press) controls.push_back(std::string(ScriptButtonName(b)));
      for (Buttons b : e.hold) controls.push_back(std::string(ScriptButtonName(b)));
      for (const std::string& c : controls) {
        const auto it = lastFrame.find(c);
        EXPECT_TRUE(it == lastFrame.end() || it->second < f) << "seed " << seed << " " << c;
        lastFrame[c] = f;
      }
      if (e.forSeconds) {
        EXPECT_GT(*e.forSeconds, 0.0);
        EXPECT_GT(FirstFrameAtOrAfter(e.at + *e.forSeconds, s.frameRate), f);
      }
      for (Buttons b : e.press) {
        EXPECT_TRUE(pad.StateAt(f - 1).IsButtonUp(b)) << "seed " << seed << " line " << e.line;
        EXPECT_TRUE(pad.StateAt(f).IsButtonDown(b));
        EXPECT_TRUE(pad.StateAt(f + 1).IsButtonUp(b));
      }
      for (const auto& stick : {e.leftStick, e.rightStick}) {
        if (stick) {
          EXPECT_LE(stick->cwiseAbs().maxCoeff(), 1.0f);
        }
      }
    }
  }
}

/// The frames of every press of `button`.
std::vector<std::int64_t> Presses(const Script& s, Buttons button) {
  std::vector<std::int64_t> frames;
  for (const TimelineEvent& e : s.timeline) {
    if (std::find(e.press.begin(), e.press.end(), button) != e.press.end()) {
      frames.push_back(FrameOf(e, s.frameRate));
    }
  }
  return frames;
}

TEST(RandomPlayScript, XPressesComeOnlyInFullRoundsThatReturnToTheStrategy) {
  const std::size_t round = std::size(kAvoidanceNames);
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Script s = Parse(RandomPlayScript(Options(seed, true)));
    const std::vector<std::int64_t> x = Presses(s, Buttons::X);
    ASSERT_FALSE(x.empty()) << "seed " << seed;
    ASSERT_EQ(x.size() % round, 0u) << "seed " << seed;
    std::string strategy = "smart";
    for (std::size_t i = 0; i < x.size(); i += round) {
      for (std::size_t k = 1; k < round; ++k) {
        EXPECT_EQ(x[i + k], x[i] + 2 * static_cast<std::int64_t>(k)) << "alternate frames";
      }
      if (i + round < x.size()) {
        EXPECT_GT(x[i + round], x[i + round - 1] + 60) << "rounds apart";
      }
      for (std::size_t k = 0; k < round; ++k) strategy = std::string(NextAvoidance(strategy));
      EXPECT_EQ(strategy, "smart") << "seed " << seed;
    }
    EXPECT_TRUE(Presses(Parse(RandomPlayScript(Options(seed, false))), Buttons::X).empty());
  }
}

TEST(RandomPlayScript, PlaysLikeARestlessPlayer) {
  int still = 0, forward = 0, backward = 0, strafe = 0, turnLeft = 0, turnRight = 0, tiltUp = 0,
      tiltDown = 0, zoomIn = 0, zoomOut = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Script s = Parse(RandomPlayScript(Options(seed, false)));
    std::vector<double> walks;
    for (const TimelineEvent& e : s.timeline) {
      if (e.leftStick) {
        const Eigen::Vector2f v = *e.leftStick;
        still += v.norm() == 0;
        forward += v.y() >= 0.5f;
        backward += v.y() <= -0.5f;
        strafe += std::abs(v.x()) >= 0.5f && std::abs(v.y()) < 0.2f;
        walks.push_back(e.at);
      }
      if (e.rightStick) {
        ASSERT_TRUE(e.forSeconds);
        const Eigen::Vector2f v = *e.rightStick;
        if (v.x() != 0) {  // a turn
          EXPECT_GE(*e.forSeconds, 0.2 - 1e-6);
          EXPECT_LE(*e.forSeconds, 2.0 + 1e-6);
        } else {  // a short tilt
          EXPECT_LE(*e.forSeconds, 0.6 + 1e-6);
        }
        turnLeft += v.x() < 0;
        turnRight += v.x() > 0;
        tiltUp += v.y() > 0;
        tiltDown += v.y() < 0;
      }
      for (Buttons b : e.hold) {
        ASSERT_TRUE(e.forSeconds);
        EXPECT_GE(*e.forSeconds, 0.1 - 1e-6);
        EXPECT_LE(*e.forSeconds, 1.0 + 1e-6);
        zoomIn += b == Buttons::DPadUp;
        zoomOut += b == Buttons::DPadDown;
      }
    }
    for (std::size_t i = 1; i < walks.size(); ++i) {  // a new walk every 0.3-3 s
      EXPECT_GE(walks[i] - walks[i - 1], 0.3 - 1e-6);
      EXPECT_LE(walks[i] - walks[i - 1], 3.0 + 1e-6);
    }
    const std::vector<std::int64_t> y = Presses(s, Buttons::Y);
    ASSERT_GE(y.size(), 5u) << "seed " << seed;
    for (std::size_t i = 1; i < y.size(); ++i) {
      EXPECT_GE(y[i] - y[i - 1], 4 * 60);
      EXPECT_LE(y[i] - y[i - 1], 20 * 60);
    }
    EXPECT_GE(Presses(s, Buttons::A).size(), 10u) << "seed " << seed;
  }
  for (int n :
       {still, forward, backward, strafe, turnLeft, turnRight, tiltUp, tiltDown, zoomIn, zoomOut}) {
    EXPECT_GE(n, 20);
  }
}

TEST(RandomPlayScript, NamesTheOptionThatIsOutOfRange) {
  auto error = [](RandomPlayOptions o) {
    try {
      RandomPlayScript(o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  RandomPlayOptions o = Options(1, false);
  o.duration = 0;
  EXPECT_NE(error(o).find("duration"), std::string::npos);
  o = Options(1, false);
  o.level = "";
  EXPECT_NE(error(o).find("level"), std::string::npos);
  o = Options(1, false);
  o.avoidance = "teleport";
  EXPECT_NE(error(o).find("avoidance"), std::string::npos);
  o = Options(1, false);
  o.frameRate = 0;
  EXPECT_NE(error(o).find("frameRate"), std::string::npos);
  o = Options(1, false);
  o.spawnFeet.x() = NAN;
  EXPECT_NE(error(o).find("spawnFeet"), std::string::npos);
}

}  // namespace
}  // namespace gamecam::game
