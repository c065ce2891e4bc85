// CameraCore: GameCamera's state and its update pipeline, in camera/MODEL.md's order:
// input -> pad controls -> desired pose -> corrections (the selected avoidance stages) ->
// servo + integration -> constraints -> published queries and matrices.
#pragma once

#include <Eigen/Core>

#include "camera_state.h"
#include "gamecam/camera_settings.h"
#include "gamecam/camera_types.h"
#include "guard.h"
#include "integrator.h"
#include "line_of_sight_stage.h"
#include "motion_limit.h"
#include "ray_stage.h"
#include "retrace.h"
#include "sphere_stage.h"
#include "viewpoint_search.h"

namespace gamecam::detail {

class CameraCore {
 public:
  explicit CameraCore(const CameraSettings& settings);

  void initialize(float aspectRatio, float fovYDeg);
  void update(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
              const Eigen::Vector3f& playerOrientation, const PadInput& pad);

  CamMode mode() const { return mode_; }
  void setMode(CamMode mode);
  double tpcAngle() const { return tpcAngle_; }
  void setTpcAngle(float deg);
  double tpcDistance() const { return tpcDistance_; }
  void setTpcDistance(float metres);
  const Eigen::Vector3d& fpcOffset() const { return fpcOffset_; }
  void setFpcOffset(const Eigen::Vector3f& offset);
  double icDistance() const { return icDistance_; }
  void setIcDistance(float metres);
  const Eigen::Vector3d& icLookDir() const { return icLookDir_; }
  void setIcLookDir(const Eigen::Vector3f& dir);
  Avoidance avoidance() const { return avoidance_; }
  void setAvoidance(Avoidance strategies);

  const Eigen::Matrix4f& viewMatrix() const { return view_; }
  const Eigen::Matrix4f& projectionMatrix() const { return projection_; }

  const RayD& ray() const { return ray_.ray(); }
  void reportRay(float t);
  double sphereRadius() const;
  void reportCollision(const Eigen::Vector3f& avgCollisionPoint,
                       const Eigen::Vector3f& substepPosition);
  SphereSweep sweep(SweepKind which) const;
  void reportSweep(SweepKind which, float contactDistance, const Eigen::Vector3f& normal);
  double lineOfSightLimit() const { return lineOfSight_.limit(); }
  int viewProbeCount() const { return search_.probeCount() + retrace_.probeCount(); }
  const ViewProbe& viewProbe(int index) const;
  void reportViewProbe(int index, float contactDistance, std::uint32_t blockedTargets);
  ViewpointStatus viewpointStatus() const { return search_.status(); }

  const Body& body() const { return body_; }
  const Pose& desired() const { return desired_; }
  void snapToDesired();

  const CameraSettings& settings() const { return settings_; }
  void setSettings(const CameraSettings& settings);
  const CameraDiagnostics& diagnostics() const { return diagnostics_; }
  bool initialized() const { return initialized_; }

 private:
  bool acceptInput(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
                   const Eigen::Vector3f& playerOrientation, const PadInput& pad, Frame& frame);
  void trackPlayer(Frame& frame);
  Eigen::Vector2d sanitizedRightStick(const PadInput& pad);
  void applyPadControls(const Frame& frame, const PadInput& pad);
  Pose routineDesired(const Eigen::Vector3d& player) const;
  SearchContext searchContext(const Frame& frame, const Pose& routine) const;
  /// Whether the body follows the search's path exactly this update (out of or into the head).
  bool following(const Frame& frame) const;
  /// Whether the search flies the camera into the head (just switched to first person).
  bool entering() const;
  bool aiming(const Frame& frame) const;
  void placeAtDesired(const Frame& frame, const Pose& desired, const SearchContext& context);
  Target correctedTarget(const Frame& frame, const Pose& desired, const SearchContext& context);
  /// On the way out of the head, the line of sight's limit: brings the way's end in, makes the
  /// way wait for another line (too near for a framed shot), or leaves the camera to the spring.
  void limitExit(const Frame& frame, const SearchContext& context);
  /// While the camera retraces the player's trail: `target` goes to the trail point instead;
  /// where none far enough from the player is left the retrace ends.
  bool retraced(const Frame& frame, const SearchContext& context, Target& target);
  void integrate(const Frame& frame, const Target& target, const Eigen::Vector3d& penalty,
                 bool retracing);
  void publish(const Frame& frame, const Pose& uncorrected, const SearchContext& context);
  /// The constraints after the integration; whether the guard moved the camera.
  bool constrain(const Frame& frame, const SearchContext& context, const Target& target,
                 bool retracing);
  /// Puts the camera at `pose`, at rest; the stages that track its motion start afresh there.
  void putAt(const Pose& pose);
  bool uses(Avoidance strategy) const { return includes(avoidance_, strategy); }
  void rebuildView();
  void rebuildProjection();

  CameraSettings settings_;
  CameraDiagnostics diagnostics_;
  Avoidance avoidance_ = Avoidance::Thesis;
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
  double nearSphereRadius_ = 0.0;  // m, the sphere around the eye holding the near rectangle

  // the physical camera and the integrator's coefficients for the last sub-step length
  Body body_;
  StepCoefficients step_;
  StepCoefficients aimStep_;      // the same with the viewpoint search's aim stiffness
  StepCoefficients exitAimStep_;  // and with its aim stiffness on the way out of the head

  // player tracking
  bool initialized_ = false;
  Eigen::Vector3d lastPlayer_{0, 0, 0};
  Eigen::Vector3d lastOrientation_{1, 0, 0};
  double playerYaw_ = 0.0;  // wrapped yaw of the last valid orientation
  double playerPitch_ = 0.0;
  double desiredYawCont_ = 0.0;  // continuous desired yaw for first/third person
  Eigen::Vector2d lastRightStick_{0, 0};
  double lastDt_ = 0.0;

  // desired poses: the last update's uncorrected one (the interpolation starts there) and the
  // corrected one the camera is driven to
  Pose previousDesired_;
  Pose desired_;

  // the avoidance stages, each with its published queries and pending reports
  RayStage ray_;
  SphereStage sphere_;
  LineOfSightStage lineOfSight_;
  ViewpointSearch search_;
  Guard guard_;
  MotionLimit motionLimit_;
  Retrace retrace_;

  Eigen::Matrix4f view_ = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection_ = Eigen::Matrix4f::Identity();
};

}  // namespace gamecam::detail
