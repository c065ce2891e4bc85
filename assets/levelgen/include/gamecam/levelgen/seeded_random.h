// SeededRandom: splitmix64 with integer-only range helpers, so one seed gives the same numbers
// with every compiler and standard library (std:: distributions are implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace gamecam::game {

/// A deterministic pseudo-random generator (Steele, Lea and Flood's splitmix64, the seeding
/// generator of xoshiro). Every helper uses integer arithmetic only, except centimetres(),
/// whose one division is exact IEEE arithmetic.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}

  /// The next 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, n), n >= 1; rejection sampling, so there is no modulo bias.
  std::uint64_t below(std::uint64_t n) {
    if (n == 0) throw std::logic_error("SeededRandom::below: n must be at least 1");
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // a whole number of n-blocks
    std::uint64_t x = next();
    while (x >= limit) x = next();
    return x % n;
  }

  /// Uniform integer in [lo, hi]; lo <= hi.
  std::int64_t range(std::int64_t lo, std::int64_t hi) {
    if (hi < lo) throw std::logic_error("SeededRandom::range: empty range");
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<std::int64_t>(span == 0 ? next() : below(span));
  }

  /// True with probability `percent` / 100.
  bool percent(int percent) { return range(0, 99) < percent; }

  /// Uniform whole number of centimetres in [lo, hi] metres (rounded to the centimetre), in
  /// metres.
  double centimetres(double lo, double hi) {
    const std::int64_t a = std::llround(lo * 100.0), b = std::llround(hi * 100.0);
    return static_cast<double>(range(a, b < a ? a : b)) / 100.0;
  }

 private:
  std::uint64_t state_;
};

/// An independent seed derived from two numbers (e.g. a run's seed and a level's), by two
/// splitmix64 steps.
inline std::uint64_t MixSeeds(std::uint64_t a, std::uint64_t b) {
  SeededRandom r(a);
  const std::uint64_t first = r.next();
  SeededRandom s(first ^ (b * 0xd1b54a32d192ed03ull));
  return s.next();
}

}  // namespace gamecam::game
