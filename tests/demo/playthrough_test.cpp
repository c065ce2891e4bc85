// Playthroughs of real scripts on real levels, headless (--no-render): the
// pad's Y/X cycling, determinism, and the gamecam CLI's errors and exit codes.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <gamecam/game/script.h>

#include "demo_game.h"
#include "demo_test_support.h"
#include "play_options.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using namespace test;  // tempDir, slurp, run, runGamecam

// A script on the tour level that presses Y three times and X twice.
fs::path writeCyclingScript(const fs::path& dir) {
  const fs::path p = dir / "cycling.yaml";
  std::ofstream(p) << "level: " << GAMECAM_SOURCE_DIR << "/assets/levels/tour.obj\n"
                   << "frame_rate: 30\nduration: 4.0\n"
                   << "camera: {mode: third_person, avoidance: none}\n"
                   << "timeline:\n"
                   << "  - {at: 0.5, press: y}\n  - {at: 1.0, press: y}\n"
                   << "  - {at: 1.5, press: y}\n  - {at: 2.0, press: x}\n"
                   << "  - {at: 2.5, press: x}\n  - {at: 3.0, mode: isometric}\n"
                   << "  - {at: 3.5, avoidance: sphere}\n";
  return p;
}

TEST(DemoGame, YCyclesTheModesAndXTheAvoidanceInTheDocumentedOrder) {
  const fs::path dir = tempDir("cycling");
  const Script script = LoadScript(writeCyclingScript(dir).string());
  PlayOptions o;
  o.render = false;
  DemoGame game(script, o);
  game.Run();
  const auto& rows = game.telemetry();
  auto at = [&](double t) { return rows[static_cast<size_t>(t * 30 + 0.5)]; };
  EXPECT_EQ(at(0.4).mode, "third_person");
  EXPECT_EQ(at(0.6).mode, "isometric");     // third -> isometric
  EXPECT_EQ(at(1.1).mode, "first_person");  // isometric -> first
  EXPECT_EQ(at(1.6).mode, "third_person");  // first -> third
  EXPECT_EQ(at(1.9).avoidance, "none");
  EXPECT_EQ(at(2.1).avoidance, "ray");     // none -> ray
  EXPECT_EQ(at(2.6).avoidance, "sphere");  // ray -> sphere
  EXPECT_EQ(at(3.1).mode, "isometric");    // the script's own mode event
  EXPECT_EQ(at(3.6).avoidance, "sphere");
  EXPECT_EQ(rows.size(), 121u);
}

TEST(DemoGame, TheSameScriptTwiceGivesByteIdenticalTelemetry) {
  const fs::path dir = tempDir("twice");
  const fs::path script = writeCyclingScript(dir);
  PlayOptions o;
  o.script = script.string();
  o.render = false;
  o.quiet = true;
  o.outDir = (dir / "a").string();
  const PlayResult a = play(o);
  o.outDir = (dir / "b").string();
  const PlayResult b = play(o);
  const std::string ta = slurp(a.telemetryPath), tb = slurp(b.telemetryPath);
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, tb);
  EXPECT_EQ(a.summary.stateHash, b.summary.stateHash);
  EXPECT_TRUE(fs::exists(a.summaryPath));
}

TEST(GamecamCli, ABadScriptExitsWith2NamingFileLineAndColumn) {
  const fs::path dir = tempDir("cli_bad");
  const fs::path p = dir / "bad.yaml";
  std::ofstream(p) << "level: nowhere.obj\nduration: 1\ntimeline: []\n";
  std::string out;
  EXPECT_EQ(runGamecam("play " + p.string() + " --no-render", &out), 2);
  EXPECT_NE(out.find("bad.yaml:1:"), std::string::npos) << out;
  EXPECT_NE(out.find("nowhere.obj"), std::string::npos) << out;
}

