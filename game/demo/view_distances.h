// ViewDistances: the far plane, fog and ground extent a level needs, from its size (m), so a
// kilometre-scale track shows its horizon without a clipped edge and a room keeps the
// defaults its goldens were rendered with.
#pragma once

#include <gamecam/render/scene_data.h>

namespace gamecam::game {

/// Distances in metres from the eye.
struct ViewDistances {
  float farPlane = 1000.0f;         ///< the main camera's far plane (CameraSettings::farPlane)
  float fogStart = 60.0f;           ///< fog begins
  float fogEnd = 400.0f;            ///< fog is total (< farPlane: the clip is never seen)
  float groundRadius = 500.0f;      ///< the ground disc under the level
  float directorFarPlane = 2000.f;  ///< the director's view, which looks from farther back
};

/// The defaults for levels up to 400 m across (the level's horizontal bounding-box diagonal);
/// beyond that fog ends at the diagonal (the far side stays in view from anywhere on the
/// level), starts at 15 % of it, the far plane is 1.25 x the fog's end and the ground reaches
/// the fog's end. The near plane stays the camera's (0.1 m: it is also the camera's collision
/// sphere); 24-bit depth then resolves 5 cm at 300 m and 0.6 m at 1 km.
ViewDistances viewDistancesFor(const render::SceneData& level);

}  // namespace gamecam::game
