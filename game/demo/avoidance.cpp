// Avoidance strategy names to the camera's strategies.
#include "avoidance.h"

namespace gamecam::game {

Avoidance cameraAvoidance(std::string_view name) {
  if (name == "ray") return Avoidance::Ray;
  if (name == "sphere") return Avoidance::Sphere;
  if (name == "ray+sphere") return Avoidance::Ray | Avoidance::Sphere;
  if (name == "smart") return Avoidance::Smart;
  return Avoidance::None;
}

}  // namespace gamecam::game
