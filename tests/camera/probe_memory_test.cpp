// The viewpoint search's memory of probe answers: one per candidate slot, found again by world
// direction within a tolerance (the search asks with cos 10 deg = 0.9848), no older than a
// given time, the own slot first, else the freshest match of any slot.
#include "probe_memory.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gamecam::detail {
namespace {

constexpr double kCos10 = 0.9848;  // viewpoint_search.cpp's kMatchCos
constexpr double kDegToRadians = 3.14159265358979323846 / 180.0;

// The horizontal unit direction at `deg` from +X towards +Z.
Eigen::Vector3d heading(double deg) {
  return {std::cos(deg * kDegToRadians), 0.0, std::sin(deg * kDegToRadians)};
}

ProbeSample sample(const Eigen::Vector3d& direction, double free, double at) {
  return ProbeSample{direction, free, 7, 7, at};
}

TEST(ProbeMemory, FindsNothingWhenEmpty) {
  ProbeMemory memory;
  for (int slot = 0; slot < kProbeSlots; ++slot) {
    EXPECT_EQ(memory.find(slot, heading(0), kCos10, -1e9), nullptr);
  }
}

TEST(ProbeMemory, FindsAnAnswerInItsSlotByDirection) {
  ProbeMemory memory;
  memory.add(3, sample(heading(0), 4.5, 1.0));
  const ProbeSample* found = memory.find(3, heading(0), kCos10, 0.0);
  ASSERT_NE(found, nullptr);
  EXPECT_DOUBLE_EQ(found->free, 4.5);
  EXPECT_EQ(found->seen, 7);
  EXPECT_EQ(found->targets, 7);
}

// cos 9 deg = 0.98769 >= 0.9848: the same direction; cos 11 deg = 0.98163 < 0.9848: another one.
TEST(ProbeMemory, MatchesDirectionsWithinTheTolerance) {
  ProbeMemory memory;
  memory.add(3, sample(heading(0), 4.5, 1.0));
  EXPECT_NE(memory.find(3, heading(9), kCos10, 0.0), nullptr);
  EXPECT_NE(memory.find(3, heading(-9), kCos10, 0.0), nullptr);
  EXPECT_EQ(memory.find(3, heading(11), kCos10, 0.0), nullptr);
  EXPECT_EQ(memory.find(3, heading(180), kCos10, 0.0), nullptr);
  // the tolerance is inclusive: a cosine equal to the stored direction's dot product matches
  const double dot = heading(0).dot(heading(11));
  EXPECT_NE(memory.find(3, heading(11), dot, 0.0), nullptr);
}

// An answer taken at 1.0 s is usable `since` 1.0 s, not since 1.01 s; one with at < 0 is empty.
TEST(ProbeMemory, UsesOnlyAnswersTakenSinceTheGivenTime) {
  ProbeMemory memory;
  memory.add(3, sample(heading(0), 4.5, 1.0));
  EXPECT_NE(memory.find(3, heading(0), kCos10, 1.0), nullptr);
  EXPECT_EQ(memory.find(3, heading(0), kCos10, 1.01), nullptr);
  memory.add(4, sample(heading(90), 2.0, -1.0));
  EXPECT_EQ(memory.find(4, heading(90), kCos10, -5.0), nullptr) << "at < 0: an empty slot";
}

// Slot 5 has nothing in this direction; slots 2 (at 0.5 s) and 7 (at 0.8 s) do: the freshest,
// slot 7's, answers (a turned player's candidate lies on another's old direction).
TEST(ProbeMemory, FallsBackToTheFreshestMatchOfAnySlot) {
  ProbeMemory memory;
  memory.add(2, sample(heading(40), 2.0, 0.5));
  memory.add(7, sample(heading(45), 3.0, 0.8));
  memory.add(5, sample(heading(120), 9.0, 0.9));
  const ProbeSample* found = memory.find(5, heading(42), kCos10, 0.0);
  ASSERT_NE(found, nullptr);
  EXPECT_DOUBLE_EQ(found->free, 3.0);
  // the freshest that is recent enough: since 0.85 s none of them
  EXPECT_EQ(memory.find(5, heading(42), kCos10, 0.85), nullptr);
  // a slot out of range asks all slots
  ASSERT_NE(memory.find(-1, heading(42), kCos10, 0.0), nullptr);
  EXPECT_DOUBLE_EQ(memory.find(-1, heading(42), kCos10, 0.0)->free, 3.0);
}

// Slot 2's own answer (at 0.5 s) is preferred to slot 7's fresher one in the same direction.
TEST(ProbeMemory, PrefersTheSlotsOwnAnswer) {
  ProbeMemory memory;
  memory.add(2, sample(heading(40), 2.0, 0.5));
  memory.add(7, sample(heading(45), 3.0, 0.8));
  ASSERT_NE(memory.find(2, heading(42), kCos10, 0.0), nullptr);
  EXPECT_DOUBLE_EQ(memory.find(2, heading(42), kCos10, 0.0)->free, 2.0);
}

TEST(ProbeMemory, ANewAnswerReplacesTheSlotsLast) {
  ProbeMemory memory;
  memory.add(3, sample(heading(0), 4.5, 1.0));
  memory.add(3, sample(heading(90), 1.5, 1.1));
  EXPECT_EQ(memory.find(3, heading(0), kCos10, 0.0), nullptr) << "the old direction is gone";
  ASSERT_NE(memory.find(3, heading(90), kCos10, 0.0), nullptr);
  EXPECT_DOUBLE_EQ(memory.find(3, heading(90), kCos10, 0.0)->free, 1.5);
}

TEST(ProbeMemory, IgnoresSlotsOutOfRangeAndForgetsOnClear) {
  ProbeMemory memory;
  memory.add(-1, sample(heading(0), 4.5, 1.0));
  memory.add(kProbeSlots, sample(heading(0), 4.5, 1.0));
  EXPECT_EQ(memory.find(0, heading(0), kCos10, 0.0), nullptr);
  memory.add(kProbeSlots - 1, sample(heading(0), 4.5, 1.0));
  EXPECT_NE(memory.find(0, heading(0), kCos10, 0.0), nullptr);
  memory.clear();
  EXPECT_EQ(memory.find(kProbeSlots - 1, heading(0), kCos10, 0.0), nullptr);
}

}  // namespace
}  // namespace gamecam::detail
