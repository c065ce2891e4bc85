// Plain value types of the camera's interface: modes, the avoidance strategies, pad input,
// the query shapes the camera publishes (ray, sphere, sphere sweeps), poses and diagnostics.
// Units: metres, seconds, degrees.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace gamecam {

/// The three control routines (thesis ch. 3.4). The camera runs one at a time;
/// switching is smooth because the servo drives the change.
enum class CamMode { FirstPerson, ThirdPerson, Isometric };
constexpr int kNumModes = 3;

/// The avoidance strategies a GameCamera runs, combinable with |. The camera publishes the
/// queries of the selected strategies only (the others have nothing to test).
enum class Avoidance : unsigned {
  None = 0,
  Ray = 1u << 0,          ///< the thesis's ray correction (camera_settings.h: RaySettings)
  Sphere = 1u << 1,       ///< the thesis's bounding sphere and penalty force (SphereSettings)
  LineOfSight = 1u << 2,  ///< swept spheres: distance limit, pull-in, clamp (LineOfSightSettings)
  ViewpointSearch = 1u << 3,  ///< candidate viewpoints around the player, probed by the game;
                              ///< the camera moves to a good shot (ViewpointSearchSettings)
  Guard = 1u << 4,  ///< the camera's own motion is swept and stopped at contact, sliding along
                    ///< it (GuardSettings); replaces the line of sight's clamp
  Thesis = Ray | Sphere,                          ///< the thesis's "ray and sphere" (the default)
  Smart = LineOfSight | ViewpointSearch | Guard,  ///< the search, the line of sight's pull-in
                                                  ///< and the guard
};

