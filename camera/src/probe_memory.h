// ProbeMemory: what the game answered about directions from the player's (predicted) focus, one
// answer per candidate slot, found again by direction, so a player who turns does not throw away
// what was learnt about the world around it. Metres, seconds.
#pragma once

#include <Eigen/Core>

namespace gamecam::detail {

/// One answer: the free distance along a world direction and the sight targets seen from there.
struct ProbeSample {
  Eigen::Vector3d direction{1, 0, 0};  ///< unit, from the focus
  double free = 0.0;                   ///< m
  int seen = 0;                        ///< sight targets unblocked
  int targets = 0;                     ///< sight targets tested
  double at = -1.0;                    ///< s on the search's clock; < 0: empty
};

/// How many answers are kept: one per candidate of the search.
constexpr int kProbeSlots = 26;

class ProbeMemory {
 public:
  void clear();
  /// Keeps `sample` in `slot` (the candidate it was probed for), replacing the slot's last one.
  void add(int slot, const ProbeSample& sample);
  /// The answer about unit `direction`: slot `slot`'s when its direction is within the angle of
  /// cosine `cosTolerance` and it was taken at or after `since`, else the freshest such answer
  /// of any slot (turning the player moves the candidates onto each other's directions);
  /// nullptr when none.
  const ProbeSample* find(int slot, const Eigen::Vector3d& direction, double cosTolerance,
                          double since) const {
    if (slot >= 0 && slot < kProbeSlots && usable(samples_[slot], direction, cosTolerance, since)) {
      return &samples_[slot];  // the common case, inline
    }
    return freshest(direction, cosTolerance, since);
  }

 private:
  static bool usable(const ProbeSample& s, const Eigen::Vector3d& direction, double cosTolerance,
                     double since) {
    return s.at >= 0.0 && s.at >= since && s.direction.dot(direction) >= cosTolerance;
  }
  /// The freshest usable answer of any slot; nullptr when none.
  const ProbeSample* freshest(const Eigen::Vector3d& direction, double cosTolerance,
                              double since) const;

  ProbeSample samples_[kProbeSlots];
};

}  // namespace gamecam::detail
