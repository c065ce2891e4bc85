// Ground truth occlusion, penetration and shot quality.
#include "ground_truth.h"

#include <cmath>

namespace gamecam::game {

float nearPlaneSphereRadius(float nearPlane, float fovYDeg, float aspect) {
  const float halfHeight = nearPlane * std::tan(0.5f * fovYDeg * 3.14159265f / 180.0f);
  return std::sqrt(nearPlane * nearPlane + halfHeight * halfHeight * (1.0f + aspect * aspect));
}

GroundTruth measureGroundTruth(const CollisionWorld& world, const Eigen::Vector3f& camera,
                               const Eigen::Vector3f& focus, float nearRadius) {
  GroundTruth g;
  g.occluded = world.segmentBlocked(camera, focus);
  g.penetration = world.penetrationDepth(camera, nearRadius);
  return g;
}

GroundTruth measureGroundTruth(const CollisionWorld& world, const ShotView& view,
                               const ShotSubject& subject) {
  GroundTruth g = measureGroundTruth(world, view.eye, subject.focus, subject.nearRadius);
  g.shot = judgeShot(world, view, subject);
  return g;
}

}  // namespace gamecam::game
