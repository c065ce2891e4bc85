// CameraMode: the camera modes a script names (first_person, third_person, isometric).
#pragma once

#include <optional>
#include <string_view>

namespace gamecam::game {

/// A camera mode as a script names it; the demo maps it onto gamecam::CamMode.
enum class CameraMode { FirstPerson, ThirdPerson, Isometric };

/// The script name of a mode: "first_person", "third_person" or "isometric".
std::string_view CameraModeName(CameraMode mode);

/// The mode named `name`, or nullopt if it is none of the names above.
std::optional<CameraMode> ParseCameraMode(std::string_view name);

/// The mode the Y button switches to (interfaces.md: first person -> third person ->
/// isometric -> first person).
CameraMode NextCameraMode(CameraMode mode);

}  // namespace gamecam::game
