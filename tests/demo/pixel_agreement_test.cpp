// The sampled shot judgement against real rendered pixels: every situation script and the tour,
// under none, ray and smart, every 0.1 s, played on the real levels with real Bullet worlds and
// counted by the renderer on a real Mesa context at 320 x 180 (render::PlayerCoverage). Compared
// are the judged frames with the camera outside the player (frames marked "inside" show no
// player). The measured distribution and where the two part (README, "The pixel check"):
//
// - ordinary shots (the camera outside the level, the player at most half the picture high):
//   the 17 samples follow the pixels closely, and the verdict "seen >= 0.5" is the same
//   whenever the pixels themselves are not within 0.1 of the threshold;
// - a camera pushed into level geometry sees through what the near plane cuts away, while every
//   sample's segment starts inside the solid: sampled 0, the picture shows the player whole
//   (the shot is bad, but "unseen" is the wrong reason);
// - a camera close to the player (in f_angle_floor's low angle it looks up at the player from
//   0.2 m above the floor): pixels weigh the near parts of the body by their picture area, the
//   samples weigh every part alike; the shot is then "close", a bad shot either way.
//
// GAMECAM_PIXEL_AGREEMENT_DUMP=FILE writes every compared sample as CSV, and
// GAMECAM_PIXEL_AGREEMENT_MASKS=DIR the pixel count's picture of every sample where the two
// fractions differ by more than 0.15 (DIR/<script>@<strategy>_<time>.png), to look at.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/game/gamepad.h>
#include <gamecam/game/script.h>
#include <gamecam/render/png_io.h>

#include "demo_game.h"
#include "frame_output.h"
#include "play_options.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

constexpr double kEvery = 0.1;  ///< s between compared frames
constexpr float kBand = 0.1f;   ///< pixel fractions within this of 0.5 decide no verdict

/// A DemoGame stepped from outside (as compare_play.cpp's lockstep games are).
class SteppedGame : public DemoGame {
 public:
  using DemoGame::DemoGame;
  void start() {
    Initialize();
    LoadContent();
  }
  void step(const GameTime& time) { Update(time); }
};

/// One compared moment.
struct Sample {
  std::string script, strategy, mode;
  double time = 0.0;
  float sampled = 0.0f;     ///< seen_fraction, 17 samples
  float pixel = 0.0f;       ///< pixel fraction at 320 x 180
  float pixelHigh = -1.0f;  ///< at 1280 x 720 (partly seen, the tour under ray and smart), else < 0
  unsigned faults = 0;      ///< ShotFault bits
  float penetration = 0.0f;   ///< m, the near-plane sphere's depth into the level
  float screenHeight = 0.0f;  ///< picture heights
  float distance = 0.0f;      ///< m, camera to the focus point
  float diff() const { return std::abs(sampled - pixel); }
  bool ordinary() const { return penetration <= 0.0f && screenHeight <= 0.5f; }
};

std::vector<std::string> scripts() {
  std::vector<std::string> out;
  for (const auto& e :
       fs::directory_iterator(fs::path(GAMECAM_SOURCE_DIR) / "scripts/situations")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  out.push_back(std::string(GAMECAM_SOURCE_DIR) + "/scripts/tour.yaml");
  return out;
}

void writeMask(FrameOutput& output, const FrameState& state, const Sample& s) {
  const char* dir = std::getenv("GAMECAM_PIXEL_AGREEMENT_MASKS");
  if (!dir) return;
  render::Image mask;
  output.playerCoverage(state, &mask);
  char name[160];
  std::snprintf(name, sizeof(name), "%s@%s_%.3f.png", s.script.c_str(), s.strategy.c_str(), s.time);
  fs::create_directories(dir);
  render::writePng((fs::path(dir) / name).string(), mask);
}

/// Plays `path` under `strategy` at 320 x 180 and counts the player's pixels every kEvery s on
/// the compared frames; with `high` also at 1280 x 720 (the same camera: same aspect ratio).
std::vector<Sample> samplesOf(const std::string& path, const std::string& strategy, bool high) {
  const Script script = LoadScript(path);
  PlayOptions o;
  o.script = path;
  o.avoidance = strategy;
  o.size = Eigen::Vector2i(320, 180);
  o.quiet = true;
  SteppedGame game(script, o);
  game.start();
  std::unique_ptr<FrameOutput> big;
  if (high) {
    FrameOutputOptions fo;
    fo.width = 1280;
    fo.height = 720;
    big = std::make_unique<FrameOutput>(game.scene(), fo);
  }
  const std::int64_t stride = std::max<std::int64_t>(1, std::llround(kEvery * script.frameRate));
  std::vector<Sample> out;
  GameTime time;
  time.ElapsedGameTime = game.TargetElapsedTime();
  for (std::int64_t frame = 0; !game.IsExiting(); ++frame) {
    time.Frame = frame;
    time.TotalGameTime = FrameTime(frame, script.frameRate);
    GamePad::BeginFrame(frame);
    game.step(time);
    if (frame % stride != 0) continue;
    const TelemetryRow& row = game.telemetry().back();
    if (row.mode == "first_person" || (row.shotFaults & kShotInside)) continue;
    const FrameState state = game.frameState();
    Sample s;
    s.script = fs::path(path).stem().string();
    s.strategy = strategy;
    s.mode = row.mode;
    s.time = row.time;
    s.sampled = row.seenFraction;
    s.pixel = float(game.output()->playerCoverage(state).fraction());
    if (big && s.pixel > 0.0f && s.pixel < 1.0f) {  // the partly seen, which the test compares
      s.pixelHigh = float(big->playerCoverage(state).fraction());
    }
    s.faults = row.shotFaults;
    s.penetration = row.penetration;
    s.screenHeight = row.screenHeight;
    s.distance = (row.camera - row.focus).norm();
    if (s.diff() > 0.15f) writeMask(*game.output(), state, s);
    out.push_back(s);
  }
  return out;
}

double percentile(std::vector<float> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5));
  return v[k];
}

