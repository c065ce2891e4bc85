// The camera strategies each avoidance name of the demo selects (the camera then publishes
// their queries, and gamecam::bullet answers whatever it publishes).
#pragma once

#include <string_view>

#include <gamecam/camera_types.h>

namespace gamecam::game {

/// The camera's strategies for a name of kAvoidanceNames (framework/avoidance.h): "none",
/// "ray", "sphere", "ray+sphere" (the thesis's), "smart" (the viewpoint search with the swept line
/// of sight); unknown names select none.
Avoidance cameraAvoidance(std::string_view name);

}  // namespace gamecam::game
