// Extra screenshots at chosen moments (`gamecam play --shots-at T1,T2,...`): the times (s) read
// from the command line, checked against the script and snapped to the frame at or after each.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gamecam/game/script.h>

namespace gamecam::game {

/// A screenshot the command line asks for.
struct TimedShot {
  double time = 0.0;       ///< s, as given
  std::int64_t frame = 0;  ///< the first frame at or after `time`
  std::string name;        ///< file name without .png: at_<time with 3 decimals>, at_12.350
};

/// The times of a `--shots-at` list: comma-separated numbers of seconds. Throws
/// std::invalid_argument naming the value that is not a finite number.
std::vector<double> parseShotTimes(const std::string& list);

/// The file name (without .png) of a screenshot at `time` s: "at_12.350".
std::string timedShotName(double time);

/// Snaps `times` to `script`'s frames. Throws std::invalid_argument naming the value that is
/// negative or beyond the script's duration, two times that give one name, or a name one of
/// the script's own screenshots has.
std::vector<TimedShot> scheduleShots(const std::vector<double>& times, const Script& script);

}  // namespace gamecam::game
