// FeatureSite: where one feature of a random level is built. The feature draws its plan in
// local coordinates (x, z in [-half, half], y up, metres); the site turns that plan by a whole
// number of quarter turns about the cell's centre (exact: no sines), builds the primitives,
// and records the feature's bounds and spawn points.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <gamecam/levelgen/level_builder.h>
#include <gamecam/levelgen/palette.h>
#include <gamecam/levelgen/random_level.h>
#include <gamecam/levelgen/seeded_random.h>

namespace gamecam::game {

/// One cell's feature under construction; see the file comment.
class FeatureSite {
 public:
  /// `centre` (x, z) of the cell, m; `quarterTurns` 0..3 (one takes local +X to world +Z,
  /// i.e. adds 90 deg of yaw); `half`: m, the plan's half extent. Starts the feature's object.
  FeatureSite(LevelBuilder& builder, Palette& palette, SeededRandom& random,
              const Eigen::Vector2d& centre, int quarterTurns, double half, Feature& feature,
              std::vector<SpawnPoint>& spawns);

  double half() const { return half_; }  ///< m, the plan is [-half, half] in x and z
  SeededRandom& random() { return random_; }
  /// A random whole number of centimetres in [lo, hi], metres.
  double cm(double lo, double hi) { return random_.centimetres(lo, hi); }
  Feature& feature() { return feature_; }

  /// Local axis-aligned box [lo, hi].
  void box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::string& material);
  /// LevelBuilder::stairs in local coordinates.
  void stairs(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction, double width,
              int steps, double rise, double tread, const std::string& material);
  /// LevelBuilder::ramp in local coordinates.
  void ramp(const Eigen::Vector3d& foot, const Eigen::Vector2d& direction, double width,
            double length, double height, const std::string& material);
  /// LevelBuilder::pillar (12 sides) in local coordinates.
  void pillar(double x, double z, double y0, double y1, double radius, const std::string& material);
  /// A spawn point at local feet (x, y, z) looking along local yaw `yawDeg`.
  void spawn(double x, double y, double z, double yawDeg, const std::string& note);

 private:
  Eigen::Vector2d turn(const Eigen::Vector2d& v) const;  // the quarter turns only
  Eigen::Vector3d toWorld(const Eigen::Vector3d& local) const;
  void grow(const Eigen::Vector3d& localA, const Eigen::Vector3d& localB);

  LevelBuilder& builder_;
  Palette& palette_;
  SeededRandom& random_;
  Eigen::Vector2d centre_;
  int quarterTurns_;
  double half_;
  Feature& feature_;
  std::vector<SpawnPoint>& spawns_;
  bool empty_ = true;
};

}  // namespace gamecam::game
