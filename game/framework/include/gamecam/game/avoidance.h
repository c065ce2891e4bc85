// Avoidance names: the one list of camera-avoidance strategies scripts, --avoidance and X know.
#pragma once

#include <string>
#include <string_view>

namespace gamecam::game {

/// Every avoidance strategy the game knows, in the order the X button cycles them.
/// Adding a strategy is one line here: the script loader, the `--avoidance` option and the X
/// button all read this list (the demo then gives the name its behaviour).
inline constexpr std::string_view kAvoidanceNames[] = {
    "none",        // the camera is told nothing
    "ray",         // intersection ray only
    "sphere",      // bounding-sphere contacts only
    "ray+sphere",  // both
    "smart",       // swept spheres along the line of sight, hysteresis, clamp onto it
};

/// True when `name` is one of kAvoidanceNames.
bool IsAvoidanceName(std::string_view name);

/// The strategy after `name` in kAvoidanceNames, wrapping around (X button). An unknown name
/// gives the first one.
std::string_view NextAvoidance(std::string_view name);

/// The names joined by `separator`, e.g. "none|ray|sphere|ray+sphere" for help texts.
std::string AvoidanceNameList(std::string_view separator = "|");

}  // namespace gamecam::game