double mean(const std::vector<float>& v) {
  double sum = 0.0;
  for (float x : v) sum += x;
  return v.empty() ? 0.0 : sum / double(v.size());
}

/// |sampled - pixel| of the samples `keep` selects.
std::vector<float> diffs(const std::vector<Sample>& all,
                         const std::function<bool(const Sample&)>& keep) {
  std::vector<float> d;
  for (const Sample& s : all) {
    if (keep(s)) d.push_back(s.diff());
  }
  return d;
}

/// Of the samples `keep` selects whose pixel fraction lies outside 0.5 +- kBand, those where
/// "seen >= 0.5" is the same for both fractions; and how many were decided.
std::pair<double, int> agreement(const std::vector<Sample>& all,
                                 const std::function<bool(const Sample&)>& keep) {
  int decided = 0, agree = 0;
  for (const Sample& s : all) {
    if (!keep(s) || std::abs(s.pixel - 0.5f) <= kBand) continue;
    ++decided;
    agree += (s.sampled >= 0.5f) == (s.pixel >= 0.5f);
  }
  return {decided ? double(agree) / decided : 1.0, decided};
}

void printDistribution(const char* label, const std::vector<float>& d,
                       const char* what = "|sampled - pixel|") {
  std::printf(
      "%-34s %5zu samples: %s mean %.4f, p50 %.4f, p90 %.4f, p95 %.4f, p99 %.4f, "
      "max %.4f\n",
      label, d.size(), what, mean(d), percentile(d, 0.5), percentile(d, 0.9), percentile(d, 0.95),
      percentile(d, 0.99), percentile(d, 1.0));
}

void printWorst(const std::vector<Sample>& all, std::size_t n) {
  std::vector<Sample> worst = all;
  std::stable_sort(worst.begin(), worst.end(),
                   [](const Sample& a, const Sample& b) { return a.diff() > b.diff(); });
  worst.resize(std::min(worst.size(), n));
  for (const Sample& s : worst) {
    std::printf(
        "  %-20s %-6s t %7.3f s %-13s sampled %.3f pixel %.3f (%s, height %.2f, "
        "penetration %.2f m)\n",
        s.script.c_str(), s.strategy.c_str(), s.time, s.mode.c_str(), s.sampled, s.pixel,
        shotFaultName(s.faults), s.screenHeight, s.penetration);
  }
}

void dump(const std::vector<Sample>& all) {
  const char* path = std::getenv("GAMECAM_PIXEL_AGREEMENT_DUMP");
  if (!path) return;
  std::ofstream f(path);
  f << "script,strategy,time,mode,seen_fraction,pixel_seen_fraction,pixel_seen_fraction_720p,"
       "shot_fault,penetration,screen_height,distance\n";
  for (const Sample& s : all) {
    char line[256];
    std::snprintf(line, sizeof(line), "%s,%s,%.4f,%s,%.4f,%.4f,%.4f,%s,%.4f,%.4f,%.3f\n",
                  s.script.c_str(), s.strategy.c_str(), s.time, s.mode.c_str(), s.sampled, s.pixel,
                  s.pixelHigh, shotFaultName(s.faults), s.penetration, s.screenHeight, s.distance);
    f << line;
  }
}

