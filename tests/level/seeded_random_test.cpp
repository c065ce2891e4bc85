// SeededRandom gives the reference splitmix64 sequence and unbiased, inclusive ranges: the
// numbers behind every random level and random script, the same with every compiler.
#include <cstdint>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/levelgen/seeded_random.h>

namespace gamecam::game {
namespace {

TEST(SeededRandom, GivesTheReferenceSplitmix64Sequence) {
  // The first outputs of Vigna's splitmix64.c seeded with 0 and with 1234567.
  SeededRandom zero(0);
  EXPECT_EQ(zero.next(), 0xe220a8397b1dcdafull);
  EXPECT_EQ(zero.next(), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(zero.next(), 0x06c45d188009454full);
  SeededRandom other(1234567);
  EXPECT_EQ(other.next(), 6457827717110365317ull);
  EXPECT_EQ(other.next(), 3203168211198807973ull);
}

TEST(SeededRandom, RangeCoversBothEndsAndNothingOutside) {
  SeededRandom r(7);
  std::set<std::int64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const std::int64_t v = r.range(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_EQ(r.range(5, 5), 5);
  EXPECT_THROW(r.range(2, 1), std::logic_error);
  EXPECT_THROW(r.below(0), std::logic_error);
}

TEST(SeededRandom, BelowIsRoughlyUniform) {
  SeededRandom r(99);
  std::vector<int> counts(10, 0);
  for (int i = 0; i < 100000; ++i) ++counts[static_cast<std::size_t>(r.below(10))];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(SeededRandom, CentimetresAreWholeCentimetresInTheRange) {
  SeededRandom r(3);
  for (int i = 0; i < 1000; ++i) {
    const double v = r.centimetres(0.3, 0.8);
    ASSERT_GE(v, 0.3 - 1e-12);
    ASSERT_LE(v, 0.8 + 1e-12);
    EXPECT_NEAR(v * 100, std::llround(v * 100), 1e-9);
  }
}

TEST(SeededRandom, MixedSeedsDifferForEitherInput) {
  EXPECT_NE(MixSeeds(1, 2), MixSeeds(2, 1));
  EXPECT_NE(MixSeeds(1, 2), MixSeeds(1, 3));
  EXPECT_EQ(MixSeeds(5, 6), MixSeeds(5, 6));
}

}  // namespace
}  // namespace gamecam::game
