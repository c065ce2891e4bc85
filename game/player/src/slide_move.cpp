// slideMove: the collide-and-slide loop (sweep, stop at the skin, project onto contact planes).
#include "slide_move.h"

namespace gamecam::game::detail {
namespace {

constexpr btScalar kMinMotion = btScalar(1e-6);  // m: shorter motions are dropped
constexpr btScalar kPlaneTolerance = btScalar(1e-6);
constexpr btScalar kSlideBias = btScalar(1e-3);     // rad: how far a slide leans off its plane
constexpr btScalar kVerticalWall = btScalar(1e-3);  // |normal.y| below this: a vertical wall

btVector3 clipToPlane(const btVector3& v, const btVector3& n) {
  const btScalar into = v.dot(n);
  return into < 0 ? v - n * into : v;
}

}  // namespace

btVector3 slideAlong(const btVector3& motion, const btVector3& normal) {
  const btVector3 along = clipToPlane(motion, normal);
  return along + normal * (kSlideBias * along.length());
}

btScalar clearance(const CapsuleSweep& sweep, const btVector3& feet, const btVector3& direction,
                   btScalar length, SweepHit* hit) {
  *hit = sweep.sweep(feet, feet + direction * length);
  return hit->hit ? hit->fraction * length : length;
}

SlideResult slideMove(const CapsuleSweep& sweep, const btVector3& feet, const btVector3& motion,
                      SlideMode mode, btScalar cosMaxSlope) {
  SlideResult result;
  result.feet = feet;
  btVector3 remaining = motion;
  for (int iteration = 0; iteration < kMaxSlideIterations; ++iteration) {
    const btScalar length = remaining.length();
    if (length < kMinMotion) break;
    const SweepHit hit = sweep.sweep(result.feet, result.feet + remaining);
    if (!hit.hit) {
      result.feet += remaining;
      break;
    }
    result.feet += remaining * hit.fraction;
    remaining *= 1 - hit.fraction;
    btVector3 normal = hit.normal;
    const bool walkable = normal.y() >= cosMaxSlope;
    if (mode == SlideMode::Flat || (mode == SlideMode::Ground && !walkable)) {
      // A wall: slide along its vertical projection so the motion neither climbs nor sinks.
      result.blockedByWall = true;
      result.lowestWallContactY = btMin(result.lowestWallContactY, hit.point.y());
      if (btFabs(normal.y()) < kVerticalWall) {
        const btVector3 wall = btVector3(normal.x(), 0, normal.z()).normalized();
        result.walls[result.numWalls++] = WallContact{wall, hit.point.y()};
      }
      normal.setY(0);
      const btScalar horizontal = normal.length();
      if (horizontal < btScalar(1e-3)) break;  // a floor or ceiling met edge-on: stop here
      normal /= horizontal;
    }
    remaining = clipToPlane(remaining, normal);
    btVector3 away = normal;
    // Do not slide back into a plane met before: follow the crease of the two, or stop.
    for (int i = 0; i < result.numPlanes; ++i) {
      const btVector3& earlier = result.planes[i];
      if (remaining.dot(earlier) >= -kPlaneTolerance) continue;
      btVector3 crease = earlier.cross(normal);
      const btScalar creaseLength = crease.length();
      if (creaseLength < btScalar(1e-4)) {
        remaining.setZero();
        break;
      }
      crease /= creaseLength;
      remaining = crease * crease.dot(remaining);
      away += earlier;
      for (int j = 0; j < result.numPlanes; ++j) {
        if (j != i && remaining.dot(result.planes[j]) < -kPlaneTolerance) remaining.setZero();
      }
      break;
    }
    // Lean the slide very slightly away from the contact: a motion exactly along a surface the
    // capsule is a skin from counts, after rounding, as approaching it, and Bullet then reports
    // a hit at once.
    remaining += away * (kSlideBias * remaining.length());
    result.planes[result.numPlanes++] = normal;
  }
  return result;
}

}  // namespace gamecam::game::detail