constexpr Avoidance operator|(Avoidance a, Avoidance b) {
  return static_cast<Avoidance>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
/// Whether `set` includes every strategy of `strategy`.
constexpr bool includes(Avoidance set, Avoidance strategy) {
  return (static_cast<unsigned>(set) & static_cast<unsigned>(strategy)) ==
         static_cast<unsigned>(strategy);
}

/// What the camera reads of a game pad. Each stick axis in [-1, 1], y up.
struct PadInput {
  Eigen::Vector2f leftStick{0, 0};   ///< unused by the camera, kept for symmetry with a pad
  Eigen::Vector2f rightStick{0, 0};  ///< y: third-person angle (up lowers the camera)
  bool dpadUp = false;               ///< zoom in (TPC and IC distance shrinks)
  bool dpadDown = false;             ///< zoom out
  bool dpadLeft = false;
  bool dpadRight = false;
};

/// A ray the game should cast against its geometry after update().
struct Ray {
  Eigen::Vector3f position{0, 0, 0};   ///< start point, metres
  Eigen::Vector3f direction{1, 0, 0};  ///< unit length
  float maxT = 0.0f;                   ///< metres; 0: nothing to test (first person)
};

/// The camera's bounding sphere, centred on its current position.
struct BoundingSphere {
  Eigen::Vector3f center{0, 0, 0};  ///< metres
  float radius = 0.0f;              ///< metres
};

/// The sphere sweeps the camera publishes after update(): four for the line of sight
/// (Avoidance::LineOfSight), one for the guard (Avoidance::Guard). Answer each with
/// GameCamera::setSweepResult(); one with radius 0 has nothing to test.
enum class SweepKind {
  Desired,  ///< from the player's focus to the uncorrected desired position
  Current,  ///< from the player's focus to the camera's predicted next position
  Ahead,    ///< look-ahead: from where the player's focus will be in lookAheadTime (as far
            ///< as the last Path report proved free) to where the desired position will be
            ///< then (both extrapolated from their velocities)
  Path,     ///< the focus's predicted path: from the player's focus to where it will be in
            ///< lookAheadTime; where it is blocked the player will stop, so the look-ahead
            ///< starts no further
  Motion,   ///< the camera's own motion (Avoidance::Guard): from where it is past where it
            ///< will be after the next update, radius guard.radius (0.2 m); report the contact
            ///< normal too (out of the surface, towards the side the sphere came from; at a start
            ///< contact away from the geometry touched): the camera does not cross that plane
};
constexpr int kNumSweeps = 5;

/// A sphere the game should sweep against its geometry after update(): from `from` to `to`
/// with radius `radius`, reporting the distance from `from` at which the moving sphere's
/// centre is when the sphere first touches geometry.
struct SphereSweep {
  Eigen::Vector3f from{0, 0, 0};  ///< start of the centre's path (the player's focus), metres
  Eigen::Vector3f to{0, 0, 0};    ///< end of the centre's path, metres; == from: nothing to test
  float radius = 0.0f;            ///< metres; 0: nothing to test
};

/// The most view probes the camera publishes in one update (GameCamera::viewProbeCount()): a
/// path probe, a lead probe and up to ViewpointSearchSettings::probesPerUpdate candidates, and
/// while the camera goes back along the player's trail a trail probe.
constexpr int kMaxViewProbes = 7;
/// The most sight targets of one view probe (the capacity of ViewProbe::targets and of the bits a
/// report uses; the camera asks about 7 points on the player today, and 0 for a path probe).
constexpr int kMaxProbeTargets = 8;

/// A question the viewpoint search asks the game after update() (Avoidance::ViewpointSearch):
/// can a camera stand at `to`, and what of the player would it see from there? Sweep a sphere of
/// `radius` from `from` to `to` as for a SphereSweep (the first-contact distance t of its centre,
/// metres; 0 touching at the start; |to - from| when clear); then, from where the centre stopped,
/// from + (to - from) t / |to - from| (`to` when clear), test the segment to each of the first
/// `targetCount` `targets` against the level's geometry (not the player's own body). Report t
/// and the blocked segments as bits with GameCamera::setViewProbeResult(). The camera publishes
/// four kinds, all answered alike: a path probe (from the player's focus along its velocity, no
/// targets: where the player will stop), a lead probe (the way just ahead of a swinging camera),
/// candidate viewpoints (from where the focus will be shortly, at the user's distance) and,
/// while the camera is held behind geometry, a trail probe (from the camera to a point of the
/// player's trail, no targets: can the camera go there).
struct ViewProbe {
  Eigen::Vector3f from{0, 0, 0};  ///< metres, the player's focus (now or predicted; the camera
                                  ///< for a trail probe)
  Eigen::Vector3f to{0, 0, 0};    ///< metres, the candidate camera position (or the path's end)
  float radius = 0.0f;            ///< metres (search.probeRadius, 0.3); 0: nothing to test
  int targetCount = 0;            ///< 0 .. kMaxProbeTargets; bit i of the report is targets[i]
  Eigen::Vector3f targets[kMaxProbeTargets];  ///< metres, on the player: feet, three points on
                                              ///< the axis, crown, the two silhouette edges
};

/// What the viewpoint search is doing, for HUDs and tests (GameCamera::viewpointStatus()).
struct ViewpointStatus {
  bool active = false;        ///< the search runs (third person or isometric, selected)
  bool userViewpoint = true;  ///< the camera is driven to the user's own viewpoint
  float yawOffsetDeg = 0.0f;  ///< the chosen viewpoint's heading around the player, relative to
                              ///< the user's, degrees (positive: counter-clockwise seen from
                              ///< above)
  float elevationDeg = 0.0f;  ///< the chosen viewpoint's elevation above the focus, degrees
  float elevationOffsetDeg = 0.0f;  ///< relative to the user's, degrees
  bool goodShot = true;             ///< the chosen viewpoint is expected to give a good shot
                                    ///< (seen, framed, not inside the player; as judged before
                                    ///< this update's choice)
  float distance = 0.0f;            ///< m, the planned distance from the focus
};

/// The 5 degrees of freedom: position, yaw (heading around +Y, 0 looks along +X,
/// unbounded: it accumulates whole turns), pitch (positive looks up).
struct CameraPose {
  Eigen::Vector3f position{0, 0, 0};  ///< metres
  float yawDeg = 0.0f;                ///< degrees, unbounded
  float pitchDeg = 0.0f;              ///< degrees, [-89.9, 89.9]
};

/// Rates of change of the 5 degrees of freedom.
struct CameraVelocity {
  Eigen::Vector3f linear{0, 0, 0};  ///< m/s
  float yawDegPerSec = 0.0f;        ///< deg/s
  float pitchDegPerSec = 0.0f;      ///< deg/s
};

/// Counters of input the camera refused or adjusted. Bad input never aborts and
/// never poisons the state: the last valid value is kept and the event counted.
struct CameraDiagnostics {
  std::uint64_t rejectedInputs = 0;  ///< non-finite or invalid values ignored (NaN, inf, dt <= 0,
                                     ///< zero orientation, zero look direction, ...)
  std::uint64_t clampedInputs = 0;   ///< out-of-range values clamped (stick beyond [-1, 1], ...)
  std::uint64_t cappedUpdates = 0;   ///< updates whose elapsed time exceeded maxElapsed
  std::uint64_t ignoredReports = 0;  ///< valid reports with nothing to act on (t >= maxT, first
                                     ///< person, a report for the previous mode's ray or
                                     ///< desired sweep, a report for an empty sweep)
  std::uint64_t lineOfSightClamps = 0;  ///< updates in which the camera was moved into the space
                                        ///< its reported sweeps proved free (onto the free part
                                        ///< of its line of sight)
  std::uint64_t lineOfSightCuts = 0;    ///< of those, the clamps that moved it farther than
                                        ///< kCutDistance (5 cm): a visible cut, the line of
                                        ///< sight blocked too suddenly for the pull-in
  std::uint64_t guardContacts = 0;      ///< updates in which the guard kept the camera on the
                                        ///< free side of a reported contact
};

/// A line-of-sight clamp moving the camera farther than this in one update counts as a cut, m.
constexpr float kCutDistance = 0.05f;

}  // namespace gamecam
