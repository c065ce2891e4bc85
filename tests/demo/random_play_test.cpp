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
#include <gamecam/game_camera.h>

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
        if (e.at + *e.forSeconds >= s.duration - 1e-6) {  // cut short by the script's end
        } else if (v.x() != 0 && v.y() != 0) {            // a turn that tilts too: short
          EXPECT_GE(*e.forSeconds, 0.1 - 1e-6);
          EXPECT_LE(*e.forSeconds, 0.6 + 1e-6);
        } else if (v.x() != 0) {  // a turn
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
      for (Buttons b : e.hold) {  // 0.05-0.4 s, cut short at a Y press
        ASSERT_TRUE(e.forSeconds);
        EXPECT_GE(*e.forSeconds, 1.0 / 60 - 1e-6);
        EXPECT_LE(*e.forSeconds, 0.4 + 1e-6);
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

// The script's pad played into a camera as the demo game does (Y cycles the mode): the third-
// person distance and angle the player's zooms and tilts give, frame by frame.
struct CameraDrift {
  double comfortable = 0.0;            ///< of third-person frames within 3-20 m and 5-60 deg
  double lowest = 1e9, highest = 0.0;  ///< m, the distances reached
  int frames = 0;
  int distanceIn = 0;
};

CameraDrift DriftOf(const Script& s) {
  SimulatedPad pad(s);
  GameCamera camera;
  camera.setAvoidance(Avoidance::None);
  CameraDrift d;
  int inside = 0;
  bool yWasDown = false;
  for (std::int64_t f = 0; f < s.frameCount(); ++f) {
    const GamePadState p = pad.StateAt(f);
    const bool yDown = p.IsButtonDown(Buttons::Y);
    if (yDown && !yWasDown) {
      camera.setMode(camera.mode() == CamMode::FirstPerson   ? CamMode::ThirdPerson
                     : camera.mode() == CamMode::ThirdPerson ? CamMode::Isometric
                                                             : CamMode::FirstPerson);
    }
    yWasDown = yDown;
    PadInput in;
    in.rightStick = p.ThumbSticks.Right;
    in.dpadUp = p.DPad.Up == ButtonState::Pressed;
    in.dpadDown = p.DPad.Down == ButtonState::Pressed;
    camera.update(1.0f / float(s.frameRate), {0, 1.2f, 0}, {1, 0, 0}, in);
    if (camera.mode() != CamMode::ThirdPerson) continue;
    ++d.frames;
    const double r = camera.tpcDistance(), a = camera.tpcAngle();
    inside += r >= 3.0 && r <= 20.0 && a >= 5.0 && a <= 60.0;
    d.distanceIn += r >= 3.0 && r <= 20.0;
    d.lowest = std::min(d.lowest, r);
    d.highest = std::max(d.highest, r);
  }
  d.comfortable = d.frames > 0 ? double(inside) / d.frames : 1.0;
  return d;
}

TEST(RandomPlayScript, ZoomsAndTiltsBackToAComfortableShotButNotAlways) {
  int comfortable = 0, frames = 0, distanceIn = 0;
  double lowest = 1e9, highest = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RandomPlayOptions o = Options(seed, false);
    o.mode = CameraMode::ThirdPerson;
    const CameraDrift d = DriftOf(Parse(RandomPlayScript(o)));
    comfortable += static_cast<int>(std::lround(d.comfortable * d.frames));
    distanceIn += d.distanceIn;
    frames += d.frames;
    lowest = std::min(lowest, d.lowest);
    highest = std::max(highest, d.highest);
  }
  ASSERT_GT(frames, 0);
  // mostly where a player likes it (a fair coin left it at a limit most of a long run) ...
  EXPECT_GE(double(comfortable) / frames, 0.7) << distanceIn << " of " << frames << " in 3-20 m";
  // ... but the extremes are played too
  EXPECT_LT(lowest, 2.0);
  EXPECT_GT(highest, 25.0);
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
