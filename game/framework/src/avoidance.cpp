// Avoidance names: lookups over the single list in avoidance.h.
#include <iterator>

#include <gamecam/game/avoidance.h>

namespace gamecam::game {

bool IsAvoidanceName(std::string_view name) {
  for (std::string_view n : kAvoidanceNames) {
    if (n == name) return true;
  }
  return false;
}

std::string_view NextAvoidance(std::string_view name) {
  const std::size_t count = std::size(kAvoidanceNames);
  for (std::size_t i = 0; i < count; ++i) {
    if (kAvoidanceNames[i] == name) return kAvoidanceNames[(i + 1) % count];
  }
  return kAvoidanceNames[0];
}

std::string AvoidanceNameList(std::string_view separator) {
  std::string out;
  for (std::string_view n : kAvoidanceNames) {
    if (!out.empty()) out += separator;
    out += n;
  }
  return out;
}

}  // namespace gamecam::game
