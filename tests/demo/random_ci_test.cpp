// The CI set of `gamecam random` (20 generated levels x 2 minutes and random play on the tour's
// level, every strategy), headless: every run finishes with finite figures, and the default
// strategy meets issue 13's goals for unscripted play where it does. CTest label `random`.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "demo_test_support.h"
#include "random_run.h"
#include "summary_fields.h"

namespace gamecam::game {
namespace {

// Judged frames and bad shots of one strategy over a set of runs (pooled, not a mean of
// fractions: a run with few judged frames counts for few).
struct SetFigures {
  long judged = 0, bad = 0;
  int cuts = 0, penetrating = 0, nonFinite = 0;
  double longestBad = 0.0, stuck = 0.0, maxReversals = 0.0;
  double badFraction() const { return judged > 0 ? double(bad) / double(judged) : 0.0; }
  void add(const Summary& s) {
    judged += s.judgedFrames;
    bad += s.badShotFrames;
    cuts += s.cuts;
    penetrating += s.penetratingFrames;
    nonFinite += s.nonFiniteValues;
    longestBad = std::max(longestBad, s.longestBadShot);
    stuck = std::max(stuck, s.stuckTime);
    maxReversals = std::max(maxReversals, s.distanceReversalsPerSecond);
  }
};

TEST(RandomCiSet, TwentyLevelsAndTheTourPlayTwoMinutesUnderEveryStrategy) {
  const std::filesystem::path dir = test::tempDir("random_ci_set");
  RandomRunOptions options = randomCiSet(dir.string());
  options.tourScript = std::string(GAMECAM_SOURCE_DIR) + "/scripts/tour.yaml";
  RandomRunResult r;
  ASSERT_NO_THROW(r = runRandom(options));
  EXPECT_EQ(r.runs.size(), 21u * r.strategies.size());
  // per set ("generated" or "tour") and strategy
  std::map<std::string, std::map<std::string, SetFigures>> sets;
  for (const RandomRunRecord& run : r.runs) {
    EXPECT_EQ(run.summary.frames, 7201) << run.level << " " << run.strategy;
    for (const SummaryField& f : SummaryFields()) {
      EXPECT_TRUE(std::isfinite(f.get(run.summary)))
          << run.level << " " << run.strategy << " " << f.key << " (" << run.script << ")";
    }
    sets[run.levelSeed ? "generated" : "tour"][run.strategy].add(run.summary);
  }
  for (const auto& [set, strategies] : sets) {
    ASSERT_TRUE(strategies.count("smart") && strategies.count("ray")) << set;
    const SetFigures& smart = strategies.at("smart");
    const SetFigures& ray = strategies.at("ray");
    std::printf(
        "%s: smart %.2f %% bad shots (ray %.2f %%), %d cuts (ray %d), %d penetrating "
        "frames (ray %d), longest bad %.2f s, at most %.2f reversals/s\n",
        set.c_str(), 100.0 * smart.badFraction(), 100.0 * ray.badFraction(), smart.cuts, ray.cuts,
        smart.penetrating, ray.penetrating, smart.longestBad, smart.maxReversals);
    // the goals met
    EXPECT_EQ(smart.cuts, 0) << set;
    EXPECT_EQ(smart.nonFinite, 0) << set;
    EXPECT_LT(smart.badFraction(), 0.5 * ray.badFraction()) << set << ": better than ray";
    EXPECT_LT(smart.penetrating, ray.penetrating / 20) << set;
    EXPECT_EQ(smart.penetrating, 0) << set;
    EXPECT_LE(smart.badFraction(), 0.02) << set;  // the goal (issue 13)
  }
  std::filesystem::remove_all(dir);  // ~150 MB of telemetry
}

// The summary of `smart` playing generated level `seed` with its random script (play seed 1),
// in a temporary folder `name` removed afterwards.
Summary playTuningLevel(std::uint64_t seed, const char* name) {
  const std::filesystem::path dir = test::tempDir(name);
  RandomRunOptions options;
  options.levelSeeds = {seed};
  options.strategies = {"smart"};
  options.outDir = dir.string();
  options.quiet = true;
  RandomRunResult r;
  EXPECT_NO_THROW(r = runRandom(options));
  std::filesystem::remove_all(dir);
  if (r.runs.size() != 1u) ADD_FAILURE() << "level " << seed << ": " << r.runs.size() << " runs";
  return r.runs.size() == 1u ? r.runs[0].summary : Summary{};
}

// What a tuning level's run must stay within: its longest bad stretch (s), bad-shot fraction,
// frames inside the player and frames penetrating; never a cut.
struct TuningBounds {
  double longestBad = 2.0;
  double badFraction = 0.06;
  int inside = 1 << 30;
  int penetrating = 0;
};

void expectWithin(const Summary& s, const TuningBounds& b) {
  EXPECT_LT(s.longestBadShot, b.longestBad);
  EXPECT_LT(double(s.badShotFrames) / double(s.judgedFrames), b.badFraction);
  EXPECT_LE(s.insideFrames, b.inside);
  EXPECT_LE(s.penetratingFrames, b.penetrating);
  EXPECT_EQ(s.cuts, 0);
}

// Level 1012 of the tuning set (not the CI set nor the validation set): the player walks into a
// room through its door while the camera, outside, is held against the room's wall by the
// guard, the player behind it. Without the way back along the player's trail the camera stayed
// there 10.4 s (16 % bad shots, 34 penetrating frames); with it the camera follows through the
// door (longest bad stretch 0.83 s, 3.7 %, none penetrating).
TEST(RandomTuningLevel, ACameraHeldBehindAWallGoesBackAlongThePlayersTrail) {
  Summary s;
  ASSERT_NO_FATAL_FAILURE(s = playTuningLevel(1012, "random_trail"));
  expectWithin(s, TuningBounds{});
}

// Level 2095 of the tuning set (2001-2300): at 17 s the isometric camera comes down onto a
// slab the player walks under, and no trail point is reachable from there. It stayed on the slab
// 5.8 s (6.8 % bad shots, 82 penetrating frames) until it went across to a trail point raised to
// its height and down; then, as that retrace ended at 23.3 s, the line of sight's pull-in, kept
// from before the retrace, pulled the camera from 6.8 m into the player in four frames (a cut of
// 5,344 m/s^2, 57 frames inside the player). Now the pull-in shadows the camera anew after a
// retrace: 1.35 % bad shots, longest 0.87 s, no cut, 8 frames inside.
TEST(RandomTuningLevel, ACameraOnARoofGoesDownAndARetraceEndsWithoutADive) {
  Summary s;
  ASSERT_NO_FATAL_FAILURE(s = playTuningLevel(2095, "random_roof"));
  expectWithin(s, TuningBounds{2.0, 0.03, 20, 5});
}

// Level 2059 of the tuning set: at 104.3 s the isometric camera, its line to the player blocked
// 2.4 m from the player, is pulled in from 55 m at up to 168 m/s; near the player the guard's
// plane stopped it from 86 m/s in one frame (a cut of 5,184 m/s^2). Now the guard's sweep
// reaches as far as the camera needs to stop and it slows at 1,500 m/s^2 towards the plane: the
// largest acceleration is the motion limit's 3,000 m/s^2, 1.25 % bad shots.
TEST(RandomTuningLevel, AnIsometricDiveAtAWallSlowsWithoutACut) {
  Summary s;
  ASSERT_NO_FATAL_FAILURE(s = playTuningLevel(2059, "random_dive"));
  expectWithin(s, TuningBounds{2.0, 0.03, 20, 0});
  EXPECT_LT(s.maxAcceleration, 5000.0);
}

}  // namespace
}  // namespace gamecam::game
