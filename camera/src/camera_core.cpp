// The camera's pipeline (fig. 4.2, right): validate, pad controls, desired pose, corrections by
// the selected avoidance stages, servo + penalty forces over leap-frog sub-steps, the line of
// sight's clamp, then the queries for the game and the matrices.
#include "camera_core.h"

#include <algorithm>
#include <cmath>

#include "angles.h"
#include "control_routines.h"
#include "leapfrog.h"
#include "pad_controls.h"
#include "view_matrices.h"

namespace gamecam::detail {

namespace {

bool finite(float v) { return std::isfinite(v); }

// Stores a clamped copy of a finite value; counts what it refuses or clamps.
void setClamped(double& target, float value, double lo, double hi, CameraDiagnostics& diag) {
  if (!std::isfinite(value)) {
    ++diag.rejectedInputs;
    return;
  }
  const double c = clamp(value, lo, hi);
  if (c != static_cast<double>(value)) ++diag.clampedInputs;
  target = c;
}

}  // namespace

CameraCore::CameraCore(const CameraSettings& settings)
    : icLookDir_(Eigen::Vector3d(-1.0, -1.0, -1.0).normalized()) {
  setSettings(settings);
  rebuildView();
  rebuildProjection();
}

void CameraCore::setSettings(const CameraSettings& settings) {
  if (!settings.valid()) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  settings_ = settings;
  tpcAngle_ = clamp(tpcAngle_, settings_.tpcAngleMin, settings_.tpcAngleMax);
  tpcDistance_ = clamp(tpcDistance_, settings_.tpcDistanceMin, settings_.tpcDistanceMax);
  icDistance_ = clamp(icDistance_, settings_.icDistanceMin, settings_.icDistanceMax);
  step_.h = -1.0;  // recompute the integrator coefficients
  rebuildProjection();
}

void CameraCore::initialize(float aspectRatio, float fovYDeg) {
  if (!finite(aspectRatio) || !finite(fovYDeg) || aspectRatio <= 0 || fovYDeg <= 0 ||
      fovYDeg >= 180) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  aspect_ = aspectRatio;
  fovYDeg_ = fovYDeg;
  rebuildProjection();
}

void CameraCore::setMode(CamMode mode) {
  const int m = static_cast<int>(mode);
  if (m < 0 || m >= kNumModes) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  if (mode != mode_) {
    mode_ = mode;
    modeChanged_ = true;
  }
}

void CameraCore::setTpcAngle(float deg) {
  setClamped(tpcAngle_, deg, settings_.tpcAngleMin, settings_.tpcAngleMax, diagnostics_);
}

void CameraCore::setTpcDistance(float metres) {
  setClamped(tpcDistance_, metres, settings_.tpcDistanceMin, settings_.tpcDistanceMax,
             diagnostics_);
}

void CameraCore::setIcDistance(float metres) {
  setClamped(icDistance_, metres, settings_.icDistanceMin, settings_.icDistanceMax, diagnostics_);
}

void CameraCore::setFpcOffset(const Eigen::Vector3f& offset) {
  if (!offset.allFinite()) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  fpcOffset_ = offset.cast<double>();
}

void CameraCore::setIcLookDir(const Eigen::Vector3f& dir) {
  const Eigen::Vector3d d = dir.cast<double>();
  const double n = d.norm();
  if (!d.allFinite() || !std::isfinite(n) || n < 1e-9) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  icLookDir_ = d / n;
}

void CameraCore::setAvoidance(Avoidance strategies) {
  const unsigned known =
      static_cast<unsigned>(Avoidance::Ray | Avoidance::Sphere | Avoidance::LineOfSight);
  if ((static_cast<unsigned>(strategies) & ~known) != 0u) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  avoidance_ = strategies;
}

void CameraCore::reportRay(float t) {
  if (!finite(t)) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  ray_.report(t);
}

double CameraCore::sphereRadius() const {
  return uses(Avoidance::Sphere) ? double(settings_.sphere.radius) : 0.0;
}

void CameraCore::reportCollision(const Eigen::Vector3f& avgCollisionPoint,
                                 const Eigen::Vector3f& substepPosition) {
  if (!avgCollisionPoint.allFinite() || !substepPosition.allFinite()) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  sphere_.report(avgCollisionPoint.cast<double>(), substepPosition.cast<double>());
}

SphereSweep CameraCore::sweep(SweepKind which) const {
  const int i = static_cast<int>(which);
  if (i < 0 || i >= kNumSweeps) return SphereSweep{};
  return lineOfSight_.sweep(which);
}

void CameraCore::reportSweep(SweepKind which, float contactDistance) {
  const int i = static_cast<int>(which);
  if (i < 0 || i >= kNumSweeps || !finite(contactDistance) || contactDistance < 0.0f) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  lineOfSight_.report(which, contactDistance);
}

void CameraCore::snapToDesired() {
  if (!initialized_) return;  // the first update places the camera anyway
  body_ = Body{
      desired_.position, Eigen::Vector3d::Zero(), desired_.yawDeg, 0.0, desired_.pitchDeg, 0.0};
  rebuildView();
}

void CameraCore::update(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
                        const Eigen::Vector3f& playerOrientation, const PadInput& pad) {
  Frame f;
  if (!acceptInput(elapsedSeconds, playerPosition, playerOrientation, pad, f)) return;  // 1
  trackPlayer(f);
  applyPadControls(f, pad);  // 2
  if (initialized_) lineOfSight_.beginUpdate(f, body_, settings_.lineOfSight);
  const Pose desired =  // 3: the routine's pose, pivoted around the player on a switch
      lineOfSight_.pivoted(routineDesired(f.player), f, settings_.lineOfSight);
  if (!initialized_) {
    placeAtDesired(f, desired);
    return;
  }
  lineOfSight_.trackOffset(f, previousDesired_.position, desired.position,
                           settings_.lineOfSight.lookAheadTime);
  const Target target = correctedTarget(f, desired);            // 4
  integrate(f, target, sphere_.takePenalty(settings_.sphere));  // 5
  lineOfSight_.clamp(body_, diagnostics_);                      // 6
  previousDesired_ = desired;
  desired_ = target.to;
  modeChanged_ = false;
  publish(f, desired);  // 7
}

bool CameraCore::acceptInput(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
                             const Eigen::Vector3f& playerOrientation, const PadInput& pad,
                             Frame& f) {
  if (!finite(elapsedSeconds) || elapsedSeconds <= 0.0f) {
    ++diagnostics_.rejectedInputs;
    return false;
  }
  f.dt = elapsedSeconds;
  if (f.dt > settings_.maxElapsed) {
    ++diagnostics_.cappedUpdates;
    f.dt = settings_.maxElapsed;
  }
  f.player = lastPlayer_;
  if (playerPosition.allFinite()) {
    f.player = playerPosition.cast<double>();
  } else {
    ++diagnostics_.rejectedInputs;
    if (!initialized_) return false;  // nothing valid to start from yet
  }
  f.orientation = lastOrientation_;
  const Eigen::Vector3d o = playerOrientation.cast<double>();
  if (o.allFinite() && o.squaredNorm() > 1e-18) {
    f.orientation = o;
  } else {
    ++diagnostics_.rejectedInputs;
  }
  f.rightStick = sanitizedRightStick(pad);
  return true;
}

void CameraCore::trackPlayer(Frame& f) {
  const double playerYaw = playerYawDeg(f.orientation, playerYaw_);
  playerPitch_ = playerPitchDeg(f.orientation);
  if (!initialized_) {
    playerYaw_ = desiredYawCont_ = body_.yaw = playerYaw;
  } else {
    desiredYawCont_ += wrap180(playerYaw - playerYaw_);  // its sign is the turn direction
    playerYaw_ = playerYaw;
    if (modeChanged_) desiredYawCont_ = nearestEquivalent(desiredYawCont_, body_.yaw);
  }
  f.mode = mode_;
  f.modeChanged = modeChanged_;
  f.previousPlayer = lastPlayer_;
  if (initialized_) f.playerVelocity = (f.player - f.previousPlayer) / f.dt;
  lastPlayer_ = f.player;
  lastOrientation_ = f.orientation;
  lastDt_ = f.dt;
}

Eigen::Vector2d CameraCore::sanitizedRightStick(const PadInput& pad) {
  Eigen::Vector2d stick;
  for (int i = 0; i < 2; ++i) {
    const float v = pad.rightStick[i];
    if (!finite(v)) {
      ++diagnostics_.rejectedInputs;
      stick[i] = lastRightStick_[i];
    } else if (v < -1.0f || v > 1.0f) {
      ++diagnostics_.clampedInputs;
      stick[i] = clamp(v, -1.0, 1.0);
    } else {
      stick[i] = v;
    }
  }
  lastRightStick_ = stick;
  return stick;
}

void CameraCore::applyPadControls(const Frame& f, const PadInput& pad) {
  const CameraSettings& s = settings_;
  switch (mode_) {
    case CamMode::FirstPerson:
      break;  // the player's look arrives in the orientation
    case CamMode::ThirdPerson:
      tpcAngle_ = updatedTpcAngle(tpcAngle_, f.rightStick.y(), s.tpcAngleRate, f.dt, s.tpcAngleMin,
                                  s.tpcAngleMax);
      tpcDistance_ = updatedZoom(tpcDistance_, pad.dpadUp, pad.dpadDown, s.zoomRate, f.dt,
                                 s.tpcDistanceMin, s.tpcDistanceMax);
      break;
    case CamMode::Isometric:
      icDistance_ = updatedZoom(icDistance_, pad.dpadUp, pad.dpadDown, s.zoomRate, f.dt,
                                s.icDistanceMin, s.icDistanceMax);
      break;
  }
}

Pose CameraCore::routineDesired(const Eigen::Vector3d& player) const {
  DesiredPose d;
  switch (mode_) {
    case CamMode::FirstPerson:
      d = firstPersonPose(player, desiredYawCont_, playerPitch_, fpcOffset_);
      break;
    case CamMode::ThirdPerson:
      d = thirdPersonPose(player, desiredYawCont_, tpcAngle_, tpcDistance_);
      break;
    case CamMode::Isometric:
      d = isometricPose(player, icLookDir_, icDistance_, body_.yaw);
      break;
  }
  return Pose{d.position, d.yawDeg, d.pitchDeg};
}

void CameraCore::placeAtDesired(const Frame& f, const Pose& desired) {
  initialized_ = true;
  modeChanged_ = false;
  ray_.reset();
  sphere_.reset();
  lineOfSight_.start(desired.position - f.player);
  previousDesired_ = desired_ = desired;
  body_ =
      Body{desired.position, Eigen::Vector3d::Zero(), desired.yawDeg, 0.0, desired.pitchDeg, 0.0};
  publish(f, desired);
}

Target CameraCore::correctedTarget(const Frame& f, const Pose& desired) {
  Target t{previousDesired_, desired};
  if (f.modeChanged) t.from.yawDeg = nearestEquivalent(t.from.yawDeg, desired.yawDeg);
  // the reported ray hit corrects the previous and the new desired pose alike
  ray_.correct(f, desired.position, settings_.ray, icLookDir_, t, diagnostics_.ignoredReports);
  // the swept line of sight limits the distance at both ends of the interpolation
  lineOfSight_.limitTarget(f, desired_.position, settings_.lineOfSight, nearSphereRadius_, t,
                           diagnostics_.ignoredReports);
  return t;
}

void CameraCore::integrate(const Frame& f, const Target& target, const Eigen::Vector3d& penalty) {
  const int n = substepCount(f.dt, settings_.maxSubstep);
  const double h = f.dt / n;
  if (h != step_.h) step_ = stepCoefficients(settings_, h);
  for (int i = 0; i < n; ++i) {  // the target sampled at each sub-step's start time
    const double s = static_cast<double>(i) / n;
    const Pose at = target.at(s);
    lineOfSight_.beforeSubstep(f, body_, at.position, s, h, settings_.lineOfSight);
    integrateSubstep(body_, step_, at, penalty);
    lineOfSight_.afterSubstep(f, body_, at.position, static_cast<double>(i + 1) / n);
  }
}

Eigen::Vector3d CameraCore::predictedCamera(const Eigen::Vector3d& target) const {
  const int n = step_.h > 0.0 && lastDt_ > 0.0 ? substepCount(lastDt_, settings_.maxSubstep) : 0;
  return predictedPosition(body_, step_, target, n, settings_.lineOfSight.sweepLookAhead);
}

void CameraCore::publish(const Frame& f, const Pose& uncorrected) {
  ray_.publish(uses(Avoidance::Ray), mode_, f.player, uncorrected, icLookDir_, settings_.ray);
  const Eigen::Vector3d aim = lineOfSight_.limitedDesired(f.player, uncorrected.position);
  lineOfSight_.publish(uses(Avoidance::LineOfSight), f, uncorrected.position, predictedCamera(aim),
                       settings_.lineOfSight);
  rebuildView();
}

void CameraCore::rebuildView() {
  view_ = lookAlong(body_.position, lookDirection(body_.yaw, body_.pitch)).cast<float>();
}

void CameraCore::rebuildProjection() {
  projection_ =
      perspective(fovYDeg_, aspect_, settings_.nearPlane, settings_.farPlane).cast<float>();
  nearSphereRadius_ = nearPlaneSphereRadius(settings_.nearPlane, fovYDeg_, aspect_);
}

}  // namespace gamecam::detail
