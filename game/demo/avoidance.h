// What each avoidance strategy name asks the camera glue to do: which of the
// camera's query shapes the game tests and reports.
#pragma once

#include <string_view>

namespace gamecam::game {

/// The queries a strategy reports to the camera (interfaces.md §3 avoidance names).
struct AvoidanceFlags {
  bool ray = false;     ///< cast intersectionRay(), report the closest hit
  bool sphere = false;  ///< contact-test boundingSphere(), report C_avg and P_sub
  bool sweep = false;   ///< sweep both sphereSweep()s, report each first contact ("smart")
};

/// The flags of a strategy name from kAvoidanceNames (framework/avoidance.h);
/// unknown names give no queries.
AvoidanceFlags avoidanceFlags(std::string_view name);

}  // namespace gamecam::game
