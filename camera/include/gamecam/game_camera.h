// GameCamera: a reusable game camera with first-person, third-person and
// isometric modes, driven by springs toward the active mode's desired pose and
// integrated with leap-frog, so it never jumps (Ruhl, "Reusable Game Camera for
// 3D Environments", chapters 3-4, with the printed errata fixed as camera/MODEL.md states).
// Units: metres, seconds, degrees. +Y up, right-handed, yaw 0 looks along +X.
//
// The camera knows no geometry and looks nothing up: it only asks. After each update() it
// publishes the queries of the avoidance strategies selected with setAvoidance() (default: the
// thesis's ray and sphere); the game tests them against its own world and reports the results
// before the next update(), which consumes each report once:
//
//   camera.update(dt, playerFocus, playerLookDir, pad);
//   Ray ray = camera.intersectionRay();
//   if (ray.maxT > 0) if (auto t = world.castRay(ray)) camera.setRayCastParameter(*t);
//   BoundingSphere s = camera.boundingSphere();
//   if (auto hit = world.sphereContacts(s)) camera.setCollisionParameter(hit->avg, hit->at);
//   draw(camera.viewMatrix(), camera.projectionMatrix());
//
// Beyond the thesis the camera asks for sphere sweeps (Avoidance::LineOfSight: the desired line,
// the camera's own line, the player's predicted path and the look-ahead line; Avoidance::Guard:
// the camera's own motion) and view probes (Avoidance::ViewpointSearch: candidate viewpoints
// around the player). Avoidance::Smart, all three, asks this every update; answer every query
// that has something to test, hit or not:
//
//   for (SweepKind k : {SweepKind::Desired, SweepKind::Current, SweepKind::Ahead,
//                       SweepKind::Path, SweepKind::Motion}) {
//     SphereSweep s = camera.sphereSweep(k);
//     if (s.radius <= 0 || s.from == s.to) continue;           // not asked this update
//     float length = (s.to - s.from).norm();
//     auto hit = world.sweepSphere(s.from, s.to, s.radius);     // the centre's first contact
//     camera.setSweepResult(k, hit ? hit->distance : length,    // metres from s.from
//                           hit ? hit->normal : Eigen::Vector3f::Zero());
//   }
//   for (int i = 0; i < camera.viewProbeCount(); ++i) {
//     const ViewProbe& p = camera.viewProbe(i);
//     float length = (p.to - p.from).norm();
//     auto hit = world.sweepSphere(p.from, p.to, p.radius);
//     float t = hit ? hit->distance : length;
//     Eigen::Vector3f stop = p.from + (p.to - p.from) * (t / length);  // where the sphere stopped
//     std::uint32_t blocked = 0;
//     for (int k = 0; k < p.targetCount; ++k)
//       if (world.segmentBlocked(stop, p.targets[k])) blocked |= 1u << k;
//     camera.setViewProbeResult(i, t, blocked);
//   }
//
// Rules for every answer: distances in metres along the query from its start to the moving
// sphere's centre where the sphere first touches geometry, 0 when it touches at its start, its
// length (or more) when it touches nothing; test the level's geometry, not the player's own body
// (the probes' targets lie on it); normals point out of the surface, towards the side the sphere
// came from. Non-finite or negative values and probe indices out of range are rejected and
// counted in diagnostics(); a report for a line-of-sight sweep with nothing to test is counted as
// ignored. Under Smart that is at most 3 sweeps (Desired, Current, Motion; the search looks ahead
// itself, so Path and Ahead have radius 0) and kMaxViewProbes (7) probes of one sweep and up to 7
// segment tests each per update. With no sweep or probe reported the camera behaves exactly as
// the thesis's.
//
// A contact of the desired or look-ahead sweep limits the desired distance at once; it is
// released after releaseDelay at releaseRate (hysteresis). The camera's distance follows the
// limit with a fast spring of bounded acceleration (no cut), started early by the look-ahead.
// A contact of the current-position sweep clamps the camera, after the next integration, into
// the free part of its line of sight to the player, so it is neither occluded nor inside
// geometry (with the guard: moves it back there gradually). The view probes' answers score the
// candidate viewpoints; the camera swings to the best one. A contact of the motion sweep becomes a
// plane the camera slides along and does not cross.
//
// Implemented: the three control routines (3.4), pad controls per second with
// clamps (A.2.5), the servo with the yaw tie-break on the player's turn
// direction (3.5.1), leap-frog with velocity friction, fixed sub-steps and a
// dt cap (3.5.2), the first update placing the camera at its desired pose,
// third-person and isometric ray corrections (4.4, 4.8, with a margin), the
// bounding sphere and penalty force (4.12-4.13), and beyond the thesis the swept-sphere line of
// sight (src/line_of_sight.h), the viewpoint search (src/viewpoint_search.h), the guard and its
// motion limit (src/guard.h, src/motion_limit.h); camera/MODEL.md states the model. update()
// allocates nothing.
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
  /// publishes the queries of these only; the others have nothing to test (radius or maxT 0):
  /// Ray the intersection ray, Sphere the bounding sphere, LineOfSight the sweeps Desired and
  /// Current (and Path, Ahead without the search), ViewpointSearch the view probes, Guard the
  /// Motion sweep. Avoidance::Smart = LineOfSight | ViewpointSearch | Guard. May be changed between
  /// any two updates; switching the search off forgets what it learnt, switching the guard off
  /// its contact. Unknown bits are rejected and counted.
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

  /// The sphere sweep `which` to test after update(), metres (radius 0 when its strategy is not
  /// selected). SweepKind::Desired runs from the player's focus to the uncorrected desired
  /// position, SweepKind::Current from the focus to the camera's predicted next position (one more
  /// update of the last dt towards the desired position, then sweepLookAhead further along the
  /// velocity), SweepKind::Path from the focus to where it will be in lookAheadTime and
  /// SweepKind::Ahead from there (as far as the last Path report was free) to where the desired
  /// position will be (Avoidance::LineOfSight; Path and Ahead not with the viewpoint search).
  /// SweepKind::Motion (Avoidance::Guard) runs from the camera's position past where it will be
  /// after the next update (guard.extrapolate times that motion further, or as far as a fast camera
  /// needs to stop at guard.brakeAcceleration). Radii: sweepRadius
  /// (clampRadius for Current, guard.radius for Motion). A sweep whose from == to or radius == 0
  /// has nothing to test: skip it.
  SphereSweep sphereSweep(SweepKind which) const;
  /// Reports the sweep `which`: the distance from its `from` to the sphere's centre where the
  /// sphere first touches geometry, metres (0 when it touches at the start); any value >= the
  /// sweep's length (e.g. the length) means no contact. Report every sweep every frame, hit or
  /// not: the next update limits the desired distance and clamps the camera with them; an
  /// update that received none runs the thesis's model unchanged. Negative or non-finite
  /// distances are rejected and counted.
  void setSweepResult(SweepKind which, float contactDistance);
  /// The same with the surface normal at the contact, any length (the other kinds ignore it).
  /// SweepKind::Motion uses it: the guard keeps the camera on the free side of the plane through
  /// the sphere's centre at contact with this normal, pointing out of the surface towards the side
  /// the sphere came from. For a sphere touching at its start (distance 0) give the direction away
  /// from the geometry it touches: the camera is then moved out along it at a bounded, ramped
  /// speed (guard.rescueSpeed, guard.rescueAcceleration). Zero: unknown (the sweep's direction
  /// reversed is taken, and there is no push out). A clear sweep needs no normal. A non-finite
  /// normal is rejected and counted.
  void setSweepResult(SweepKind which, float contactDistance, const Eigen::Vector3f& normal);
  /// The limit the desired sweeps currently put on the distance from the player to the
  /// desired position, metres; +infinity when there is none.
  float lineOfSightLimit() const;

  /// The number of view probes to test after update(), 0 .. kMaxViewProbes (Avoidance::
  /// ViewpointSearch; 0 when it is not selected, in first person, or before the search started,
  /// i.e. after the camera's first update). The probes change every update: ask again each time.
  int viewProbeCount() const;
  /// Probe `index` in [0, viewProbeCount()) (an empty probe, radius 0, otherwise): sweep a sphere
  /// of `radius` from `from` to `to`, then test the segments from where its centre stopped to the
  /// first `targetCount` `targets` (points on the player; 0 targets: the sweep alone). The
  /// reference stays valid until the next update().
  const ViewProbe& viewProbe(int index) const;
  /// Reports probe `index`: `contactDistance` as for setSweepResult() (metres from `from` to the
  /// sphere's centre at first contact, 0 touching at the start, the length when clear), and bit
  /// i of `blockedTargets` set when the segment from where the sphere stopped (from + (to - from)
  /// * contactDistance / |to - from|) to target i hits geometry (bits from targetCount on are
  /// ignored). Report every probe every update, before the next update(), which scores the
  /// candidates with them; an unanswered probe teaches the camera nothing (with no answers at all
  /// it keeps the user's own viewpoint). A bad index or a negative or non-finite distance is
  /// rejected and counted.
  void setViewProbeResult(int index, float contactDistance, std::uint32_t blockedTargets);
  /// What the viewpoint search is doing, for HUDs and tests (inactive when not selected or in
  /// first person): whether the camera is driven to the user's own viewpoint or an alternative,
  /// the chosen viewpoint's bearing relative to the user's, whether it is expected to give a good
  /// shot, the planned distance.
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
