// CapsuleMotion: one fixed step of the kinematic capsule (walk, step up, snap down, fall, land).
#pragma once

#include <array>

#include <gamecam/game/player_settings.h>

#include "capsule_sweep.h"
#include "slide_move.h"

namespace gamecam::game::detail {

/// The player's body: feet position, velocity and ground contact, advanced one internal step at
/// a time against the world. Knows nothing of input, yaw or frame rate.
class CapsuleMotion {
 public:
  /// `settings` must be valid (PlayerController checks them). `world` must outlive this.
  CapsuleMotion(const btCollisionWorld& world, const PlayerSettings& settings);

  /// Puts the feet at `feet`, stops all motion, then settles: lifts the capsule out of a floor it
  /// touches or sinks into by less than stepHeight and stands it on walkable ground found within
  /// stepHeight below; otherwise it is left where it was, airborne.
  void place(const btVector3& feet);

  /// Advances `h` seconds. `wishVelocity`: the horizontal velocity the stick asks for, m/s.
  /// `jump`: start a jump now if standing.
  void step(btScalar h, const btVector3& wishVelocity, bool jump);

  const btVector3& feet() const { return feet_; }  ///< m
  bool onGround() const { return onGround_; }

 private:
  void stepGround(btScalar h, const btVector3& wishVelocity);
  void stepAir(btScalar h, const btVector3& wishVelocity);
  /// Walks by `motion` (along the ground) from the current feet; true when the result already
  /// stands on ground (a step up landed, groundNormal_ set), false when it needs snapDown().
  bool walk(const btVector3& motion, btVector3* feet);
  /// Tries the motion raised by up to stepHeight, then lowered onto the step; false if no step.
  bool stepUp(const btVector3& start, const btVector3& motion, btVector3* feet,
              btVector3* groundNormal) const;
  /// Whether the capsule at `feet` still stands a skin from `wall` (a ray from its axis).
  bool stillTouches(const btVector3& feet, const WallContact& wall) const;
  /// Follows the ground down from `feet` by up to `distance`; sets feet_ and onGround_.
  void snapDown(const btVector3& feet, btScalar distance);
  /// Whether `feet` already rest a skin above walkable ground, and its normal (checked with a
  /// ray: the cheap answer while walking; a downward sweep gives the same within Bullet's
  /// tolerance).
  bool restsOnGround(const btVector3& feet, btVector3* normal) const;
  /// Whether a downward sweep's contact can carry the player: a walkable contact normal, or the
  /// rim of a walkable face (a step's or ledge's edge under the rounded bottom); and the
  /// normal of the face it stands on.
  bool supports(const SweepHit& hit, const btVector3& feetAtContact, btVector3* faceNormal) const;

  CapsuleSweep sweep_;
  PlayerSettings settings_;
  btScalar cosMaxSlope_;
  btScalar tanMaxSlope_;
  btVector3 feet_{0, 0, 0};
  btVector3 velocity_{0, 0, 0};      // internal: horizontal steering and vertical speed, m/s
  btVector3 groundNormal_{0, 1, 0};  // of the face stood on (valid while onGround_)
  // Vertical walls the last step ended against. Walking on into them, the next step checks
  // each with a ray and takes the motion into it off first: a sweep that starts against a
  // wall and runs into it costs several times as much as one along it.
  std::array<WallContact, 2> knownWalls_{};
  int numKnownWalls_ = 0;
  bool onGround_ = false;
};

}  // namespace gamecam::game::detail
