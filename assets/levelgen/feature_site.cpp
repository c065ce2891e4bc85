// FeatureSite: a feature's local plan, turned and placed in its cell.
#include "feature_site.h"

#include <algorithm>
#include <cmath>

namespace gamecam::game {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

constexpr int kPillarSides = 12;

}  // namespace

FeatureSite::FeatureSite(LevelBuilder& builder, Palette& palette, SeededRandom& random,
                         const Eigen::Vector2d& centre, int quarterTurns, double half,
                         Feature& feature, std::vector<SpawnPoint>& spawns)
    : builder_(builder),
      palette_(palette),
      random_(random),
      centre_(centre),
      quarterTurns_(((quarterTurns % 4) + 4) % 4),
      half_(half),
      feature_(feature),
      spawns_(spawns) {
  builder_.object(feature.name);
}

Eigen::Vector2d FeatureSite::turn(const Eigen::Vector2d& v) const {
  // One quarter turn takes +X to +Z (yaw + 90 deg): (x, z) -> (-z, x).
  Vec2 r = v;
  for (int i = 0; i < quarterTurns_; ++i) r = Vec2(-r.y(), r.x());
  return r;
}

Eigen::Vector3d FeatureSite::toWorld(const Eigen::Vector3d& local) const {
  const Vec2 plan = centre_ + turn(Vec2(local.x(), local.z()));
  return Vec3(plan.x(), local.y(), plan.y());
}

void FeatureSite::grow(const Eigen::Vector3d& localA, const Eigen::Vector3d& localB) {
  const Vec3 a = toWorld(localA), b = toWorld(localB);
  const Vec3 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  feature_.boundsMin = empty_ ? lo : Vec3(feature_.boundsMin.cwiseMin(lo));
  feature_.boundsMax = empty_ ? hi : Vec3(feature_.boundsMax.cwiseMax(hi));
  empty_ = false;
}

void FeatureSite::box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      const std::string& material) {
  const Vec3 a = toWorld(lo), b = toWorld(hi);
  const int m = palette_(material);
  builder_.box(a.cwiseMin(b), a.cwiseMax(b), m);
  grow(lo, hi);
}

void FeatureSite::stairs(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction,
                         double width, int steps, double rise, double tread,
                         const std::string& material) {
  const int m = palette_(material);
  builder_.stairs(toWorld(foot), turn(direction), width, steps, rise, tread, m);
  const Vec2 d = direction.normalized(), side(-d.y() * width / 2, d.x() * width / 2);
  const Vec2 end = Vec2(foot.x(), foot.z()) + d * (steps * tread);
  grow(Vec3(foot.x() + side.x(), foot.y(), foot.z() + side.y()),
       Vec3(end.x() - side.x(), foot.y() + steps * rise, end.y() - side.y()));
}

void FeatureSite::ramp(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction, double width,
                       double length, double height, const std::string& material) {
  const int m = palette_(material);
  builder_.ramp(toWorld(foot), turn(direction), width, length, height, m);
  const Vec2 d = direction.normalized(), side(-d.y() * width / 2, d.x() * width / 2);
  const Vec2 end = Vec2(foot.x(), foot.z()) + d * length;
  grow(Vec3(foot.x() + side.x(), foot.y(), foot.z() + side.y()),
       Vec3(end.x() - side.x(), foot.y() + height, end.y() - side.y()));
}

void FeatureSite::pillar(double x, double z, double y0, double y1, double radius,
                         const std::string& material) {
  const Vec3 at = toWorld(Vec3(x, 0, z));
  const int m = palette_(material);
  builder_.pillar(at.x(), at.z(), y0, y1, radius, kPillarSides, m);
  grow(Vec3(x - radius, y0, z - radius), Vec3(x + radius, y1, z + radius));
}

void FeatureSite::spawn(double x, double y, double z, double yawDeg, const std::string& note) {
  double yaw = std::fmod(yawDeg + 90.0 * quarterTurns_, 360.0);
  if (yaw < 0) yaw += 360.0;
  spawns_.push_back({toWorld(Vec3(x, y, z)), yaw, feature_.name, note});
}

}  // namespace gamecam::game
