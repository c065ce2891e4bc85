// runRandom and `gamecam random`: the files it writes, finite figures, results independent of
// --jobs, errors naming the seed and script, and the command line's exit codes.
#include "random_run.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <gamecam/render/json_file.h>

#include "demo_test_support.h"
#include "summary_fields.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using namespace test;  // tempDir, slurp, runGamecam

RandomRunOptions TwoSeeds(const fs::path& out, int jobs) {
  RandomRunOptions o;
  o.levelSeeds = {3, 11};
  o.minutes = 20.0 / 60.0;
  o.strategies = {"smart", "ray"};
  o.outDir = out.string();
  o.jobs = jobs;
  o.xPresses = true;
  o.quiet = true;
  return o;
}

TEST(RandomRun, WritesLevelsScriptsRunsAndTheSummary) {
  const fs::path dir = tempDir("random_files");
  const RandomRunResult r = runRandom(TwoSeeds(dir, 1));
  ASSERT_EQ(r.runs.size(), 4u);
  for (const char* f :
       {"levels/random_3.obj", "levels/random_3.mtl", "levels/random_11.obj",
        "levels/random_11.mtl", "scripts/3.yaml", "scripts/11.yaml", "random_summary.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  for (const RandomRunRecord& run : r.runs) {
    EXPECT_EQ(fs::path(run.outDir), dir / "runs" / std::to_string(*run.levelSeed) / run.strategy);
    EXPECT_TRUE(fs::exists(fs::path(run.outDir) / "telemetry.csv")) << run.outDir;
    EXPECT_TRUE(fs::exists(fs::path(run.outDir) / "summary.json")) << run.outDir;
    EXPECT_EQ(run.summary.frames, 1201);
    for (const SummaryField& f : SummaryFields()) {
      EXPECT_TRUE(std::isfinite(f.get(run.summary)))
          << run.level << " " << run.strategy << " " << f.key;
    }
  }
  EXPECT_EQ(r.runs[0].level, "random_3");
  EXPECT_EQ(r.runs[0].strategy, "smart");
  EXPECT_EQ(r.runs[1].strategy, "ray");
  const std::string json = slurp(r.summaryPath);
  EXPECT_NE(json.find("\"aggregates\""), std::string::npos);
  EXPECT_NE(json.find("\"occluded_fraction_mean\""), std::string::npos);
  EXPECT_NE(json.find("\"longest_occluded_s_max\""), std::string::npos);
  EXPECT_NE(json.find("\"occluded_frames_sum\""), std::string::npos);
  const render::Json doc = render::parseJson(json, r.summaryPath);
  ASSERT_EQ(doc["runs"].size(), 4u);
  EXPECT_EQ(doc["runs"][3]["seed"], 11) << json;
  EXPECT_EQ(doc["runs"][3]["strategy"], "ray") << json;
  EXPECT_TRUE(doc["runs"][3]["frames"].is_number_integer()) << json;
  EXPECT_EQ(doc["level_seeds"], render::Json({3, 11}));
  EXPECT_EQ(json.find("null"), std::string::npos) << "a figure is not finite";
  const std::string table = randomRunTable(r);
  EXPECT_NE(table.find("smart"), std::string::npos) << table;
  EXPECT_NE(table.find("occluded"), std::string::npos) << table;
}

TEST(RandomRun, GivesTheSameResultsWithOneAndTwoJobs) {
  const fs::path one = tempDir("random_jobs1"), two = tempDir("random_jobs2");
  const RandomRunResult a = runRandom(TwoSeeds(one, 1));
  const RandomRunResult b = runRandom(TwoSeeds(two, 2));
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].level, b.runs[i].level);
    EXPECT_EQ(a.runs[i].strategy, b.runs[i].strategy);
    EXPECT_EQ(a.runs[i].spawn, b.runs[i].spawn);
    EXPECT_EQ(a.runs[i].summary.stateHash, b.runs[i].summary.stateHash) << a.runs[i].outDir;
    for (const SummaryField& f : SummaryFields()) {
      if (!f.wallClock) {
        EXPECT_EQ(f.get(a.runs[i].summary), f.get(b.runs[i].summary)) << f.key;
      }
    }
    EXPECT_EQ(slurp(fs::path(a.runs[i].outDir) / "telemetry.csv"),
              slurp(fs::path(b.runs[i].outDir) / "telemetry.csv"));
  }
  EXPECT_EQ(slurp(one / "scripts" / "11.yaml"), slurp(two / "scripts" / "11.yaml"));
  EXPECT_EQ(slurp(one / "levels" / "random_11.obj"), slurp(two / "levels" / "random_11.obj"));
}

TEST(RandomRun, AnotherPlaySeedPlaysTheSameLevelsDifferently) {
  const fs::path a = tempDir("random_play1"), b = tempDir("random_play2");
  RandomRunOptions o = TwoSeeds(a, 2);
  o.strategies = {"ray"};
  o.levelSeeds = {3};
  const RandomRunResult first = runRandom(o);
  o.outDir = b.string();
  o.playSeed = 2;
  const RandomRunResult second = runRandom(o);
  EXPECT_EQ(slurp(a / "levels" / "random_3.obj"), slurp(b / "levels" / "random_3.obj"));
  EXPECT_NE(slurp(a / "scripts" / "3.yaml"), slurp(b / "scripts" / "3.yaml"));
  EXPECT_NE(first.runs[0].summary.stateHash, second.runs[0].summary.stateHash);
}

