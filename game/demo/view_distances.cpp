// ViewDistances from a level's bounds.
#include "view_distances.h"

#include <algorithm>
#include <cmath>

namespace gamecam::game {

ViewDistances viewDistancesFor(const render::SceneData& level) {
  ViewDistances d;
  const Eigen::Vector3f size = level.boundsMax - level.boundsMin;
  const float across = std::hypot(size.x(), size.z());
  if (!std::isfinite(across) || across <= d.fogEnd) return d;
  d.fogEnd = across;
  d.fogStart = std::max(d.fogStart, 0.15f * across);
  d.farPlane = std::max(d.farPlane, 1.25f * d.fogEnd);
  d.groundRadius = std::max(d.groundRadius, d.fogEnd);
  d.directorFarPlane = std::max(d.directorFarPlane, d.farPlane + 100.0f);
  return d;
}

}  // namespace gamecam::game