TEST(GamecamCli, NoRenderWritesTelemetryAndSummaryIntoOut) {
  const fs::path dir = tempDir("cli_ok");
  const fs::path script = writeCyclingScript(dir);
  std::string out;
  ASSERT_EQ(
      runGamecam("play " + script.string() + " --no-render --out " + (dir / "o").string(), &out), 0)
      << out;
  EXPECT_TRUE(fs::exists(dir / "o" / "telemetry.csv"));
  EXPECT_TRUE(fs::exists(dir / "o" / "summary.json"));
  EXPECT_NE(slurp(dir / "o" / "summary.json").find("\"backend\": \"none\""), std::string::npos);
}

TEST(GamecamCli, RejectsAnUnknownAvoidanceAndABadSize) {
  const fs::path dir = tempDir("cli_opts");
  const fs::path script = writeCyclingScript(dir);
  std::string out;
  EXPECT_EQ(runGamecam("play " + script.string() + " --no-render --avoidance teleport", &out), 2);
  EXPECT_NE(out.find("teleport"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script.string() + " --size 12x", &out), 2);
  EXPECT_NE(out.find("WxH"), std::string::npos) << out;
}

TEST(GamecamCli, EveryUsageErrorExitsWithTwoAndSaysWhatIsWrong) {
  // CLI11's own codes (105 validation, 106 conversion, 109 extras) would break the contract.
  std::string out;
  EXPECT_EQ(runGamecam("play x.yaml --bogus", &out), 2);
  EXPECT_NE(out.find("--bogus"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play", &out), 2);
  EXPECT_NE(out.find("script is required"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("bench --bogus", &out), 2);
  EXPECT_NE(out.find("--bogus"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("golden check x.yaml --avoidance teleport", &out), 2);
  EXPECT_NE(out.find("teleport"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("golden", &out), 2);
  EXPECT_EQ(runGamecam("golden check --help", &out), 0);
  EXPECT_NE(out.find("--avoidance"), std::string::npos) << out;
}

TEST(GamecamCli, HelpDocumentsEveryPlayOption) {
  std::string out;
  EXPECT_EQ(runGamecam("play --help", &out), 0);
  for (const char* opt : {"--out", "--backend", "--size", "--no-render", "--video", "--frames",
                          "--overlay", "--avoidance", "--quiet", "--shots-at", "--pixel-check"}) {
    EXPECT_NE(out.find(opt), std::string::npos) << opt;
  }
}

}  // namespace
}  // namespace gamecam::game

namespace gamecam::game {
namespace {

// Screenshots land on the frame of their event: each PNG equals the frame of the
// same run's PNG sequence at index round(at * frame_rate).
TEST(Screenshots, LandOnTheFramesOfTheirEvents) {
  const fs::path dir = tempDir("shots");
  const fs::path p = dir / "shots.yaml";
  std::ofstream(p) << "level: " << GAMECAM_SOURCE_DIR << "/assets/levels/tour.obj\n"
                   << "frame_rate: 30\nduration: 2.0\nresolution: [160, 96]\n"
                   << "timeline:\n  - {at: 0.0, left_stick: [0, 1]}\n"
                   << "  - {at: 0.5, screenshot: half}\n  - {at: 1.5, screenshot: late}\n";
  PlayOptions o;
  o.script = p.string();
  o.outDir = (dir / "out").string();
  o.framesDir = (dir / "frames").string();
  o.quiet = true;
  const PlayResult r = play(o);
  ASSERT_EQ(r.screenshots.size(), 2u);
  const std::string half = slurp(dir / "out" / "half.png");
  const std::string late = slurp(dir / "out" / "late.png");
  EXPECT_EQ(half, slurp(dir / "frames" / "frame_00015.png"));
  EXPECT_EQ(late, slurp(dir / "frames" / "frame_00045.png"));
  EXPECT_NE(half, slurp(dir / "frames" / "frame_00014.png"));  // the player walks: frames differ
  EXPECT_NE(half, late);
}

}  // namespace
}  // namespace gamecam::game
