// GameCamera: a reusable game camera with first-person, third-person and
// isometric modes, driven by springs toward the active mode's desired pose and
// integrated with leap-frog, so it never jumps (Ruhl, "Reusable Game Camera for
// 3D Environments", chapters 3-4, with the printed errata fixed as camera/MODEL.md states).
// Units: metres, seconds, degrees. +Y up, right-handed, yaw 0 looks along +X.
//
// The camera knows no geometry. After each update() it publishes a ray and a
// bounding sphere; the game tests them against its own world and reports the
// results before the next update(), which consumes each report once:
//
//   camera.update(dt, playerFocus, playerLookDir, pad);
//   Ray ray = camera.intersectionRay();
//   if (ray.maxT > 0) if (auto t = world.castRay(ray)) camera.setRayCastParameter(*t);
//   BoundingSphere s = camera.boundingSphere();
//   if (auto hit = world.sphereContacts(s)) camera.setCollisionParameter(hit->avg, hit->at);
//   draw(camera.viewMatrix(), camera.projectionMatrix());
//
// A game selects the strategies the camera runs with setAvoidance() (default: the thesis's ray
// and sphere); the camera publishes their queries only, so the game can answer whatever is
// published. The swept-sphere line of sight (Avoidance::LineOfSight, beyond the thesis) asks the
// game to sweep four spheres (the desired line, the camera's own line, the player's predicted
// path and the look-ahead line) and to report every sweep every frame, hit or not:
//
//   for (SweepKind k : {SweepKind::Desired, SweepKind::Current, SweepKind::Ahead,
//                       SweepKind::Path}) {
//     SphereSweep s = camera.sphereSweep(k);
//     camera.setSweepResult(k, world.firstContactDistance(s));  // |to - from| when clear
//   }
//
// A contact of the desired or look-ahead sweep limits the desired distance at once; it is
// released after releaseDelay at releaseRate (hysteresis). The camera's distance follows the
// limit with a fast spring of bounded acceleration (no cut), started early by the look-ahead.
// A contact of the current-position sweep clamps the camera, after the next integration, into
// the free part of its line of sight to the player, so it is neither occluded nor inside
// geometry. With no sweep reported the camera behaves exactly as the thesis's.
//
// Implemented: the three control routines (3.4), pad controls per second with
// clamps (A.2.5), the servo with the yaw tie-break on the player's turn
// direction (3.5.1), leap-frog with velocity friction, fixed sub-steps and a
// dt cap (3.5.2), the first update placing the camera at its desired pose,
// third-person and isometric ray corrections (4.4, 4.8, with a margin), the
// bounding sphere and penalty force (4.12-4.13), and the swept-sphere line of sight
// (src/line_of_sight.h). update() allocates nothing.
#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "gamecam/camera_settings.h"
#include "gamecam/camera_types.h"

namespace gamecam {

namespace detail {
class CameraCore;
}

class GameCamera {
 public:
  explicit GameCamera(const CameraSettings& settings = CameraSettings{});
  ~GameCamera();
  GameCamera(const GameCamera& other);
  GameCamera& operator=(const GameCamera& other);
  GameCamera(GameCamera&& other) noexcept;
  GameCamera& operator=(GameCamera&& other) noexcept;

  /// Sets the projection: aspect = width / height, vertical field of view in degrees
  /// (thesis: initialize(800/600, 50)). Invalid values are rejected and counted.
  void initialize(float aspectRatio, float fovYDeg);

  /// Advances the camera by `elapsedSeconds` toward the active mode's desired pose.
  /// `playerPosition`: the point the camera frames (e.g. the player's chest), metres.
  /// `playerOrientation`: the player's look direction (any length > 0).
  /// The first update places the camera at its desired pose. dt <= 0 or non-finite:
  /// the update is ignored and counted; dt > maxElapsed is capped.
  void update(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
              const Eigen::Vector3f& playerOrientation, const PadInput& pad);

  CamMode mode() const;
  /// Changes the control routine; the servo drives the camera there smoothly.
  void setMode(CamMode mode);
  /// Third-person camera elevation above the player's horizontal plane, degrees.
  float tpcAngle() const;
  void setTpcAngle(float deg);
  /// Third-person distance from the player, metres.
  float tpcDistance() const;
  void setTpcDistance(float metres);
  /// First-person offset from the player position in the player's frame
  /// (x forward, y up, z right), metres. Default (0, 1.5, 0).
  Eigen::Vector3f fpcOffset() const;
  void setFpcOffset(const Eigen::Vector3f& offset);
  /// Isometric distance from the player along the look direction, metres.
  float icDistance() const;
  void setIcDistance(float metres);
  /// Isometric look direction (normalised on set). Default (-1, -1, -1).
  Eigen::Vector3f icLookDir() const;
  void setIcLookDir(const Eigen::Vector3f& dir);

