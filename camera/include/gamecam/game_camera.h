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
// The swept-sphere line of sight (beyond the thesis; the demo's "smart" strategy) asks the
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
// geometry. With no sweep reported the camera behaves
// exactly as the thesis's (ray and sphere reports).
//
// Implemented: the three control routines (3.4), pad controls per second with
// clamps (A.2.5), the servo with the yaw tie-break on the player's turn
// direction (3.5.1), leap-frog with velocity friction, fixed sub-steps and a
// dt cap (3.5.2), the first update placing the camera at its desired pose,
// third-person and isometric ray corrections (4.4, 4.8, with a margin), the
// bounding sphere and penalty force (4.12-4.13), and the swept-sphere line of sight
// (src/line_of_sight.h). update() allocates nothing.
#pragma once

#include <limits>

#include <Eigen/Core>

#include "gamecam/camera_settings.h"
#include "gamecam/camera_types.h"

namespace gamecam {

namespace detail {
struct FreeCapsule;
}

class GameCamera {
 public:
  explicit GameCamera(const CameraSettings& settings = CameraSettings{});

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

  CamMode mode() const { return mode_; }
  /// Changes the control routine; the servo drives the camera there smoothly.
  void setMode(CamMode mode);
  /// Third-person camera elevation above the player's horizontal plane, degrees.
  float tpcAngle() const { return static_cast<float>(tpcAngle_); }
  void setTpcAngle(float deg);
  /// Third-person distance from the player, metres.
  float tpcDistance() const { return static_cast<float>(tpcDistance_); }
  void setTpcDistance(float metres);
  /// First-person offset from the player position in the player's frame
  /// (x forward, y up, z right), metres. Default (0, 1.5, 0).
  Eigen::Vector3f fpcOffset() const { return fpcOffset_.cast<float>(); }
  void setFpcOffset(const Eigen::Vector3f& offset);
  /// Isometric distance from the player along the look direction, metres.
  float icDistance() const { return static_cast<float>(icDistance_); }
  void setIcDistance(float metres);
  /// Isometric look direction (normalised on set). Default (-1, -1, -1).
  Eigen::Vector3f icLookDir() const { return icLookDir_.cast<float>(); }
  void setIcLookDir(const Eigen::Vector3f& dir);

  /// OpenGL look-at view matrix of the current pose (camera looks down its -Z).
  const Eigen::Matrix4f& viewMatrix() const { return view_; }
  /// OpenGL perspective projection, clip depth [-1, 1].
  const Eigen::Matrix4f& projectionMatrix() const { return projection_; }

  /// The ray to cast after update(); maxT == 0 means nothing to test.
  Ray intersectionRay() const;
  /// Reports the first hit of intersectionRay() at parameter t (metres); t <= 0: no hit.
  void setRayCastParameter(float t);
  /// The camera's bounding sphere (centre = current position).
  BoundingSphere boundingSphere() const;
  /// Reports a collision of the bounding sphere: the mean of the nearest points of the
  /// contacting faces and the sphere centre (sub-step position) where it was found.
  void setCollisionParameter(const Eigen::Vector3f& avgCollisionPoint,
                             const Eigen::Vector3f& substepPosition);

  /// The sphere sweep `which` to test after update() (the swept-sphere line of sight).
  /// SweepKind::Desired runs from the player's focus to the uncorrected desired position,
  /// SweepKind::Current from the focus to the camera's predicted next position (one more update
  /// of the last dt towards the desired position, then sweepLookAhead further along the
  /// velocity), SweepKind::Path from the focus to where it will be in lookAheadTime and
  /// SweepKind::Ahead from there (as far as the last Path report was free) to where the desired
  /// position will be. Radii: sweepRadius (clampRadius for Current). A sweep whose from == to or
  /// radius == 0 has nothing to test.
  SphereSweep sphereSweep(SweepKind which) const;
  /// Reports the sweep `which`: the distance from its `from` to the sphere's centre where the
  /// sphere first touches geometry, metres (0 when it touches at the start); any value >= the
  /// sweep's length (e.g. the length) means no contact. Report both sweeps every frame, hit or
  /// not: the next update limits the desired distance and clamps the camera with them (ray and
  /// sphere reports, if any, still apply as before); an update that received none runs the
  /// thesis's model unchanged. Negative or non-finite distances are rejected and counted.
  void setSweepResult(SweepKind which, float contactDistance);
  /// The limit the desired sweeps currently put on the distance from the player to the
  /// desired position, metres; +infinity when there is none.
  float lineOfSightLimit() const { return static_cast<float>(losLimit_); }

  /// The current 5 degrees of freedom.
  CameraPose pose() const;
  /// The pose the camera is being driven to, after the ray correction.
  CameraPose desiredPose() const;
  /// The current rates of change.
  CameraVelocity velocity() const;
  /// A cut: places the camera at its desired pose with zero velocity.
  void snapToDesired();

  const CameraSettings& settings() const { return settings_; }
  /// Replaces the tuning; invalid (non-finite, non-positive where a positive is needed)
  /// settings are rejected as a whole and counted.
  void setSettings(const CameraSettings& settings);
  const CameraDiagnostics& diagnostics() const { return diagnostics_; }
  bool initialized() const { return initialized_; }

