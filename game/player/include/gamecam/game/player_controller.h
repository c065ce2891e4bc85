// PlayerController: a deterministic kinematic capsule that walks, jumps and falls in Bullet.
#pragma once

#include <memory>

#include <Eigen/Core>

#include <gamecam/game/player_input.h>
#include <gamecam/game/player_settings.h>

class btCollisionWorld;

namespace gamecam::game {

namespace detail {
class CapsuleMotion;
}

/// The player: a capsule moved by Bullet sweeps (btCollisionWorld::convexSweepTest) against
/// the level's static geometry. It is not added to the world. It slides along walls, walks up
/// steps up to PlayerSettings::stepHeight and slopes up to maxSlopeDeg, follows the ground down
/// stairs and ramps, falls off ledges under gravity and jumps. Walking moves along the ground's
/// plane at the stick's speed; steeper ground is a wall and, landed on, is slid down. Standing
/// still keeps the feet exactly in place and makes no query: the level is taken to be static
/// (after changing it, teleport() re-settles the player).
///
/// Conventions: +Y up, right-handed, metres, seconds, degrees. Yaw h looks along
/// (cos h, 0, sin h): yaw 0 looks along +X, yaw 90 along +Z; turning right increases yaw.
/// Pitch p is positive looking up, limited to +-maxPitchDeg.
///
/// The motion runs on its own fixed time step (PlayerSettings::fixedStep), whatever dt the game
/// updates with: update(dt) runs the steps that end at or just after the frame's time and
/// reports the position interpolated to that time. So 30, 60 and 144 Hz give the same path
/// (exactly the same where the frame times fall on step times), and the same sequence of
/// (dt, input) gives bit-identical results run after run. Allocates nothing per update.
class PlayerController {
 public:
  /// Places the player with its feet at `feetPosition` (settled onto a floor within stepHeight
  /// below or slightly inside it) looking along yaw `yawDeg`, pitch 0. `world` must outlive the
  /// controller. Throws std::invalid_argument naming the field when a setting or the start is
  /// out of range or not finite.
  PlayerController(btCollisionWorld& world, const PlayerSettings& settings,
                   const Eigen::Vector3f& feetPosition, float yawDeg);
  ~PlayerController();
  PlayerController(const PlayerController&) = delete;
  PlayerController& operator=(const PlayerController&) = delete;

  /// Advances `dt` seconds (non-finite or <= 0: ignored; > maxFrameTime: clamped) with the input
  /// held for the whole interval. A jump starts on the next internal step after `input.jump`
  /// became true, if the player stands then.
  void update(float dt, const PlayerInput& input);

  /// Moves the feet to `feetPosition` and the yaw to `yawDeg` (settling as the constructor does),
  /// stops all motion and keeps the pitch. Ignored when a value is not finite.
  void teleport(const Eigen::Vector3f& feetPosition, float yawDeg);

  /// Bottom of the capsule at the time of the last update, m (world). While standing it hovers
  /// about skinWidth above the floor.
  Eigen::Vector3f feetPosition() const;
  /// The point a camera frames: focusHeight above the feet, m (world).
  Eigen::Vector3f focusPoint() const;
  /// Heading, deg; unbounded (accumulates past +-360).
  float yawDeg() const;
  /// Look pitch, deg, in [-maxPitchDeg, maxPitchDeg]; positive looks up.
  float pitchDeg() const;
  /// Unit look vector (cos p cos h, sin p, cos p sin h).
  Eigen::Vector3f orientation() const;
  /// Mean velocity over the last update (displacement / dt), m/s; zero after a teleport.
  Eigen::Vector3f velocity() const;
  /// True when the player stands on walkable ground (and can jump), as of the latest step.
  bool onGround() const;
  /// The settings in use.
  const PlayerSettings& settings() const { return settings_; }

 private:
  PlayerSettings settings_;
  std::unique_ptr<detail::CapsuleMotion> motion_;
  double yawDeg_ = 0.0;  // at the time of the last update
  float pitchDeg_ = 0.0f;
  double aheadSeconds_ = 0.0;  // how far the latest step ends after the last update, [0, step)
  Eigen::Vector3f previousFeet_{0.0f, 0.0f, 0.0f};  // at the step before the latest
  Eigen::Vector3f shownFeet_{0.0f, 0.0f, 0.0f};     // interpolated to the last update's time
  Eigen::Vector3f velocity_{0.0f, 0.0f, 0.0f};
  bool jumpHeld_ = false;
  bool jumpPending_ = false;
};

}  // namespace gamecam::game