TEST(RandomRun, PlaysTheTourFromItsSpawn) {
  const fs::path dir = tempDir("random_tour");
  RandomRunOptions o = TwoSeeds(dir, 2);
  o.levelSeeds = {4};
  o.minutes = 0.1;
  o.tourScript = std::string(GAMECAM_SOURCE_DIR) + "/scripts/tour.yaml";
  const RandomRunResult r = runRandom(o);
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_EQ(r.runs[2].level, "tour");
  EXPECT_FALSE(r.runs[2].levelSeed);
  EXPECT_TRUE(fs::exists(dir / "runs" / "tour" / "smart" / "telemetry.csv"));
  const std::string script = slurp(dir / "scripts" / "tour.yaml");
  EXPECT_NE(script.find("assets/levels/tour.obj\""), std::string::npos) << script;
  EXPECT_NE(script.find("player: {position: [-23.0000, 0.0000, -22.0000], yaw: 0.00}"),
            std::string::npos)
      << script;
}

TEST(RandomRun, AThrowingRunNamesTheLevelAndTheScript) {
  const fs::path dir = tempDir("random_throws");
  std::ofstream(dir / "empty.obj") << "# no triangles\n";  // the loader rejects it
  std::ofstream(dir / "tour.yaml") << "level: empty.obj\nduration: 1\ntimeline: []\n";
  RandomRunOptions o = TwoSeeds(dir / "out", 1);
  o.levelSeeds = {2};
  o.strategies = {"none"};
  o.minutes = 0.05;
  o.tourScript = (dir / "tour.yaml").string();
  try {
    runRandom(o);
    FAIL() << "did not throw";
  } catch (const RandomRunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the tour"), std::string::npos) << what;
    EXPECT_NE(what.find((dir / "out" / "scripts" / "tour.yaml").string()), std::string::npos)
        << what;
    EXPECT_NE(what.find("empty.obj"), std::string::npos) << what;
  }
}

TEST(RandomRun, ParsesSeedListsAndRejectsBadOnesNamingThem) {
  EXPECT_EQ(parseSeedList("1-3"), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(parseSeedList("7,3,9"), (std::vector<std::uint64_t>{7, 3, 9}));
  EXPECT_EQ(parseSeedList("1-2,18446744073709551615"),
            (std::vector<std::uint64_t>{1, 2, 18446744073709551615ull}));
  for (const char* bad : {"", "5-2", "a", "1,,2", "-3", "1-", "18446744073709551616", "2.5"}) {
    try {
      parseSeedList(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--level-seeds"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parseAvoidanceList("smart,ray"), (std::vector<std::string>{"smart", "ray"}));
  EXPECT_THROW(parseAvoidanceList("smart,smart"), std::invalid_argument);
  EXPECT_THROW(parseAvoidanceList("teleport"), std::invalid_argument);
  EXPECT_THROW(parseSeed("-1", "--play-seed"), std::invalid_argument);
  RandomRunOptions o = TwoSeeds(tempDir("random_bad"), 1);
  o.levelSeeds = {3, 3};
  EXPECT_THROW(runRandom(o), std::invalid_argument);
  o.levelSeeds = {3};
  o.strategies = {"ray", "ray"};
  EXPECT_THROW(runRandom(o), std::invalid_argument);
}

TEST(GamecamRandomCli, RunsAndWritesTheSummary) {
  const fs::path dir = tempDir("random_cli");
  std::string out;
  ASSERT_EQ(runGamecam("random --level-seeds 2 --minutes 0.1 --avoidance ray,none --jobs 2 --out " +
                           dir.string(),
                       &out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(dir / "random_summary.json"));
  EXPECT_TRUE(fs::exists(dir / "runs" / "2" / "none" / "summary.json"));
  EXPECT_NE(out.find("strategy"), std::string::npos) << out;  // the table
  EXPECT_NE(out.find("random_summary.json"), std::string::npos) << out;
}

TEST(GamecamRandomCli, BadArgumentsExitWithTwoNamingTheArgument) {
  std::string out;
  const std::string to = " --out " + tempDir("random_cli_bad").string();
  for (const auto& [args, named] :
       std::vector<std::pair<std::string, std::string>>{{"--level-seeds 5-2", "--level-seeds"},
                                                        {"--level-seeds x", "--level-seeds"},
                                                        {"--avoidance teleport", "teleport"},
                                                        {"--minutes 0", "--minutes"},
                                                        {"--minutes 61", "--minutes"},
                                                        {"--jobs 0", "--jobs"},
                                                        {"--play-seed -1", "--play-seed"},
                                                        {"--screenshots -1", "--screenshots"},
                                                        {"--bogus", "--bogus"}}) {
    EXPECT_EQ(runGamecam("random " + args + to, &out), 2) << args << "\n" << out;
    EXPECT_NE(out.find(named), std::string::npos) << args << "\n" << out;
  }
}

TEST(GamecamRandomCli, HelpDocumentsEveryOption) {
  std::string out;
  EXPECT_EQ(runGamecam("random --help", &out), 0);
  for (const char* opt : {"--level-seeds", "--play-seed", "--minutes", "--avoidance", "--tour",
                          "--out", "--jobs", "--x-presses", "--quiet", "--screenshots"}) {
    EXPECT_NE(out.find(opt), std::string::npos) << opt;
  }
  EXPECT_EQ(runGamecam("--help", &out), 0);
  EXPECT_NE(out.find("random"), std::string::npos) << out;
}

}  // namespace
}  // namespace gamecam::game
