// Ground truth of a frame, measured by the game against the level itself,
// independent of what the camera was told: is the player occluded, how deep
// does the camera's near plane reach into geometry, and is the shot a good one.
#pragma once

#include <Eigen/Core>

#include <gamecam/game/collision_world.h>

#include "shot_quality.h"

namespace gamecam::game {

struct GroundTruth {
  bool occluded = false;     ///< the segment camera -> focus point hits level geometry
  float penetration = 0.0f;  ///< m, how far the near-plane sphere reaches into geometry
  ShotQuality shot;          ///< what the picture shows of the player (shot_quality.h)
};

/// Radius of the sphere around the eye that encloses the near-plane rectangle, m:
/// sqrt(n^2 + (n tan(fov/2))^2 (1 + aspect^2)); 0.138 m for n = 0.1, fov 50, 16:9.
float nearPlaneSphereRadius(float nearPlane, float fovYDeg, float aspect);

/// Measures occlusion of `focus` from `camera` and the penetration of a sphere of
/// `nearRadius` around the camera.
GroundTruth measureGroundTruth(const CollisionWorld& world, const Eigen::Vector3f& camera,
                               const Eigen::Vector3f& focus, float nearRadius);

/// The same, and the judgement of the picture `view` of `subject` (subject.focus and
/// subject.nearRadius are the focus and near radius measured).
GroundTruth measureGroundTruth(const CollisionWorld& world, const ShotView& view,
                               const ShotSubject& subject);

}  // namespace gamecam::game
