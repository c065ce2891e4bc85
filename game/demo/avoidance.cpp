// Avoidance strategy names to query flags.
#include "avoidance.h"

namespace gamecam::game {

AvoidanceFlags avoidanceFlags(std::string_view name) {
  if (name == "ray") return {true, false};
  if (name == "sphere") return {false, true};
  if (name == "ray+sphere") return {true, true};
  if (name == "smart") return {false, false, true};
  return {};
}

}  // namespace gamecam::game