  /// The avoidance strategies the camera runs (default Avoidance::Thesis: ray and sphere). It
  /// publishes the queries of these only; the others have nothing to test.
  Avoidance avoidance() const;
  void setAvoidance(Avoidance strategies);

  /// OpenGL look-at view matrix of the current pose (camera looks down its -Z).
  const Eigen::Matrix4f& viewMatrix() const;
  /// OpenGL perspective projection, clip depth [-1, 1].
  const Eigen::Matrix4f& projectionMatrix() const;

  /// The ray to cast after update(); maxT == 0 means nothing to test (first person, or
  /// Avoidance::Ray not selected).
  Ray intersectionRay() const;
  /// Reports the first hit of intersectionRay() at parameter t (metres); t <= 0: no hit.
  void setRayCastParameter(float t);
  /// The camera's bounding sphere (centre = current position); radius 0 when
  /// Avoidance::Sphere is not selected.
  BoundingSphere boundingSphere() const;
  /// Reports a collision of the bounding sphere: the mean of the nearest points of the
  /// contacting faces and the sphere centre (sub-step position) where it was found.
  void setCollisionParameter(const Eigen::Vector3f& avgCollisionPoint,
                             const Eigen::Vector3f& substepPosition);

  /// The sphere sweep `which` to test after update() (Avoidance::LineOfSight; radius 0 when it
  /// is not selected). SweepKind::Desired runs from the player's focus to the uncorrected
  /// desired position, SweepKind::Current from the focus to the camera's predicted next position
  /// (one more update of the last dt towards the desired position, then sweepLookAhead further
  /// along the velocity), SweepKind::Path from the focus to where it will be in lookAheadTime and
  /// SweepKind::Ahead from there (as far as the last Path report was free) to where the desired
  /// position will be. Radii: sweepRadius (clampRadius for Current). A sweep whose from == to or
  /// radius == 0 has nothing to test.
  SphereSweep sphereSweep(SweepKind which) const;
  /// Reports the sweep `which`: the distance from its `from` to the sphere's centre where the
  /// sphere first touches geometry, metres (0 when it touches at the start); any value >= the
  /// sweep's length (e.g. the length) means no contact. Report every sweep every frame, hit or
  /// not: the next update limits the desired distance and clamps the camera with them; an
  /// update that received none runs the thesis's model unchanged. Negative or non-finite
  /// distances are rejected and counted.
  void setSweepResult(SweepKind which, float contactDistance);
  /// The same with the surface normal at the contact (SweepKind::Motion uses it: the guard keeps
  /// the camera on the free side of the contact's plane; zero: unknown).
  void setSweepResult(SweepKind which, float contactDistance, const Eigen::Vector3f& normal);
  /// The limit the desired sweeps currently put on the distance from the player to the
  /// desired position, metres; +infinity when there is none.
  float lineOfSightLimit() const;

  /// The view probes to test after update() (Avoidance::ViewpointSearch; none in first person
  /// or when it is not selected): candidate viewpoints around the player, a few each update.
  int viewProbeCount() const;
  /// Probe `index` in [0, viewProbeCount()).
  const ViewProbe& viewProbe(int index) const;
  /// Reports probe `index`: the sweep's first-contact distance as for setSweepResult() (the
  /// length when clear), and bit i of `blockedTargets` set when the segment from where the
  /// sphere stopped to target i hits geometry. Report every probe every update; the next update
  /// scores the candidates with them. A bad index or distance is rejected and counted.
  void setViewProbeResult(int index, float contactDistance, std::uint32_t blockedTargets);
  /// What the viewpoint search is doing (inactive when not selected or in first person).
  ViewpointStatus viewpointStatus() const;

  /// The current 5 degrees of freedom.
  CameraPose pose() const;
  /// The pose the camera is being driven to, after the corrections.
  CameraPose desiredPose() const;
  /// The current rates of change.
  CameraVelocity velocity() const;
  /// A cut: places the camera at its desired pose with zero velocity.
  void snapToDesired();

  const CameraSettings& settings() const;
  /// Replaces the tuning; invalid (non-finite, non-positive where a positive is needed)
  /// settings are rejected as a whole and counted.
  void setSettings(const CameraSettings& settings);
  const CameraDiagnostics& diagnostics() const;
  bool initialized() const;

 private:
  std::unique_ptr<detail::CameraCore> core_;  // the pipeline and its state (camera/src)
};

}  // namespace gamecam
