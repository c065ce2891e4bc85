// CapsuleSweep: the Bullet queries the player makes (capsule sweeps and rays), in feet coordinates.
#pragma once

#include <btBulletCollisionCommon.h>

namespace gamecam::game::detail {

/// The first contact of a capsule sweep.
struct SweepHit {
  bool hit = false;           ///< false: the whole motion is free
  btScalar fraction = 1;      ///< of the motion at first contact, [0, 1]
  btVector3 normal{0, 0, 0};  ///< unit contact normal, from the geometry toward the capsule
  btVector3 point{0, 0, 0};   ///< contact point on the geometry, m (world)
};

/// The first hit of a ray.
struct RayHit {
  bool hit = false;           ///< false: nothing between the ends
  btVector3 normal{0, 0, 0};  ///< unit surface normal facing the ray's start
  btVector3 point{0, 0, 0};   ///< hit point, m (world)
};

/// Sweeps an upright capsule (Y axis) through a btCollisionWorld, addressed by the capsule's
/// bottom point ("feet"), stopping a skin short of the geometry: Bullet's conservative
/// advancement is run with a negative allowed penetration of -skin, so the capsule never has to
/// touch (touching contacts are slow and give poor normals in GJK). Objects without contact
/// response (triggers) and objects outside the filter mask are ignored. Const and
/// allocation-free per query.
class CapsuleSweep {
 public:
  /// `radius` > 0, `height` >= 2 radius: the capsule's size, m; `skin` > 0: the gap kept, m.
  /// `world` must outlive this.
  CapsuleSweep(const btCollisionWorld& world, btScalar radius, btScalar height, btScalar skin,
               int group, int mask);

  /// Where the capsule moved without rotation from `fromFeet` to `toFeet` first comes within the
  /// skin of the geometry (within skin + 1 mm: Bullet's tolerance). A motion that starts inside
  /// the skin hits at once unless it moves away from the closest geometry.
  SweepHit sweep(const btVector3& fromFeet, const btVector3& toFeet) const;
  /// First surface the ray from `from` to `to` meets.
  RayHit ray(const btVector3& from, const btVector3& to) const;

  btScalar radius() const { return radius_; }  ///< m

 private:
  const btCollisionWorld& world_;
  btCapsuleShape shape_;
  btScalar radius_;
  btScalar skin_;
  btVector3 feetToCenter_;
  int group_;
  int mask_;
};

}  // namespace gamecam::game::detail
