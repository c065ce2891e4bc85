// PlayerSettings: the tuning of the player's kinematic capsule (size, speeds, limits, stepping).
#pragma once

namespace gamecam::game {

/// Tuning of PlayerController. Units: metres, seconds, degrees. The defaults fit a
/// human-sized character in a metre-scaled level; each comment gives the typical range.
struct PlayerSettings {
  float radius = 0.35f;        ///< capsule radius, m (0.2 .. 0.6)
  float height = 1.8f;         ///< total capsule height, feet to crown, m (>= 2 radius; 1.5 .. 2)
  float walkSpeed = 5.0f;      ///< forward/backward speed at full stick, m/s (2 .. 8)
  float strafeSpeed = 4.0f;    ///< sideways speed at full stick, m/s (2 .. 8)
  float turnRate = 180.0f;     ///< yaw rate at full turn input, deg/s (90 .. 360)
  float lookRate = 90.0f;      ///< pitch rate at full look input, deg/s (45 .. 180)
  float maxPitchDeg = 89.0f;   ///< pitch is limited to [-max, max], deg (60 .. 89)
  float jumpSpeed = 5.5f;      ///< upward take-off speed, m/s (4 .. 8); apex v^2 / (2 g)
  float gravity = 9.81f;       ///< downward acceleration, m/s^2 (9.81 real; 15 .. 30 snappier)
  float maxFallSpeed = 50.0f;  ///< terminal falling speed, m/s (20 .. 60)
  float airAcceleration =
      20.0f;                   ///< airborne steering toward the stick's velocity, m/s^2 (0 .. 50)
  float stepHeight = 0.35f;    ///< highest step walked up without a jump, m (0.2 .. 0.5)
  float snapDistance = 0.35f;  ///< drop the feet follow down (stairs, ramps) before falling, m
                               ///< (0 .. stepHeight)
  float maxSlopeDeg = 45.0f;   ///< steepest walkable slope, deg (30 .. 60)
  float focusHeight = 1.2f;    ///< height above the feet of the point a camera frames, m (1 .. 1.7)
  float skinWidth = 0.005f;    ///< gap kept between the capsule and the level, m (0.001 .. 0.02)
  float fixedStep = 1.0f / 60.0f;  ///< the controller's own fixed time step, whatever dt, s
                                   ///< (1/240 .. 1/30)
  float maxFrameTime = 0.25f;      ///< a longer dt is clamped to this (a hitch slows the game), s
                                   ///< (0.1 .. 0.5)
  int collisionGroup = 1;          ///< Bullet filter group of the player's queries (1 = Default)
  int collisionMask = -1;          ///< Bullet filter mask: groups that block the player (-1 = All)
};

}  // namespace gamecam::game
