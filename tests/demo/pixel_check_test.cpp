// `gamecam play --pixel-check`: the telemetry's pixel_seen_fraction column and summary.json's
// pixel_check, only when asked for (the default telemetry stays byte for byte what it was), on
// the real tour level as a child process; and the comparison itself on worked rows.
#include "pixel_check.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "demo_test_support.h"
#include "shot_quality.h"
#include "telemetry.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using namespace test;  // tempDir, slurp, runGamecam

TelemetryRow judged(double time, float sampled, float pixel, unsigned faults = kShotGood) {
  TelemetryRow r;
  r.time = time;
  r.mode = "third_person";
  r.seenFraction = sampled;
  r.pixelSeenFraction = pixel;
  r.shotFaults = faults;
  r.badShot = faults != kShotGood;
  return r;
}

TEST(PixelCheck, ComparesTheJudgedFramesWithTheCameraOutsideThePlayer) {
  std::vector<TelemetryRow> rows = {judged(0.0, 1.0f, 1.0f), judged(0.1, 0.7f, 0.4f),
                                    judged(0.2, 0.3f, 0.4f, kShotUnseen),
                                    judged(0.3, 1.0f, 0.0f, kShotInside),  // left out
                                    judged(0.4, 0.6f, -1.0f)};             // not measured
  TelemetryRow fp = judged(0.5, 0.0f, 1.0f);
  fp.mode = "first_person";  // not judged
  rows.push_back(fp);
  const PixelCheck c = comparePixelCheck(rows);
  EXPECT_EQ(c.frames, 3);
  EXPECT_NEAR(c.meanAbsDiff, (0.0 + 0.3 + 0.1) / 3, 1e-6);
  EXPECT_NEAR(c.maxAbsDiff, 0.3, 1e-6);
  EXPECT_DOUBLE_EQ(c.maxAbsDiffTime, 0.1);
  EXPECT_NEAR(c.verdictAgreement, 2.0 / 3.0, 1e-9) << "0.7 against 0.4 disagrees";
  EXPECT_EQ(pixelCheckJson(c).dump(),
            "{\"frames\":3,\"mean_abs_diff\":0.1333,\"max_abs_diff\":0.3,"
            "\"max_abs_diff_time_s\":0.1,\"verdict_agreement\":0.6667}");
  EXPECT_DOUBLE_EQ(comparePixelCheck({}).verdictAgreement, 1.0) << "nothing compared";
}

TEST(PixelCheck, TheDefaultTelemetryHasNoPixelColumn) {
  TelemetryRow r = judged(0.0, 1.0f, 0.5f);
  r.avoidance = "smart";
  EXPECT_EQ(telemetryHeader().find("pixel"), std::string::npos);
  EXPECT_EQ(telemetryLine(r) + ",0.5000", telemetryLine(r, true));
  EXPECT_EQ(telemetryHeader() + ",pixel_seen_fraction", telemetryHeader(true));
}

// 3 s at 30 Hz on the tour level: walking through the colonnade (its pillars hide the player
// now and then) in third person, then isometric.
fs::path writeColonnade(const fs::path& dir) {
  const fs::path p = dir / "colonnade.yaml";
  std::ofstream(p) << "level: " << GAMECAM_SOURCE_DIR << "/assets/levels/tour.obj\n"
                   << "frame_rate: 30\nduration: 3.0\nresolution: [160, 90]\n"
                   << "player: {position: [-23, 0, -22], yaw: 0}\n"
                   << "camera: {avoidance: none}\n"
                   << "timeline:\n  - {at: 0.0, left_stick: [0, 1]}\n"
                   << "  - {at: 2.0, mode: isometric}\n";
  return p;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(PixelCheckCli, AddsTheColumnAndTheSummaryOnlyWhenAsked) {
  const fs::path dir = tempDir("pixel_check_cli");
  const fs::path script = writeColonnade(dir);
  std::string out;
  ASSERT_EQ(
      runGamecam("play " + script.string() + " -q --no-render --out " + (dir / "a").string(), &out),
      0)
      << out;
  ASSERT_EQ(runGamecam("play " + script.string() + " -q --out " + (dir / "b").string(), &out), 0)
      << out;
  ASSERT_EQ(
      runGamecam("play " + script.string() + " -q --pixel-check --out " + (dir / "c").string(),
                 &out),
      0)
      << out;
  const std::string plain = slurp(dir / "a" / "telemetry.csv");
  EXPECT_EQ(plain, slurp(dir / "b" / "telemetry.csv")) << "rendering changes no telemetry";
  EXPECT_EQ(slurp(dir / "b" / "summary.json").find("\"pixel_check\""), std::string::npos);

  const std::vector<std::string> a = lines(plain), c = lines(slurp(dir / "c" / "telemetry.csv"));
  ASSERT_EQ(a.size(), 92u);  // header + 91 frames
  ASSERT_EQ(c.size(), a.size());
  EXPECT_EQ(c[0], a[0] + ",pixel_seen_fraction");
  for (std::size_t i = 1; i < a.size(); ++i) {
    ASSERT_EQ(c[i].substr(0, a[i].size() + 1), a[i] + ",") << "row " << i;
    const double pixel = std::stod(c[i].substr(a[i].size() + 1));
    EXPECT_GE(pixel, 0.0) << "row " << i;
    EXPECT_LE(pixel, 1.0) << "row " << i;
  }
  const std::string summary = slurp(dir / "c" / "summary.json");
  const render::Json check = render::parseJson(summary, "summary.json")["pixel_check"];
  EXPECT_EQ(check["frames"], 91) << summary;
  EXPECT_EQ(check.size(), 5u) << summary;
  const auto hash = [](const std::string& s) { return s.substr(s.find("\"state_hash\"")); };
  EXPECT_EQ(hash(summary), hash(slurp(dir / "a" / "summary.json")))
      << "the state hash covers the simulation alone";
}

TEST(PixelCheckCli, NeedsRenderingAndOneStrategy) {
  const fs::path dir = tempDir("pixel_check_bad");
  const std::string script = writeColonnade(dir).string();
  std::string out;
  EXPECT_EQ(runGamecam("play " + script + " --pixel-check --no-render", &out), 2);
  EXPECT_NE(out.find("--pixel-check"), std::string::npos) << out;
  EXPECT_NE(out.find("drop --no-render"), std::string::npos) << out;
  EXPECT_EQ(runGamecam("play " + script + " --pixel-check --compare none,ray", &out), 2);
  EXPECT_NE(out.find("once per strategy"), std::string::npos) << out;
}

}  // namespace
}  // namespace gamecam::game
