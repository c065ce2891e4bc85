// SummaryFields lists every number of summary.json, so `gamecam random` records and aggregates
// each of them; Aggregate sums, averages and takes maxima over runs.
#include "summary_fields.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "telemetry.h"

namespace gamecam::game {
namespace {

TEST(SummaryFields, ListEveryNumberThatSummaryJsonWrites) {
  // When this fails after a field was added to Summary and summary.json, add its line to
  // SummaryFields() in game/demo/summary_fields.cpp (key, column, aggregates, decimals).
  std::vector<std::string> written;
  const render::Json summary = summaryJson(Summary{}, {});
  for (const auto& [key, value] : summary.items()) written.push_back(key);
  std::vector<std::string> listed;
  for (const SummaryField& f : SummaryFields()) listed.push_back(f.key);
  listed.push_back("state_hash");
  EXPECT_EQ(written, listed) << "the same fields in the same order";
}

TEST(SummaryFields, ReadTheirOwnMember) {
  Summary s;
  s.frames = 7;
  s.occludedFraction = 0.25;
  s.maxPenetration = 0.5;
  for (const SummaryField& f : SummaryFields()) {
    const std::string key = f.key;
    if (key == "frames") {
      EXPECT_EQ(f.get(s), 7.0);
    } else if (key == "occluded_fraction") {
      EXPECT_EQ(f.get(s), 0.25);
    } else if (key == "max_penetration_m") {
      EXPECT_EQ(f.get(s), 0.5);
    }
    EXPECT_EQ(f.wallClock, key == "wall_time_s") << key;
  }
}

TEST(SummaryFields, AggregateSumsAveragesAndTakesTheLargest) {
  Summary a, b, c;
  a.occludedFraction = 0.1;
  b.occludedFraction = 0.4;
  c.occludedFraction = 0.1;
  const SummaryField field{"x", "x",   kSumOverRuns | kMeanOverRuns | kMaxOverRuns,
                           3,   false, &SummaryValue<&Summary::occludedFraction>};
  const FieldAggregate g = Aggregate(field, {&a, &b, &c});
  EXPECT_DOUBLE_EQ(g.sum, 0.6);
  EXPECT_DOUBLE_EQ(g.mean, 0.2);
  EXPECT_DOUBLE_EQ(g.max, 0.4);
  EXPECT_DOUBLE_EQ(g.primary(field), 0.2);
  const SummaryField counts{"n", nullptr, kSumOverRuns | kMaxOverRuns,
                            0,   false,   &SummaryValue<&Summary::occludedFraction>};
  EXPECT_DOUBLE_EQ(g.primary(counts), 0.6);
  EXPECT_EQ(Aggregate(field, {}).max, 0.0);
}

}  // namespace
}  // namespace gamecam::game
