// `gamecam play --shots-at T1,T2,...` as a child process on the real tour level: screenshots at
// chosen moments (each the frame at or after its time) beside the script's own, with --size,
// --overlay, --avoidance and --compare, and every bad value rejected by name.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <gamecam/render/png_io.h>

#include "demo_test_support.h"
#include "shot_times.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using namespace test;  // tempDir, slurp, runGamecam

// 2 s at 30 Hz on the tour level, walking (so frames differ), with one screenshot of its own.
fs::path writeWalk(const fs::path& dir) {
  const fs::path p = dir / "walk.yaml";
  std::ofstream(p) << "level: " << GAMECAM_SOURCE_DIR << "/assets/levels/tour.obj\n"
                   << "frame_rate: 30\nduration: 2.0\nresolution: [160, 90]\n"
                   << "player: {position: [-23, 0, -22], yaw: 0}\n"
                   << "timeline:\n  - {at: 0.0, left_stick: [0, 1]}\n"
                   << "  - {at: 0.5, screenshot: own}\n";
  return p;
}

TEST(ShotsAt, WritesAScreenshotOnTheFrameAtOrAfterEachTime) {
  const fs::path dir = tempDir("shots_at");
  const fs::path script = writeWalk(dir);
  std::string out;
  ASSERT_EQ(runGamecam("play " + script.string() + " -q --shots-at 0.5,1.01,2 --out " +
                           (dir / "o").string() + " --frames " + (dir / "f").string(),
                       &out),
            0)
      << out;
  // 1.01 s x 30 Hz = 30.3: frame 31; the last frame is 60 (2 s)
  EXPECT_EQ(slurp(dir / "o" / "at_0.500.png"), slurp(dir / "f" / "frame_00015.png"));
  EXPECT_EQ(slurp(dir / "o" / "at_1.010.png"), slurp(dir / "f" / "frame_00031.png"));
  EXPECT_EQ(slurp(dir / "o" / "at_2.000.png"), slurp(dir / "f" / "frame_00060.png"));
  EXPECT_NE(slurp(dir / "o" / "at_1.010.png"), slurp(dir / "f" / "frame_00030.png"));
  EXPECT_EQ(slurp(dir / "o" / "own.png"), slurp(dir / "o" / "at_0.500.png"))
      << "the script's own screenshot is still taken";
}

TEST(ShotsAt, LeaveTheTelemetryAsItIs) {
  const fs::path dir = tempDir("shots_at_telemetry");
  const fs::path script = writeWalk(dir);
  std::string out;
  ASSERT_EQ(
      runGamecam("play " + script.string() + " -q --no-render --out " + (dir / "a").string(), &out),
      0)
      << out;
  ASSERT_EQ(runGamecam("play " + script.string() + " -q --shots-at 1 --out " + (dir / "b").string(),
                       &out),
            0)
      << out;
  EXPECT_EQ(slurp(dir / "a" / "telemetry.csv"), slurp(dir / "b" / "telemetry.csv"));
}

TEST(ShotsAt, FollowSizeOverlayAvoidanceAndCompare) {
  const fs::path dir = tempDir("shots_at_options");
  const fs::path script = writeWalk(dir);
  std::string out;
  ASSERT_EQ(runGamecam("play " + script.string() +
                           " -q --shots-at 1 --size 96x54 --avoidance ray --out " +
                           (dir / "plain").string(),
                       &out),
            0)
      << out;
  ASSERT_EQ(runGamecam("play " + script.string() +
                           " -q --shots-at 1 --size 96x54 --avoidance ray --overlay --out " +
                           (dir / "overlay").string(),
                       &out),
            0)
      << out;
  const render::Image plain = render::readPng((dir / "plain" / "at_1.000.png").string());
  const render::Image overlay = render::readPng((dir / "overlay" / "at_1.000.png").string());
  EXPECT_EQ(plain.width, 96);
  EXPECT_EQ(plain.height, 54);
  EXPECT_NE(plain.rgba, overlay.rgba) << "the overlay draws the HUD and the director's view";
  EXPECT_NE(slurp(dir / "plain" / "summary.json").find("\"avoidance\": \"ray\""),
            std::string::npos);
  ASSERT_EQ(runGamecam("play " + script.string() +
                           " -q --shots-at 1 --size 192x108 --compare none,smart --out " +
                           (dir / "cmp").string(),
                       &out),
            0)
      << out;
  const render::Image split = render::readPng((dir / "cmp" / "at_1.000.png").string());
  EXPECT_EQ(split.width, 192);
  EXPECT_EQ(split.height, 108);
}

TEST(ShotsAt, RejectsEveryBadValueByName) {
  const fs::path dir = tempDir("shots_at_bad");
  const std::string script = writeWalk(dir).string();
  const std::string o = " --out " + (dir / "o").string();
  std::string out;
  EXPECT_EQ(runGamecam("play " + script + o + " --shots-at 1,-0.5", &out), 2);
  EXPECT_NE(out.find("-0.5 s is negative"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + o + " --shots-at 2.5", &out), 2);
  EXPECT_NE(out.find("2.5 s is beyond the script's 2 s"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + o + " --shots-at 1,soon", &out), 2);
  EXPECT_NE(out.find("'soon' is not a number"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + o + " --shots-at 1,,2", &out), 2);
  EXPECT_NE(out.find("an empty value"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + o + " --shots-at nan", &out), 2);
  EXPECT_NE(out.find("'nan' is not a number"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + o + " --shots-at 1.0001,1.0002", &out), 2);
  EXPECT_NE(out.find("both name at_1.000.png"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + o + " --shots-at 1 --no-render", &out), 2);
  EXPECT_NE(out.find("--no-render"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + o + " --compare none,ray --shots-at 9", &out), 2);
  EXPECT_NE(out.find("9 s is beyond"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "o" / "telemetry.csv")) << "nothing is written for a bad value";
}

TEST(TimedShots, AreNamedByTheirTimeAndMayNotTakeAScriptsScreenshotName) {
  EXPECT_EQ(timedShotName(12.35), "at_12.350");
  EXPECT_EQ(timedShotName(0.0), "at_0.000");
  const fs::path dir = tempDir("shots_at_names");
  const fs::path p = dir / "named.yaml";
  std::ofstream(p) << "level: " << GAMECAM_SOURCE_DIR << "/assets/levels/tour.obj\n"
                   << "frame_rate: 60\nduration: 2.0\n"
                   << "timeline:\n  - {at: 0.5, screenshot: at_1.500}\n";
  const Script script = LoadScript(p.string());
  EXPECT_THROW(scheduleShots({1.5}, script), std::invalid_argument);
  const std::vector<TimedShot> shots = scheduleShots({0.0, 1.0 / 60.0 + 1e-4, 2.0}, script);
  ASSERT_EQ(shots.size(), 3u);
  EXPECT_EQ(shots[0].frame, 0);
  EXPECT_EQ(shots[1].frame, 2) << "the frame at or after 0.0168 s";
  EXPECT_EQ(shots[2].frame, 120);
}

}  // namespace
}  // namespace gamecam::game
