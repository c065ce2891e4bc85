// groundHeightUnder: the world height (m, +Y up) of the ground under a level - 2 cm below its
// lowest point - where the renderer's ground disc is drawn and, with the script's
// `level_ground: true`, the solid ground plane lies (CollisionWorld's ground).
#pragma once

#include <gamecam/render/scene_data.h>

namespace gamecam::game {

/// m below the level's lowest point: the level's own floors there stay above the ground.
constexpr float kGroundBelowLevel = 0.02f;

/// level.boundsMin.y() - kGroundBelowLevel, m.
float groundHeightUnder(const render::SceneData& level);

}  // namespace gamecam::game
