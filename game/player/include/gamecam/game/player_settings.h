// PlayerSettings: the tuning of the player's kinematic capsule (size, speeds, limits, stepping).
#pragma once

namespace gamecam::game {

/// Tuning of PlayerController. Units: metres, seconds, degrees. The defaults fit a
/// human-sized character in a metre-scaled level; each comment gives the typical range.
struct PlayerSettings {
  /// Capsule radius, m (0.2 .. 0.6).
  float radius = 0.35f;
  /// Total capsule height, feet to crown, m (>= 2 radius; 1.5 .. 2).
  float height = 1.8f;
  /// Speed at full stick forward or back, along the ground, m/s (2 .. 8).
  float walkSpeed = 5.0f;
  /// Speed at full stick sideways, m/s (2 .. 8).
  float strafeSpeed = 4.0f;
  /// Yaw rate at full turn input, deg/s (90 .. 360).
  float turnRate = 180.0f;
  /// Pitch rate at full look input, deg/s (45 .. 180).
  float lookRate = 90.0f;
  /// Pitch is limited to [-maxPitchDeg, maxPitchDeg], deg (60 .. 89).
  float maxPitchDeg = 89.0f;
  /// Upward take-off speed of a jump, m/s (4 .. 8); the apex is jumpSpeed^2 / (2 gravity).
  float jumpSpeed = 5.5f;
  /// Downward acceleration, m/s^2 (9.81 real; 15 .. 30 for snappier jumps).
  float gravity = 9.81f;
  /// Terminal falling speed, m/s (20 .. 60).
  float maxFallSpeed = 50.0f;
  /// Airborne steering toward the stick's velocity while it is deflected (released: momentum
  /// is kept), m/s^2 (0 = none .. 50).
  float airAcceleration = 20.0f;
  /// Highest step walked up without a jump, m (0.2 .. 0.5).
  float stepHeight = 0.35f;
  /// Drop the feet follow down stairs and ramps before the player falls instead, m
  /// (0 .. stepHeight).
  float snapDistance = 0.35f;
  /// Steepest walkable slope, deg (30 .. 60); steeper ground is a wall, and slid down.
  float maxSlopeDeg = 45.0f;
  /// Height above the feet of the point a camera frames, m (1 .. 1.7).
  float focusHeight = 1.2f;
  /// Gap kept between the capsule and the level, m (0.002 .. 0.02); Bullet's sweeps stop within
  /// 1 mm of it.
  float skinWidth = 0.005f;
  /// The controller's own fixed time step, used whatever dt the game updates with, s
  /// (1/240 .. 1/30).
  float fixedStep = 1.0f / 60.0f;
  /// A longer dt is clamped to this (a hitch slows the game instead of jumping it), s
  /// (0.1 .. 0.5).
  float maxFrameTime = 0.25f;
  /// Bullet filter group of the player's queries (1 = btBroadphaseProxy::DefaultFilter).
  int collisionGroup = 1;
  /// Bullet filter mask: the groups that block the player (-1 = AllFilter).
  int collisionMask = -1;
};

}  // namespace gamecam::game
