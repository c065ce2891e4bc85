// The CI set of `gamecam random` (20 generated levels x 2 minutes, every strategy), headless:
// every run finishes and every figure is finite. CTest label `random`. The camera's goals on
// this set are asserted elsewhere; this only pins what holds for any camera.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "demo_test_support.h"
#include "random_run.h"
#include "summary_fields.h"

namespace gamecam::game {
namespace {

TEST(RandomCiSet, TwentyLevelsPlayTwoMinutesUnderEveryStrategyWithFiniteFigures) {
  const std::filesystem::path dir = test::tempDir("random_ci_set");
  RandomRunResult r;
  ASSERT_NO_THROW(r = runRandom(randomCiSet(dir.string())));
  EXPECT_EQ(r.runs.size(), 20u * r.strategies.size());
  for (const RandomRunRecord& run : r.runs) {
    EXPECT_EQ(run.summary.frames, 7201) << run.level << " " << run.strategy;
    for (const SummaryField& f : SummaryFields()) {
      EXPECT_TRUE(std::isfinite(f.get(run.summary)))
          << run.level << " " << run.strategy << " " << f.key << " (" << run.script << ")";
    }
  }
  std::filesystem::remove_all(dir);  // ~150 MB of telemetry
}

}  // namespace
}  // namespace gamecam::game
