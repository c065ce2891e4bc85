// GameCamera: the controller loop of fig. 4.2 (right): validate, pad controls,
// desired pose, ray correction, servo + penalty forces, leap-frog sub-steps,
// swept-sphere line of sight (limit, clamp), publish the query shapes, rebuild the matrices.
#include "gamecam/game_camera.h"

#include <algorithm>
#include <cmath>

#include "angles.h"
#include "collision_response.h"
#include "control_routines.h"
#include "leapfrog.h"
#include "line_of_sight.h"
#include "pad_controls.h"
#include "ray_correction.h"
#include "servo.h"
#include "view_matrices.h"

namespace gamecam {

using namespace detail;

namespace {

bool finite(float v) { return std::isfinite(v); }

bool validSettings(const CameraSettings& s) {
  const float all[] = {s.positionStiffness, s.yawStiffness,    s.pitchStiffness,
                       s.stiffnessScale,    s.dampingRatio,    s.maxSubstep,
                       s.maxElapsed,        s.sphereRadius,    s.penaltyStiffness,
                       s.rayMargin,         s.icClearance,     s.tpcAngleRate,
                       s.zoomRate,          s.tpcAngleMin,     s.tpcAngleMax,
                       s.tpcDistanceMin,    s.tpcDistanceMax,  s.icDistanceMin,
                       s.icDistanceMax,     s.nearPlane,       s.farPlane,
                       s.sweepRadius,       s.clampRadius,     s.releaseDelay,
                       s.releaseRate,       s.sweepLookAhead,  s.modeBlendTime,
                       s.lookAheadTime,     s.pullInFrequency, s.pullInMaxAcceleration};
  for (float v : all) {
    if (!finite(v)) return false;
  }
  return s.positionStiffness > 0 && s.yawStiffness > 0 && s.pitchStiffness > 0 &&
         s.stiffnessScale > 0 && s.dampingRatio >= 0 && s.maxSubstep > 0 && s.maxElapsed > 0 &&
         s.sphereRadius >= 0 && s.penaltyStiffness >= 0 && s.rayMargin >= 0 && s.icClearance >= 0 &&
         s.tpcAngleRate >= 0 && s.zoomRate >= 0 && s.tpcAngleMin <= s.tpcAngleMax &&
         s.tpcAngleMin >= -89.9f && s.tpcAngleMax <= 89.9f && s.tpcDistanceMin > 0 &&
         s.tpcDistanceMin <= s.tpcDistanceMax && s.icDistanceMin > 0 &&
         s.icDistanceMin <= s.icDistanceMax && s.nearPlane > 0 && s.farPlane > s.nearPlane &&
         s.sweepRadius >= 0 && s.clampRadius >= 0 && s.releaseDelay >= 0 && s.releaseRate >= 0 &&
         s.sweepLookAhead >= 0 && s.modeBlendTime >= 0 && s.lookAheadTime >= 0 &&
         s.pullInFrequency > 0 && s.pullInMaxAcceleration > 0;
}

}  // namespace

GameCamera::GameCamera(const CameraSettings& settings)
    : icLookDir_(Eigen::Vector3d(-1.0, -1.0, -1.0).normalized()) {
  setSettings(settings);
  rebuildView();
  rebuildProjection();
}

void GameCamera::setSettings(const CameraSettings& settings) {
  if (!validSettings(settings)) {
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

void GameCamera::initialize(float aspectRatio, float fovYDeg) {
  if (!finite(aspectRatio) || !finite(fovYDeg) || aspectRatio <= 0 || fovYDeg <= 0 ||
      fovYDeg >= 180) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  aspect_ = aspectRatio;
  fovYDeg_ = fovYDeg;
  rebuildProjection();
}

void GameCamera::setMode(CamMode mode) {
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

namespace {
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

void GameCamera::setTpcAngle(float deg) {
  setClamped(tpcAngle_, deg, settings_.tpcAngleMin, settings_.tpcAngleMax, diagnostics_);
}

void GameCamera::setTpcDistance(float metres) {
  setClamped(tpcDistance_, metres, settings_.tpcDistanceMin, settings_.tpcDistanceMax,
             diagnostics_);
}

void GameCamera::setIcDistance(float metres) {
  setClamped(icDistance_, metres, settings_.icDistanceMin, settings_.icDistanceMax, diagnostics_);
}

void GameCamera::setFpcOffset(const Eigen::Vector3f& offset) {
  if (!offset.allFinite()) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  fpcOffset_ = offset.cast<double>();
}

void GameCamera::setIcLookDir(const Eigen::Vector3f& dir) {
  const Eigen::Vector3d d = dir.cast<double>();
  const double n = d.norm();
  if (!d.allFinite() || !std::isfinite(n) || n < 1e-9) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  icLookDir_ = d / n;
}

void GameCamera::setRayCastParameter(float t) {
  if (!finite(t)) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  rayPending_ = t > 0.0f;  // t <= 0: no hit
  rayT_ = t;
}

void GameCamera::setCollisionParameter(const Eigen::Vector3f& avgCollisionPoint,
                                       const Eigen::Vector3f& substepPosition) {
  if (!avgCollisionPoint.allFinite() || !substepPosition.allFinite()) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  collisionPending_ = true;
  collisionAvg_ = avgCollisionPoint.cast<double>();
  collisionSubstep_ = substepPosition.cast<double>();
}

void GameCamera::setSweepResult(SweepKind which, float contactDistance) {
  const int i = static_cast<int>(which);
  if (i < 0 || i >= kNumSweeps || !finite(contactDistance) || contactDistance < 0.0f) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  sweepPending_[i] = true;
  sweepContact_[i] = contactDistance;
}

SphereSweep GameCamera::sphereSweep(SweepKind which) const {
  const int i = static_cast<int>(which);
  if (i < 0 || i >= kNumSweeps) return SphereSweep{};
  return SphereSweep{sweepFrom_[i].cast<float>(), sweepTo_[i].cast<float>(),
                     static_cast<float>(sweepRadius_[i])};
}

Ray GameCamera::intersectionRay() const {
  Ray r;
  r.position = rayPosition_.cast<float>();
  r.direction = rayDirection_.cast<float>();
  r.maxT = static_cast<float>(rayMaxT_);
  return r;
}

BoundingSphere GameCamera::boundingSphere() const {
  return BoundingSphere{position_.cast<float>(), settings_.sphereRadius};
}

CameraPose GameCamera::pose() const {
  return CameraPose{position_.cast<float>(), static_cast<float>(yaw_), static_cast<float>(pitch_)};
}

CameraPose GameCamera::desiredPose() const {
  return CameraPose{desired_.position.cast<float>(), static_cast<float>(desired_.yawDeg),
                    static_cast<float>(desired_.pitchDeg)};
}

CameraVelocity GameCamera::velocity() const {
  return CameraVelocity{velocity_.cast<float>(), static_cast<float>(yawVelocity_),
                        static_cast<float>(pitchVelocity_)};
}

void GameCamera::snapToDesired() {
  if (!initialized_) return;  // the first update places the camera anyway
  position_ = desired_.position;
  yaw_ = desired_.yawDeg;
  pitch_ = desired_.pitchDeg;
  velocity_.setZero();
  yawVelocity_ = pitchVelocity_ = 0.0;
  rebuildView();
}

Eigen::Vector2d GameCamera::sanitizedRightStick(const PadInput& pad) {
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

void GameCamera::applyPadControls(double dt, const Eigen::Vector2d& rightStick,
                                  const PadInput& pad) {
  const CameraSettings& s = settings_;
  switch (mode_) {
    case CamMode::FirstPerson:
      break;  // the player's look arrives in the orientation
    case CamMode::ThirdPerson:
      tpcAngle_ = updatedTpcAngle(tpcAngle_, rightStick.y(), s.tpcAngleRate, dt, s.tpcAngleMin,
                                  s.tpcAngleMax);
      tpcDistance_ = updatedZoom(tpcDistance_, pad.dpadUp, pad.dpadDown, s.zoomRate, dt,
                                 s.tpcDistanceMin, s.tpcDistanceMax);
      break;
    case CamMode::Isometric:
      icDistance_ = updatedZoom(icDistance_, pad.dpadUp, pad.dpadDown, s.zoomRate, dt,
                                s.icDistanceMin, s.icDistanceMax);
      break;
  }
}

GameCamera::Pose GameCamera::computeDesired(const Eigen::Vector3d& player) const {
  DesiredPose d;
  switch (mode_) {
    case CamMode::FirstPerson:
      d = firstPersonPose(player, desiredYawCont_, playerPitch_, fpcOffset_);
      break;
    case CamMode::ThirdPerson:
      d = thirdPersonPose(player, desiredYawCont_, tpcAngle_, tpcDistance_);
      break;
    case CamMode::Isometric:
      d = isometricPose(player, icLookDir_, icDistance_, yaw_);
      break;
  }
  return Pose{d.position, d.yawDeg, d.pitchDeg};
}

void GameCamera::publish(const Eigen::Vector3d& player, const Pose& uncorrected) {
  rayMode_ = mode_;
  RayD r;
  switch (mode_) {
    case CamMode::FirstPerson:
      r.position = uncorrected.position;
      r.direction = lookDirection(uncorrected.yawDeg, uncorrected.pitchDeg);
      r.maxT = 0.0;
      break;
    case CamMode::ThirdPerson:
      r = thirdPersonRay(player, uncorrected.position);
      break;
    case CamMode::Isometric:
      r = isometricRay(uncorrected.position, icLookDir_, settings_.icClearance);
      break;
  }
  rayPosition_ = r.position;
  rayDirection_ = r.direction;
  rayMaxT_ = r.maxT;

  sweepMode_ = mode_;
  const int desired = static_cast<int>(SweepKind::Desired);
  const int current = static_cast<int>(SweepKind::Current);
  sweepRadius_[desired] = settings_.sweepRadius;
  sweepRadius_[current] = settings_.clampRadius;
  sweepFrom_[desired] = sweepFrom_[current] = player;
  sweepTo_[desired] = uncorrected.position;
  sweepTo_[current] = predictedPosition(limitAlongLine(player, uncorrected.position, losLimit_));
  // the look-ahead: where the focus and the desired position will be in lookAheadTime
  const int ahead = static_cast<int>(SweepKind::Ahead);
  const double lookAhead = settings_.lookAheadTime;
  const int path = static_cast<int>(SweepKind::Path);
  const Eigen::Vector3d predicted =
      limitedDisplacement(playerVelocity_ * lookAhead, kMaxPrediction);
  sweepRadius_[ahead] = sweepRadius_[path] = lookAhead > 0.0 ? double(settings_.sweepRadius) : 0.0;
  sweepFrom_[path] = player;
  sweepTo_[path] = player + predicted;
  // as far along it as the last path report proved free (a player walking into a wall stops)
  aheadStart_ = predicted.norm() * aheadPathFraction_;
  sweepFrom_[ahead] = player + predicted * aheadPathFraction_;
  sweepTo_[ahead] = sweepFrom_[ahead] + predictedOffset_;
}

GameCamera::Pose GameCamera::blendedDesired(const Pose& target, const Eigen::Vector3d& player,
                                            double dt) {
  if (!blending_) return target;
  blendElapsed_ += dt;
  const double s = smoothstep(blendElapsed_ / settings_.modeBlendTime);
  const Eigen::Vector3d offset = target.position - player;
  const double distance = offset.norm();
  if (s >= 1.0 || !(distance > 1e-6)) {
    blending_ = false;
    return target;
  }
  const Eigen::Vector3d u = slerpDirection(blendDirection_, offset / distance, s);
  Pose blended;
  blended.position = player + u * (blendDistance_ + (distance - blendDistance_) * s);
  // looking at the player from there; the yaw kept next to the target's continuous yaw
  const double yaw = std::atan2(-u.z(), -u.x()) * kRadToDeg;
  blended.yawDeg = target.yawDeg + wrap180(yaw - target.yawDeg);
  blended.pitchDeg =
      clamp(std::asin(clamp(-u.y(), -1.0, 1.0)) * kRadToDeg, -kPitchLimitDeg, kPitchLimitDeg);
  return blended;
}

Eigen::Vector3d GameCamera::predictedPosition(const Eigen::Vector3d& target) const {
  Eigen::Vector3d p = position_;
  Eigen::Vector3d v = velocity_;
  if (step_.h > 0.0 && lastDt_ > 0.0) {  // one more update like the last, the target held
    const int n = substepCount(lastDt_, settings_.maxSubstep);
    for (int i = 0; i < n; ++i) {
      leapfrogStep(p, v, positionForce(step_.kPos, target, p), step_.decayPos, step_.gPos, step_.h);
    }
  }
  return p + v * settings_.sweepLookAhead;
}

void GameCamera::clampToLineOfSight(const FreeCapsule* capsules, int count) {
  const Eigen::Vector3d clamped = clampIntoCapsules(position_, capsules, count);
  if (clamped == position_) return;
  if ((clamped - position_).norm() > kCutDistance) ++diagnostics_.lineOfSightCuts;
  velocity_ = velocityAfterClamp(velocity_, position_, clamped);
  position_ = clamped;
  ++diagnostics_.lineOfSightClamps;
}

bool GameCamera::rayReportApplies() const {
  return rayMode_ == mode_ && mode_ != CamMode::FirstPerson && rayMaxT_ > 0.0 && rayT_ < rayMaxT_;
}

void GameCamera::rebuildView() {
  view_ = lookAlong(position_, lookDirection(yaw_, pitch_)).cast<float>();
}

void GameCamera::rebuildProjection() {
  projection_ =
      perspective(fovYDeg_, aspect_, settings_.nearPlane, settings_.farPlane).cast<float>();
  nearSphereRadius_ = nearPlaneSphereRadius(settings_.nearPlane, fovYDeg_, aspect_);
}

void GameCamera::updateStepCoefficients(double h) {
  if (h == step_.h) return;
  const CameraSettings& s = settings_;
  const bool exact = s.exactForceImpulse;
  step_.h = h;
  step_.kPos = double(s.positionStiffness) * s.stiffnessScale;
  step_.kYaw = double(s.yawStiffness) * s.stiffnessScale;
  step_.kPitch = double(s.pitchStiffness) * s.stiffnessScale;
  const double cPos = frictionFor(step_.kPos, s.dampingRatio);
  const double cYaw = frictionFor(step_.kYaw, s.dampingRatio);
  const double cPitch = frictionFor(step_.kPitch, s.dampingRatio);
  step_.decayPos = std::exp(-cPos * h);
  step_.decayYaw = std::exp(-cYaw * h);
  step_.decayPitch = std::exp(-cPitch * h);
  step_.gPos = forceImpulse(cPos, h, exact);
  step_.gYaw = forceImpulse(cYaw, h, exact);
  step_.gPitch = forceImpulse(cPitch, h, exact);
}

void GameCamera::update(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
                        const Eigen::Vector3f& playerOrientation, const PadInput& pad) {
  // 1. validate inputs
  if (!finite(elapsedSeconds) || elapsedSeconds <= 0.0f) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  double dt = elapsedSeconds;
  if (dt > settings_.maxElapsed) {
    ++diagnostics_.cappedUpdates;
    dt = settings_.maxElapsed;
  }
  Eigen::Vector3d player = lastPlayer_;
  if (playerPosition.allFinite()) {
    player = playerPosition.cast<double>();
  } else {
    ++diagnostics_.rejectedInputs;
    if (!initialized_) return;  // nothing valid to start from yet
  }
  Eigen::Vector3d orientation = lastOrientation_;
  const Eigen::Vector3d o = playerOrientation.cast<double>();
  if (o.allFinite() && o.squaredNorm() > 1e-18) {
    orientation = o;
  } else {
    ++diagnostics_.rejectedInputs;
  }
  const Eigen::Vector2d rightStick = sanitizedRightStick(pad);

  // 2. pad controls and the new desired pose
  const double playerYaw = playerYawDeg(orientation, playerYaw_);
  playerPitch_ = playerPitchDeg(orientation);
  if (!initialized_) {
    playerYaw_ = desiredYawCont_ = yaw_ = playerYaw;
  } else {
    desiredYawCont_ += wrap180(playerYaw - playerYaw_);  // its sign is the turn direction
    playerYaw_ = playerYaw;
    if (modeChanged_) desiredYawCont_ = nearestEquivalent(desiredYawCont_, yaw_);
  }
  const Eigen::Vector3d previousPlayer = lastPlayer_;
  lastPlayer_ = player;
  lastOrientation_ = orientation;
  lastDt_ = dt;
  applyPadControls(dt, rightStick, pad);
  const bool sweepsReported =
      sweepPending_[0] || sweepPending_[1] || sweepPending_[2] || sweepPending_[3];
  if (initialized_ && modeChanged_ && sweepsReported && settings_.modeBlendTime > 0.0f &&
      sweepMode_ != CamMode::FirstPerson && mode_ != CamMode::FirstPerson &&
      (position_ - player).norm() > 1e-6) {  // pivot from where the camera is
    blending_ = true;
    blendElapsed_ = 0.0;
    blendDistance_ = (position_ - player).norm();
    blendDirection_ = (position_ - player) / blendDistance_;
  } else if (!sweepsReported || (modeChanged_ && sweepMode_ != mode_)) {
    blending_ = false;
  }
  const Pose newDesired = blendedDesired(computeDesired(player), player, dt);
  if (initialized_) {  // the velocities the look-ahead extrapolates
    playerVelocity_ = (player - previousPlayer) / dt;
    const Eigen::Vector3d offset = newDesired.position - player;
    predictedOffset_ = modeChanged_
                           ? offset
                           : extrapolatedOffset(previousDesired_.position - previousPlayer, offset,
                                                double(settings_.lookAheadTime) / dt);
  }

  if (!initialized_) {  // the first update places the camera at its desired pose
    initialized_ = true;
    modeChanged_ = rayPending_ = collisionPending_ = false;
    for (bool& pending : sweepPending_) pending = false;
    previousDesired_ = desiredUncorrected_ = desired_ = newDesired;
    predictedOffset_ = newDesired.position - player;
    position_ = newDesired.position;
    yaw_ = newDesired.yawDeg;
    pitch_ = newDesired.pitchDeg;
    velocity_.setZero();
    yawVelocity_ = pitchVelocity_ = 0.0;
    publish(player, newDesired);
    rebuildView();
    return;
  }

  // 3. the reported ray hit corrects the previous and the new desired pose alike
  Pose from = previousDesired_;
  if (modeChanged_) from.yawDeg = nearestEquivalent(from.yawDeg, newDesired.yawDeg);
  Pose to = newDesired;
  if (rayPending_) {
    if (rayReportApplies()) {
      const double t = rayT_;
      if (mode_ == CamMode::ThirdPerson) {
        const RayD published{rayPosition_, rayDirection_, rayMaxT_};
        from.position = correctThirdPerson(published, t, settings_.rayMargin);
        const RayD now = thirdPersonRay(player, newDesired.position);
        if (t < now.maxT) to.position = correctThirdPerson(now, t, settings_.rayMargin);
      } else {
        from.position = correctIsometric(from.position, icLookDir_, rayMaxT_, t);
        to.position = correctIsometric(newDesired.position, icLookDir_, settings_.icClearance, t);
      }
    } else {
      ++diagnostics_.ignoredReports;
    }
    rayPending_ = false;
  }
  // 3b. the swept-sphere line of sight: a desired sweep's contact limits the desired distance
  //     (pulled in at once, released with hysteresis) at both ends of the interpolation; each
  //     reported sweep proves a capsule free
  const int desiredSweep = static_cast<int>(SweepKind::Desired);
  const int aheadSweep = static_cast<int>(SweepKind::Ahead);
  FreeCapsule freeCapsules[kNumSweeps];
  int freeCount = 0;
  // the look-ahead's contact, when it has one for this mode's line (a sphere touching already at
  // its start, e.g. a predicted focus inside a wall the player will stop at, tells nothing)
  double aheadAllowed = kNoLimit;
  const int pathSweep = static_cast<int>(SweepKind::Path);
  bool aheadReachable = true;  // the look-ahead's start lies on the free part of the focus's path
  if (sweepPending_[pathSweep]) {
    sweepPending_[pathSweep] = false;
    const SweepD sweep{sweepFrom_[pathSweep], sweepTo_[pathSweep], sweepRadius_[pathSweep]};
    const double length = sweepLength(sweep);
    const double contact = sweepContact_[pathSweep];
    if (length > 0.0 && sweep.radius > 0.0) {
      const double free = sweepHit(contact, length) ? contact : length;
      aheadReachable = aheadStart_ <= free + std::max(1e-4, 1e-6 * length);
      aheadPathFraction_ = free / length;
    } else {
      ++diagnostics_.ignoredReports;
      aheadPathFraction_ = 1.0;
    }
  }
  if (sweepPending_[aheadSweep]) {
    sweepPending_[aheadSweep] = false;
    const SweepD sweep{sweepFrom_[aheadSweep], sweepTo_[aheadSweep], sweepRadius_[aheadSweep]};
    const double length = sweepLength(sweep);
    const double contact = sweepContact_[aheadSweep];
    if (length > 0.0 && sweep.radius > 0.0) {
      if (sweepMode_ == mode_ && aheadReachable && contact > 0.0 && sweepHit(contact, length)) {
        // a player backing towards the camera brings its contact closer without the line
        // moving onto anything new (the desired sweep measures that blocker now): that part of
        // the prediction is added back
        const int d = static_cast<int>(SweepKind::Desired);
        const Eigen::Vector3d line = sweepTo_[d] - sweepFrom_[d];
        const double towards =
            line.norm() > 0.0 ? (sweep.from - sweepFrom_[d]).dot(line) / line.norm() : 0.0;
        aheadAllowed = contact + std::max(0.0, towards);
      }
    } else {
      ++diagnostics_.ignoredReports;
    }
  }
  bool lineTracked = false;  // this update limits the distance along this mode's line
  if (sweepPending_[desiredSweep]) {
    sweepPending_[desiredSweep] = false;
    const SweepD sweep{sweepFrom_[desiredSweep], sweepTo_[desiredSweep],
                       sweepRadius_[desiredSweep]};
    const double length = sweepLength(sweep);
    const double contact = sweepContact_[desiredSweep];
    const bool testable = length > 0.0 && sweep.radius > 0.0;
    if (testable) freeCapsules[freeCount++] = freeCapsule(sweep, contact, nearSphereRadius_);
    const double allowed = std::min(sweepHit(contact, length) ? contact : kNoLimit, aheadAllowed);
    if (sweepMode_ != mode_) {  // the previous mode's line: hold still until this one answers
      ++diagnostics_.ignoredReports;
      losLimit_ = kNoLimit;
      losHeldFor_ = 0.0;
      from.position = to.position = desired_.position;
    } else {
      lineTracked = true;
      if (testable && blending_) {  // the line itself turns: follow its contact without a hold,
        // released at the pivot's mean distance rate (a ramp: the spring's force stays smooth)
        const double pivotRate = std::max(double(settings_.releaseRate),
                                          std::abs(blendDistance_ - (to.position - player).norm()) /
                                              double(settings_.modeBlendTime));
        const DistanceLimit limit =
            updatedDistanceLimit(DistanceLimit{losLimit_, losHeldFor_}, allowed,
                                 (to.position - player).norm(), dt, 0.0, pivotRate);
        losLimit_ = limit.limit;
        losHeldFor_ = limit.heldFor;
        pivotReleaseRate_ = losLimit_ != kNoLimit ? pivotRate : 0.0;
      } else if (testable) {
        // a release begun in a pivot goes on at its rate; a new pull-in restores the hysteresis
        const bool pivotRelease = pivotReleaseRate_ > 0.0;
        const DistanceLimit limit = updatedDistanceLimit(
            DistanceLimit{losLimit_, losHeldFor_}, allowed, (to.position - player).norm(), dt,
            pivotRelease ? 0.0 : double(settings_.releaseDelay),
            pivotRelease ? pivotReleaseRate_ : double(settings_.releaseRate));
        if (allowed <= losLimit_ || limit.limit == kNoLimit) pivotReleaseRate_ = 0.0;
        losLimit_ = limit.limit;
        losHeldFor_ = limit.heldFor;
      } else {
        ++diagnostics_.ignoredReports;
      }
      from.position = limitAlongLine(previousPlayer, from.position, losLimit_);
      to.position = limitAlongLine(player, to.position, losLimit_);
    }
  } else {
    losLimit_ = kNoLimit;  // no sweeps reported: the thesis's model
    losHeldFor_ = 0.0;
  }
  // the pull-in: the camera's distance to the focus is kept within a limit that follows the
  // distance limit with a fast, acceleration-bounded spring; while the camera is inside it, it
  // starts over from the camera's own distance and rate (a shadow), so binding is smooth
  const bool pulling = lineTracked && losLimit_ != kNoLimit;
  if (!pulling) {
    pullIn_ = kNoLimit;
    pullInRate_ = 0.0;
    pinned_ = false;
  }

  Eigen::Vector3d penalty = Eigen::Vector3d::Zero();
  if (collisionPending_) {
    penalty = penaltyForce(collisionAvg_, collisionSubstep_, settings_.sphereRadius,
                           settings_.penaltyStiffness);
    collisionPending_ = false;
  }

  // the current-position sweep proves the camera's own line free
  const int currentSweep = static_cast<int>(SweepKind::Current);
  if (sweepPending_[currentSweep]) {
    sweepPending_[currentSweep] = false;
    const SweepD sweep{sweepFrom_[currentSweep], sweepTo_[currentSweep],
                       sweepRadius_[currentSweep]};
    if (sweepLength(sweep) > 0.0 && sweep.radius > 0.0) {
      freeCapsules[freeCount++] =
          freeCapsule(sweep, sweepContact_[currentSweep], nearSphereRadius_);
    } else {
      ++diagnostics_.ignoredReports;
    }
  }

  // 4. servo forces and leap-frog over equal sub-steps, the target moving from the
  //    previous to the new desired pose (sampled at each sub-step's start time)
  const int n = substepCount(dt, settings_.maxSubstep);
  const double h = dt / n;
  updateStepCoefficients(h);
  const StepCoefficients& c = step_;
  const double omega = settings_.pullInFrequency;
  const double maxPullIn = settings_.pullInMaxAcceleration;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    const Eigen::Vector3d targetPos = from.position + (to.position - from.position) * s;
    if (pulling) {
      const Eigen::Vector3d focus = previousPlayer + (player - previousPlayer) * s;
      const Eigen::Vector3d offset = position_ - focus;
      const double r = offset.norm();
      // the spring's target inside the limit: the camera is free to follow it inwards
      if (pinned_ && (targetPos - focus).norm() < std::min(pullIn_, losLimit_) - kPinTolerance)
        pinned_ = false;
      if (!pinned_ && !(pullIn_ <= r)) {  // inactive or ahead of the camera: shadow it
        pullIn_ = r;
        pullInRate_ = r > 0.0 ? (velocity_ - playerVelocity_).dot(offset / r) : 0.0;
      }
      const PullIn p = pulledIn(PullIn{pullIn_, pullInRate_}, losLimit_, omega, maxPullIn, h);
      pullIn_ = p.distance;
      pullInRate_ = p.rate;
    }
    const double targetYaw = from.yawDeg + (to.yawDeg - from.yawDeg) * s;
    const double targetPitch = from.pitchDeg + (to.pitchDeg - from.pitchDeg) * s;
    const Eigen::Vector3d force = positionForce(c.kPos, targetPos, position_) + penalty;
    leapfrogStep(position_, velocity_, force, c.decayPos, c.gPos, h);
    leapfrogStep(yaw_, yawVelocity_, yawForce(c.kYaw, targetYaw, yaw_), c.decayYaw, c.gYaw, h);
    leapfrogStep(pitch_, pitchVelocity_, pitchForce(c.kPitch, targetPitch, pitch_), c.decayPitch,
                 c.gPitch, h);
    if (pitch_ > kPitchLimitDeg || pitch_ < -kPitchLimitDeg) {
      pitch_ = clamp(pitch_, -kPitchLimitDeg, kPitchLimitDeg);
      pitchVelocity_ = 0.0;
    }
    if (pulling) {
      const Eigen::Vector3d focus =
          previousPlayer + (player - previousPlayer) * (static_cast<double>(i + 1) / n);
      // held at the distance only where that stays in a free capsule (a camera lagging off its
      // tested lines would be pushed sideways)
      if (pinned_) {
        const double r = (position_ - focus).norm();
        const Eigen::Vector3d held =
            r > 0.0 ? Eigen::Vector3d(focus + (position_ - focus) * (pullIn_ / r)) : position_;
        if (clampIntoCapsules(held, freeCapsules, freeCount) != held) pinned_ = false;
      }
      if (pinned_) {
        keepAtDistance(position_, velocity_, focus, playerVelocity_, pullIn_, pullInRate_);
      } else if (keepWithinDistance(position_, velocity_, focus, playerVelocity_, pullIn_,
                                    pullInRate_)) {
        pinned_ = (targetPos - focus).norm() >= std::min(pullIn_, losLimit_) - kPinTolerance;
      }
    }
  }

  // 4b. with sweeps reported the camera must end in the space they proved free: onto the free
  //     part of its line of sight when that is about to be blocked
  if (freeCount > 0) clampToLineOfSight(freeCapsules, freeCount);

  // 5. publish the query shapes from the uncorrected desired pose; matrices
  previousDesired_ = desiredUncorrected_ = newDesired;
  desired_ = to;
  modeChanged_ = false;
  publish(player, newDesired);
  rebuildView();
}

}  // namespace gamecam
