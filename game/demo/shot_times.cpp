// --shots-at: parsing, naming and snapping the extra screenshots' times.
#include "shot_times.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <gamecam/game/game_time.h>
#include <gamecam/game/script_events.h>

namespace gamecam::game {

namespace {

std::string seconds(double t) {
  char b[48];
  std::snprintf(b, sizeof(b), "%g", t);
  return b;
}

double parseTime(const std::string& item, const std::string& list) {
  const std::string head = "--shots-at " + list + ": ";
  if (item.empty()) {
    throw std::invalid_argument(head +
                                "an empty value; separate the times (s) by single commas, "
                                "e.g. --shots-at 2.5,7");
  }
  char* end = nullptr;
  errno = 0;
  const double t = std::strtod(item.c_str(), &end);
  if (end != item.c_str() + item.size() || errno == ERANGE || !std::isfinite(t)) {
    throw std::invalid_argument(head + "'" + item +
                                "' is not a number of seconds; give times like --shots-at 2.5,7");
  }
  return t;
}

}  // namespace

std::vector<double> parseShotTimes(const std::string& list) {
  std::vector<double> times;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    times.push_back(
        parseTime(list.substr(start, comma == std::string::npos ? comma : comma - start), list));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return times;
}

std::string timedShotName(double time) {
  char b[48];
  std::snprintf(b, sizeof(b), "at_%.3f", time);
  return b;
}

std::vector<TimedShot> scheduleShots(const std::vector<double>& times, const Script& script) {
  std::vector<TimedShot> shots;
  const ScriptEvents events(script);
  for (double t : times) {
    if (t < 0.0) {
      throw std::invalid_argument("--shots-at: " + seconds(t) +
                                  " s is negative; the script's time starts at 0 s");
    }
    if (t > script.duration + kFrameTimeEpsilon) {
      throw std::invalid_argument("--shots-at: " + seconds(t) + " s is beyond the script's " +
                                  seconds(script.duration) + " s; give times from 0 to " +
                                  seconds(script.duration));
    }
    TimedShot s{t, FirstFrameAtOrAfter(t, script.frameRate), timedShotName(t)};
    for (const TimedShot& other : shots) {
      if (other.name == s.name) {
        throw std::invalid_argument("--shots-at: " + seconds(other.time) + " and " + seconds(t) +
                                    " s both name " + s.name +
                                    ".png; give each time once, at least 1 ms apart");
      }
    }
    for (const ScriptEvent& e : events.all()) {
      if (e.kind == ScriptEvent::Kind::Screenshot && e.name == s.name) {
        throw std::invalid_argument("--shots-at: " + seconds(t) + " s gives " + s.name +
                                    ".png, which the script's own screenshot (line " +
                                    std::to_string(e.line) + ") writes; pick another time");
      }
    }
    shots.push_back(s);
  }
  return shots;
}

}  // namespace gamecam::game
