// The table of Summary's numeric fields.
#include "summary_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gamecam::game {

const std::vector<SummaryField>& SummaryFields() {
  constexpr unsigned kSum = kSumOverRuns, kMean = kMeanOverRuns, kMax = kMaxOverRuns;
  // key, table column, aggregates, decimals, wall clock, member
  static const std::vector<SummaryField> kFields = {
      {"frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::frames>},
      {"duration_s", nullptr, kSum, 4, false, &SummaryValue<&Summary::duration>},
      {"wall_time_s", "wall_s", kSum | kMax, 4, true, &SummaryValue<&Summary::wallTime>},
      {"occluded_fraction", "occluded", kMean | kMax, 6, false,
       &SummaryValue<&Summary::occludedFraction>},
      {"longest_occluded_s", "longest_occ_s", kMax, 4, false,
       &SummaryValue<&Summary::longestOccluded>},
      {"occluded_frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::occludedFrames>},
      {"penetrating_fraction", "penetrating", kMean | kMax, 6, false,
       &SummaryValue<&Summary::penetratingFraction>},
      {"penetrating_frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::penetratingFrames>},
      {"max_penetration_m", "max_pen_m", kMax, 5, false, &SummaryValue<&Summary::maxPenetration>},
      {"stuck_time_s", "stuck_s", kSum | kMax, 4, false, &SummaryValue<&Summary::stuckTime>},
      {"distance_reversals_per_s", "reversals/s", kMean | kMax, 4, false,
       &SummaryValue<&Summary::distanceReversalsPerSecond>},
      {"judged_reversals_per_s", "judged_rev/s", kMean | kMax, 4, false,
       &SummaryValue<&Summary::judgedReversalsPerSecond>},
      {"max_acceleration_m_s2", nullptr, kMax, 3, false, &SummaryValue<&Summary::maxAcceleration>},
      {"max_jerk_m_s3", nullptr, kMax, 3, false, &SummaryValue<&Summary::maxJerk>},
      {"judged_frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::judgedFrames>},
      {"bad_shot_frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::badShotFrames>},
      {"bad_shot_fraction", "bad_shot", kMean | kMax, 6, false,
       &SummaryValue<&Summary::badShotFraction>},
      {"longest_bad_shot_s", "longest_bad_s", kMax, 4, false,
       &SummaryValue<&Summary::longestBadShot>},
      {"unseen_frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::unseenFrames>},
      {"inside_frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::insideFrames>},
      {"close_frames", nullptr, kSum, 0, false, &SummaryValue<&Summary::closeFrames>},
      {"mean_seen_fraction", nullptr, kMean, 4, false, &SummaryValue<&Summary::meanSeenFraction>},
      {"cuts", "cuts", kSum | kMax, 0, false, &SummaryValue<&Summary::cuts>},
      {"max_judged_acceleration_m_s2", "max_acc", kMax, 3, false,
       &SummaryValue<&Summary::maxJudgedAcceleration>},
      {"non_finite_values", "non_finite", kSum, 0, false, &SummaryValue<&Summary::nonFiniteValues>},
  };
  return kFields;
}

double FieldAggregate::primary(const SummaryField& field) const {
  if (field.aggregate & kMeanOverRuns) return mean;
  if (field.aggregate & kSumOverRuns) return sum;
  return max;
}

FieldAggregate Aggregate(const SummaryField& field, const std::vector<const Summary*>& runs) {
  FieldAggregate a;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const double v = field.get(*runs[i]);
    a.sum += v;
    a.max = i == 0 ? v : std::max(a.max, v);
  }
  if (!runs.empty()) a.mean = a.sum / static_cast<double>(runs.size());
  return a;
}

}  // namespace gamecam::game
