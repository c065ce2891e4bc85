// CameraMode names as scripts spell them.
#include <gamecam/game/camera_mode.h>

namespace gamecam::game {

std::string_view CameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::FirstPerson:
      return "first_person";
    case CameraMode::ThirdPerson:
      return "third_person";
    case CameraMode::Isometric:
      return "isometric";
  }
  return "third_person";
}

std::optional<CameraMode> ParseCameraMode(std::string_view name) {
  for (CameraMode m : {CameraMode::FirstPerson, CameraMode::ThirdPerson, CameraMode::Isometric}) {
    if (CameraModeName(m) == name) return m;
  }
  return std::nullopt;
}

CameraMode NextCameraMode(CameraMode mode) {
  switch (mode) {
    case CameraMode::FirstPerson:
      return CameraMode::ThirdPerson;
    case CameraMode::ThirdPerson:
      return CameraMode::Isometric;
    case CameraMode::Isometric:
      return CameraMode::FirstPerson;
  }
  return CameraMode::ThirdPerson;
}

}  // namespace gamecam::game
