// slideMove: collide-and-slide of the capsule along one motion, a skin away from the level.
#pragma once

#include <array>

#include "capsule_sweep.h"

namespace gamecam::game::detail {

/// How slideMove treats the surfaces it meets.
enum class SlideMode {
  Air,     ///< every surface is slid along as it is (jumping, falling, sliding down steep slopes)
  Ground,  ///< walkable surfaces are slid along (a ramp lifts the player); others are vertical
           ///< walls
  Flat,    ///< every surface is a vertical wall: the motion stays horizontal (raised step pass)
};

constexpr int kMaxSlideIterations = 4;

/// A vertical wall a slide ended against (its contact normal within 0.06 deg of horizontal).
struct WallContact {
  btVector3 normal{0, 0, 0};  ///< unit, horizontal, pointing away from the wall
  btScalar contactY = 0;      ///< height of the contact point on the wall, m
};

/// What slideMove did.
struct SlideResult {
  btVector3 feet{0, 0, 0};     ///< where the capsule's feet ended, m
  bool blockedByWall = false;  ///< a surface treated as a vertical wall took part of the motion
  btScalar lowestWallContactY = BT_LARGE_FLOAT;         ///< lowest contact point on such walls, m
  int numPlanes = 0;                                    ///< planes met, in order
  std::array<btVector3, kMaxSlideIterations> planes{};  ///< their unit normals as slid along
  int numWalls = 0;                                     ///< vertical walls among them
  std::array<WallContact, kMaxSlideIterations> walls{};
};

/// Moves the capsule from `feet` by `motion`: sweep to where the gap closes to the skin, remove
/// the rest of the motion's part into the contact plane (and into earlier planes, following
/// their crease), repeat up to kMaxSlideIterations times. `cosMaxSlope`: a contact normal with
/// y at least this is walkable (SlideMode::Ground).
SlideResult slideMove(const CapsuleSweep& sweep, const btVector3& feet, const btVector3& motion,
                      SlideMode mode, btScalar cosMaxSlope);

/// `motion` without its part into the plane of unit `normal`, leaning very slightly away from
/// it: a motion exactly along a surface the capsule is a skin from counts, after rounding, as
/// approaching it, and Bullet then reports a hit at once.
btVector3 slideAlong(const btVector3& motion, const btVector3& normal);

/// How far the capsule at `feet` moves along the unit `direction`, up to `length`, before its gap
/// to the level closes to the skin; the hit, if any, goes to `*hit`.
btScalar clearance(const CapsuleSweep& sweep, const btVector3& feet, const btVector3& direction,
                   btScalar length, SweepHit* hit);

}  // namespace gamecam::game::detail