 private:
  struct Pose {
    Eigen::Vector3d position{0, 0, 0};
    double yawDeg = 0.0;
    double pitchDeg = 0.0;
  };

  void applyPadControls(double dt, const Eigen::Vector2d& rightStick, const PadInput& pad);
  Eigen::Vector2d sanitizedRightStick(const PadInput& pad);
  Pose computeDesired(const Eigen::Vector3d& player) const;
  void publish(const Eigen::Vector3d& player, const Pose& uncorrected);
  void rebuildView();
  void rebuildProjection();
  void updateStepCoefficients(double h);
  bool rayReportApplies() const;
  void clampToLineOfSight(const detail::FreeCapsule* capsules, int count);
  Eigen::Vector3d predictedPosition(const Eigen::Vector3d& target) const;
  Pose blendedDesired(const Pose& target, const Eigen::Vector3d& player, double dt);

  CameraSettings settings_;
  CameraDiagnostics diagnostics_;
  CamMode mode_ = CamMode::ThirdPerson;
  bool modeChanged_ = false;

  // mode parameters
  double tpcAngle_ = 30.0;
  double tpcDistance_ = 8.0;
  Eigen::Vector3d fpcOffset_{0.0, 1.5, 0.0};
  double icDistance_ = 60.0;
  Eigen::Vector3d icLookDir_;

  // projection
  double aspect_ = 800.0 / 600.0;
  double fovYDeg_ = 50.0;

  // physical camera state
  Eigen::Vector3d position_{0, 0, 0};
  Eigen::Vector3d velocity_{0, 0, 0};
  double yaw_ = 0.0, yawVelocity_ = 0.0;
  double pitch_ = 0.0, pitchVelocity_ = 0.0;

  // player tracking
  bool initialized_ = false;
  Eigen::Vector3d lastPlayer_{0, 0, 0};
  Eigen::Vector3d lastOrientation_{1, 0, 0};
  double playerYaw_ = 0.0;  // wrapped yaw of the last valid orientation
  double playerPitch_ = 0.0;
  double desiredYawCont_ = 0.0;  // continuous desired yaw for first/third person
  Eigen::Vector2d lastRightStick_{0, 0};

  // desired poses: previous (uncorrected), new (uncorrected), new (corrected)
  Pose previousDesired_;
  Pose desiredUncorrected_;
  Pose desired_;

  // published query shapes and pending reports
  Eigen::Vector3d rayPosition_{0, 0, 0};
  Eigen::Vector3d rayDirection_{1, 0, 0};
  double rayMaxT_ = 0.0;
  CamMode rayMode_ = CamMode::ThirdPerson;
  bool rayPending_ = false;
  double rayT_ = 0.0;
  bool collisionPending_ = false;
  Eigen::Vector3d collisionAvg_{0, 0, 0};
  Eigen::Vector3d collisionSubstep_{0, 0, 0};

  // swept-sphere line of sight: published sweeps, pending reports, the desired-distance limit
  Eigen::Vector3d sweepFrom_[kNumSweeps] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                            Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d sweepTo_[kNumSweeps] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double sweepRadius_[kNumSweeps] = {0.0, 0.0, 0.0, 0.0};
  CamMode sweepMode_ = CamMode::ThirdPerson;  // mode of the published desired sweep
  bool sweepPending_[kNumSweeps] = {false, false, false, false};
  double sweepContact_[kNumSweeps] = {0.0, 0.0, 0.0, 0.0};
  double losLimit_ = std::numeric_limits<double>::infinity();  // m, +infinity: none
  double losHeldFor_ = 0.0;
  double pullIn_ = std::numeric_limits<double>::infinity();  // m, the smoothed limit; +inf: none
  double pullInRate_ = 0.0;                                  // m/s
  bool pinned_ = false;  // held at the pull-in distance (a spring arm) while the limit holds it
  Eigen::Vector3d playerVelocity_{0, 0, 0};   // m/s, over the last update
  Eigen::Vector3d predictedOffset_{0, 0, 0};  // m, focus -> uncorrected desired in lookAheadTime
  double aheadPathFraction_ = 1.0;  // of the predicted focus path the last Path report proved free
  double pivotReleaseRate_ = 0.0;   // m/s, a release begun in a pivot; 0: the hysteresis's
  double aheadStart_ = 0.0;         // m along it, where the published look-ahead starts
  double lastDt_ = 0.0;
  double nearSphereRadius_ = 0.0;
  bool blending_ = false;  // pivoting around the player after a mode switch
  double blendElapsed_ = 0.0;
  Eigen::Vector3d blendDirection_{1, 0, 0};  // unit, player -> camera at the switch
  double blendDistance_ = 0.0;               // m, at the switch

  // integrator coefficients for the last sub-step length (recomputed when it changes)
  struct StepCoefficients {
    double h = -1.0;
    double kPos = 0, kYaw = 0, kPitch = 0;
    double decayPos = 0, decayYaw = 0, decayPitch = 0;
    double gPos = 0, gYaw = 0, gPitch = 0;
  } step_;

  Eigen::Matrix4f view_ = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection_ = Eigen::Matrix4f::Identity();
};

}  // namespace gamecam