/// Every situation and the tour under none, ray and smart, counted at 320 x 180 (and, with
/// `high`, the tour under ray and smart at 1280 x 720 too: only those).
std::vector<Sample> allSamples(bool high) {
  std::vector<Sample> all;
  for (const std::string& path : scripts()) {
    const bool tour = fs::path(path).stem() == "tour";
    if (high && !tour) continue;
    for (const char* strategy : {"none", "ray", "smart"}) {
      if (high && std::string(strategy) == "none") continue;
      const std::vector<Sample> s = samplesOf(path, strategy, high);
      all.insert(all.end(), s.begin(), s.end());
    }
  }
  return all;
}

// One test, so the 27 playthroughs run once (ctest starts each test in its own process).
TEST(PixelAgreement, TheSampledSeenFractionFollowsTheRenderedPixels) {
  const std::vector<Sample> all = allSamples(false);
  dump(all);
  printDistribution("all compared", diffs(all, [](const Sample&) { return true; }));
  printDistribution("camera in the level",
                    diffs(all, [](const Sample& s) { return s.penetration > 0.0f; }));
  printDistribution("player over half the picture high", diffs(all, [](const Sample& s) {
                      return s.penetration <= 0.0f && s.screenHeight > 0.5f;
                    }));
  printWorst(all, 12);

  // Ordinary shots: the camera outside the level, the player at most half the picture high.
  const auto ordinary = [](const Sample& s) { return s.ordinary(); };
  const std::vector<float> d = diffs(all, ordinary);
  const std::vector<float> partly =
      diffs(all, [](const Sample& s) { return s.ordinary() && s.pixel > 0.0f && s.pixel < 1.0f; });
  printDistribution("ordinary", d);
  printDistribution("ordinary, partly seen", partly);
  ASSERT_GT(d.size(), 2500u);
  ASSERT_GT(partly.size(), 80u) << "too few partly hidden players to judge the samples by";
  EXPECT_LE(mean(d), 0.004);
  EXPECT_LE(percentile(d, 0.99), 0.1);
  // the three columns of samples move in steps of 5/17 = 0.294 across a vertical edge: a
  // column's step at most
  EXPECT_LE(percentile(d, 1.0), 5.0 / 17.0 + 0.01);
  EXPECT_LE(mean(partly), 0.07) << "the partly hidden player, where the samples are put to work";
  const auto [agreeOrdinary, decidedOrdinary] = agreement(all, ordinary);
  std::printf(
      "ordinary shots: verdict seen >= 0.5 agrees on %.2f %% of %d samples with the "
      "pixel fraction outside 0.4 .. 0.6\n",
      100.0 * agreeOrdinary, decidedOrdinary);
  EXPECT_GE(agreeOrdinary, 0.995);

  // Every compared frame, the camera in the level and close to the player included.
  const std::vector<float> every = diffs(all, [](const Sample&) { return true; });
  EXPECT_LE(mean(every), 0.025);
  EXPECT_LE(percentile(every, 0.95), 0.13);
  const auto [agree, decided] = agreement(all, [](const Sample&) { return true; });
  std::printf(
      "all compared: verdict seen >= 0.5 agrees on %.2f %% of %d samples with the "
      "pixel fraction outside 0.4 .. 0.6\n",
      100.0 * agree, decided);
  EXPECT_GE(agree, 0.985);

  // Where they part, the shot is bad anyway: no good shot shows less than 2/5 of the player.
  for (const Sample& s : all) {
    if (s.pixel < 0.5f - kBand) {
      EXPECT_NE(s.faults, unsigned(kShotGood))
          << s.script << " under " << s.strategy << " at " << s.time << " s: pixels " << s.pixel
          << ", samples " << s.sampled;
    }
  }
}

// Counted at 320 x 180 and at 1280 x 720 (the tour under ray and smart, partly seen players):
// the fraction is the same up to the pixels along the player's outline.
TEST(PixelAgreement, ThePixelFractionHardlyDependsOnTheResolution) {
  std::vector<float> d, small;
  for (const Sample& s : allSamples(true)) {
    if (s.pixelHigh >= 0.0f && s.pixel > 0.0f && s.pixel < 1.0f) {
      (s.screenHeight >= 0.1f ? d : small).push_back(std::abs(s.pixel - s.pixelHigh));
    }
  }
  printDistribution("player >= 0.1 picture heights", d, "|pixel 180p - pixel 720p|");
  printDistribution("player < 0.1 picture heights", small, "|pixel 180p - pixel 720p|");
  ASSERT_GT(d.size(), 100u);
  EXPECT_LE(mean(d), 0.002);
  EXPECT_LE(percentile(d, 1.0), 0.03);
  // a player 5 pixels high (the isometric camera 60 m away) is counted to a pixel's worth
  EXPECT_LE(percentile(small, 1.0), 0.2);
}

}  // namespace
}  // namespace gamecam::game
