// The camera's pipeline (fig. 4.2, right): validate, pad controls, desired pose, corrections by
// the selected avoidance stages, servo + penalty forces over leap-frog sub-steps, the line of
// sight's clamp, then the queries for the game and the matrices.
#include "camera_core.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "angles.h"
#include "control_routines.h"
#include "leapfrog.h"
#include "pad_controls.h"
#include "shot_model.h"
#include "view_matrices.h"

namespace gamecam::detail {

namespace {

bool finite(float v) { return std::isfinite(v); }

// The user's own third-person shot is framed up to this times its open-space height.
constexpr double kOwnShotSlack = 1.02;
// m beyond the subject's capsule grown by the near-plane sphere the line of sight's limit stops.
constexpr double kOutsideMargin = 0.1;
// m: a keep-out shorter than this (the free space ends at the camera) is not made.
constexpr double kMinKeepOut = 0.01;
// m the keep-out stops short of the proved space's end beyond the guard's extra radius.
constexpr double kKeepOutSlack = 0.01;
// deg: third person's lowered viewpoints go down from at most this elevation.
constexpr double kLoweredFromDeg = 30.0;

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
      static_cast<unsigned>(Avoidance::Ray | Avoidance::Sphere | Avoidance::Smart);
  static_assert(includes(Avoidance::Smart, Avoidance::Guard), "the known strategies");
  if ((static_cast<unsigned>(strategies) & ~known) != 0u) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  avoidance_ = strategies;
  if (!uses(Avoidance::ViewpointSearch)) {
    search_.reset();
    retrace_.reset();
  }
  if (!uses(Avoidance::Guard)) guard_.reset();
}

const ViewProbe& CameraCore::viewProbe(int index) const {
  static const ViewProbe kNone{};
  if (index >= 0 && index < search_.probeCount()) return search_.probe(index);
  return index >= 0 && index < viewProbeCount() ? retrace_.probe() : kNone;
}

void CameraCore::reportViewProbe(int index, float contactDistance, std::uint32_t blockedTargets) {
  if (index < 0 || index >= viewProbeCount() || !finite(contactDistance) ||
      contactDistance < 0.0f) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  if (index < search_.probeCount()) {
    search_.report(index, contactDistance, blockedTargets);
  } else {
    retrace_.report(contactDistance);
  }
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
  return which == SweepKind::Motion ? guard_.sweep() : lineOfSight_.sweep(which);
}

void CameraCore::reportSweep(SweepKind which, float contactDistance,
                             const Eigen::Vector3f& normal) {
  const int i = static_cast<int>(which);
  if (i < 0 || i >= kNumSweeps || !finite(contactDistance) || contactDistance < 0.0f ||
      !normal.allFinite()) {
    ++diagnostics_.rejectedInputs;
    return;
  }
  if (which == SweepKind::Motion) {
    guard_.report(contactDistance, normal.cast<double>());
  } else {
    lineOfSight_.report(which, contactDistance);
  }
}

void CameraCore::snapToDesired() {
  if (!initialized_) return;  // the first update places the camera anyway
  putAt(desired_);
  rebuildView();
}

void CameraCore::putAt(const Pose& pose) {
  motionLimit_.reset();
  guard_.reset();  // its contact was found from where the camera was
  lineOfSight_.placed();
  body_ = Body{pose.position, Eigen::Vector3d::Zero(), pose.yawDeg, 0.0, pose.pitchDeg, 0.0};
}

void CameraCore::update(float elapsedSeconds, const Eigen::Vector3f& playerPosition,
                        const Eigen::Vector3f& playerOrientation, const PadInput& pad) {
  Frame f;
  if (!acceptInput(elapsedSeconds, playerPosition, playerOrientation, pad, f)) return;  // 1
  trackPlayer(f);
  applyPadControls(f, pad);  // 2
  const bool searching = uses(Avoidance::ViewpointSearch);
  if (searching) retrace_.record(f.player);
  if (initialized_) lineOfSight_.beginUpdate(f, body_, settings_.lineOfSight, !searching);
  // 3: the routine's pose, pivoted around the player on a switch, or the search's viewpoint
  const Pose routine = routineDesired(f.player);
  const SearchContext context = searchContext(f, routine);
  Pose desired = lineOfSight_.pivoted(routine, f, settings_.lineOfSight);
  if (initialized_ && searching) {
    desired = search_.steer(f, context, routine, settings_.search);
    // the way out left along another line: what limited the old one does not limit it
    if (search_.exitTurned()) lineOfSight_.forgetLine();
  }
  if (!initialized_) {
    placeAtDesired(f, desired, context);
    return;
  }
  lineOfSight_.trackOffset(f, previousDesired_.position, desired.position,
                           settings_.lineOfSight.lookAheadTime);
  Target target = correctedTarget(f, desired, context);  // 4
  const bool retracing = retraced(f, context, target);
  if (searching && search_.exiting()) limitExit(f, context);
  motionLimit_.begin(body_);
  integrate(f, target, sphere_.takePenalty(settings_.sphere), retracing);  // 5
  const bool guarded = constrain(f, context, target, retracing);           // 6
  // a flight into the head that meets geometry ends in the head at once (first person is not
  // judged for cuts; followed on, the path would go through)
  if (guarded && entering()) {
    search_.finishEnter();
    putAt(routine);
  }
  // held outside the line of sight's free space a while, the camera goes back along the
  // player's trail; where that ends the search plans on from the camera
  if (retrace_.track(aiming(f) && uses(Avoidance::Guard), !lineOfSight_.free(body_.position),
                     f.dt) &&
      aiming(f)) {
    search_.restartFrom(context, settings_.search);
  }
  previousDesired_ = desired;
  desired_ = target.to;
  modeChanged_ = false;
  publish(f, desired, context);  // 7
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

SearchContext CameraCore::searchContext(const Frame& f, const Pose& routine) const {
  SearchContext c;
  if (mode_ == CamMode::Isometric) {
    c.baseHeadingDeg = std::atan2(-icLookDir_.z(), -icLookDir_.x()) * kRadToDeg;
    c.baseElevationDeg = std::asin(clamp(-icLookDir_.y(), -1.0, 1.0)) * kRadToDeg;
    c.userDistance = icDistance_;
  } else {
    c.baseHeadingDeg = desiredYawCont_ + 180.0;
    c.baseElevationDeg = tpcAngle_;
    c.loweredFromDeg = kLoweredFromDeg;
    c.userDistance = tpcDistance_;
  }
  const ViewpointSearchSettings& s = settings_.search;
  c.subject = subjectAt(f.player, settings_.subject);
  c.lens = Lens{std::tan(0.5 * fovYDeg_ * kDegToRad), double(settings_.nearPlane)};
  const double open = openShotHeight(c.subject, tpcDistance_, tpcAngle_, c.lens);
  c.allowedHeight = mode_ == CamMode::ThirdPerson
                        ? std::max(double(s.maxScreenHeight), s.closeShotSlack * open)
                        : double(s.maxScreenHeight);
  // the user's own distance counts as framed even where the margin would not allow it
  c.framingLimit = std::max(s.framingMargin * c.allowedHeight,
                            mode_ == CamMode::ThirdPerson ? kOwnShotSlack * open : 0.0);
  c.nearRadius = nearSphereRadius_;
  c.camera = body_.position;
  c.routineYawDeg = routine.yawDeg;
  c.plannedFree = lineOfSight_.pendingDesiredFree();
  return c;
}

bool CameraCore::following(const Frame& f) const {
  // out of and into the head: the path followed exactly
  return (aiming(f) && search_.exiting()) || entering();
}

bool CameraCore::entering() const { return uses(Avoidance::ViewpointSearch) && search_.entering(); }

bool CameraCore::aiming(const Frame& f) const {
  return uses(Avoidance::ViewpointSearch) && f.mode != CamMode::FirstPerson &&
         search_.status().active;
}

void CameraCore::placeAtDesired(const Frame& f, const Pose& desired, const SearchContext& context) {
  initialized_ = true;
  modeChanged_ = false;
  ray_.reset();
  sphere_.reset();
  guard_.reset();
  motionLimit_.reset();
  retrace_.reset();
  lineOfSight_.start(desired.position - f.player);
  previousDesired_ = desired_ = desired;
  body_ =
      Body{desired.position, Eigen::Vector3d::Zero(), desired.yawDeg, 0.0, desired.pitchDeg, 0.0};
  publish(f, desired, context);
}

Target CameraCore::correctedTarget(const Frame& f, const Pose& desired,
                                   const SearchContext& context) {
  Target t{previousDesired_, desired};
  if (f.modeChanged) t.from.yawDeg = nearestEquivalent(t.from.yawDeg, desired.yawDeg);
  // the reported ray hit corrects the previous and the new desired pose alike
  ray_.correct(f, desired.position, settings_.ray, icLookDir_, t, diagnostics_.ignoredReports);
  // the flight into the head is followed exactly: a line of sight blocked near the player
  // would have it jump to the limit, through what blocks it (the guard stops it at that
  // instead, and the camera goes into the head at once)
  if (entering()) return t;
  // the swept line of sight limits the distance at both ends of the interpolation
  LineOfSightUpdate los;
  if (uses(Avoidance::ViewpointSearch)) {  // the search steers: turns, switches, never inside
    los.lineTurns = search_.swinging();
    los.holdOnSwitch = false;
    // a line blocked nearer than a framed shot is no shot anyway: the camera is not pulled in
    // there (it dove tens of metres into traps behind walls) but the search swings
    los.floor = los.rescueFloor = settings_.subject.radius + nearSphereRadius_ + kOutsideMargin;
    if (!search_.exiting() && search_.status().active) {
      los.floor = std::max(los.floor, std::min((desired.position - f.player).norm(),
                                               search_.keptDistance(context, desired.position)));
    }
  }
  lineOfSight_.limitTarget(f, desired_.position, settings_.lineOfSight, nearSphereRadius_, los, t,
                           diagnostics_.ignoredReports);
  return t;
}

void CameraCore::limitExit(const Frame& f, const SearchContext& context) {
  // the way out of the head is followed exactly only while nothing limits its line too near
  const double limit = lineOfSight_.limit();
  if (limit == kNoLimit) return;
  const bool outside = limit > (body_.position - f.player).norm();
  // a limit that still leaves a framed shot brings the way's end in; one too near for it makes
  // the way wait in the head for another line, or (it cannot) brings the end in all the same
  const bool framed = limit >= search_.keptDistance(context, search_.exitEnd());
  if (outside && framed && search_.shortenExit(context, limit)) return;
  if (search_.holdExit(settings_.search)) return;
  if (outside && !framed && search_.shortenExit(context, limit)) return;
  search_.abandonExit(context);  // else the spring takes the camera on
}

bool CameraCore::retraced(const Frame& f, const SearchContext& context, Target& t) {
  if (!retrace_.active()) return false;
  if (entering()) {  // the flight into the head goes its own way, from where the camera is
    retrace_.stop();
    return false;
  }
  // not to a trail point nearer the player than a framed shot (the camera would dive into the
  // player): the newest one further away; none: the camera has come round, the search plans on
  const double kept = std::max(search_.keptDistance(context, body_.position),
                               settings_.subject.radius + nearSphereRadius_ + kOutsideMargin);
  Eigen::Vector3d crumb;
  if (!retrace_.target(f.player, kept, crumb)) {
    if (!retrace_.reachedAny()) return false;
    retrace_.stop();
    search_.restartFrom(context, settings_.search);
    return false;
  }
  t.from.position = t.to.position = crumb;
  return true;
}

namespace {
// The target's orientation replaced by the look at `focus` from `eye` (kept where the two are
// too close to tell a direction; the heading kept where the eye is straight above or below).
void aimAt(Pose& target, const Eigen::Vector3d& eye, const Eigen::Vector3d& focus,
           double currentYawDeg) {
  const Eigen::Vector3d d = focus - eye;
  const double horizontal = std::hypot(d.x(), d.z());
  if (d.norm() < 0.3) return;
  if (horizontal > 0.2) {
    target.yawDeg = nearestEquivalent(std::atan2(d.z(), d.x()) * kRadToDeg, currentYawDeg);
  }
  target.pitchDeg =
      clamp(std::atan2(d.y(), horizontal) * kRadToDeg, -kPitchLimitDeg, kPitchLimitDeg);
}
}  // namespace

void CameraCore::integrate(const Frame& f, const Target& target, const Eigen::Vector3d& penalty,
                           bool retracing) {
  const int n = substepCount(f.dt, settings_.maxSubstep);
  const double h = f.dt / n;
  if (h != step_.h) {
    step_ = stepCoefficients(settings_, h);
    aimStep_ = stepCoefficients(settings_, h, settings_.search.aimStiffness);
    exitAimStep_ = stepCoefficients(settings_, h, settings_.search.exitAimStiffness);
  }
  const bool aim = aiming(f);
  const bool follow = following(f);
  // (nor does the line of sight hold the flight into the head back: the camera would jump on
  // to the path where it came past it)
  const bool sight = !retracing && !entering();
  // a retrace drives the camera its own way, past the line of sight: its pull-in shadows the
  // camera anew afterwards (one kept from before would pull it in from a stale distance)
  if (retracing) lineOfSight_.placed();
  // a followed path goes on from where the camera is (the last desired pose may lie elsewhere:
  // first person's spring lags a walking player's head by metres)
  const Eigen::Vector3d start = body_.position;
  for (int i = 0; i < n; ++i) {  // the target sampled at each sub-step's start time
    const double s = static_cast<double>(i) / n;
    Pose at = target.at(s);
    if (aim) aimAt(at, body_.position, f.playerAt(s), body_.yaw);
    // (a retrace leaves the line of sight: its pull-in would take the camera through the wall)
    if (sight) lineOfSight_.beforeSubstep(f, body_, at.position, s, h, settings_.lineOfSight);
    // (out of the head faster: the view turns round to the player while the camera leaves)
    integrateSubstep(body_, aim ? (follow ? exitAimStep_ : aimStep_) : step_, at, penalty);
    if (follow) {
      body_.velocity = (target.to.position - start) / f.dt;
      body_.position = start + (target.to.position - start) * (static_cast<double>(i + 1) / n);
    }
    if (sight) {
      lineOfSight_.afterSubstep(f, body_, at.position, static_cast<double>(i + 1) / n);
    }
  }
}

bool CameraCore::constrain(const Frame& f, const SearchContext& context, const Target& target,
                           bool retracing) {
  if (aiming(f)) {  // the search: never nearer the subject than a framed shot
    Eigen::Vector3d out;
    const bool tooNear =
        search_.keepOut(body_, f, context, (target.to.position - f.player).norm(), out);
    // out only as far as space a sweep proved free (a camera come in beside a pillar goes out
    // as far as the pillar lets it), short of its end by what the guard's sphere exceeds the
    // near-plane sphere it was proved for: else the guard, keeping its larger sphere off the
    // same geometry, pushes the camera back in (in a tight spot they shook it by 5-8 cm at
    // ~20 Hz)
    if (tooNear) {
      const double clearance =
          uses(Avoidance::Guard)
              ? std::max(0.0, double(settings_.guard.radius) - nearSphereRadius_) + kKeepOutSlack
              : 0.0;
      out = lineOfSight_.freeTowards(body_.position, out, clearance);
    }
    if (tooNear && (out - body_.position).norm() > kMinKeepOut) {
      search_.moveOut(body_, f, out, settings_.guard.rescueSpeed,
                      settings_.search.keepOutAcceleration);
    } else {
      search_.holdOut();
    }
  }
  if (!uses(Avoidance::Guard)) {  // the line of sight's clamp
    lineOfSight_.clamp(body_, diagnostics_);
    return false;
  }
  // the guard keeps the camera out of geometry and moves it out gradually should it be near; a
  // camera off the space the sweeps proved free goes back there, as gradually, but not across
  // the guard's plane
  // (the rescue first, not on a path followed exactly: the capsules were proved around where
  // the camera was; the guard's sweep went its way too)
  if (!following(f) && !retracing) {
    lineOfSight_.rescue(body_, f.player, f.dt, settings_.guard.rescueSpeed,
                        settings_.guard.rescueAcceleration);
  }
  bool guarded = guard_.constrain(body_, f.dt, settings_.guard);
  // no correction shows as a cut (first person and the way into it follow their own paths)
  if (f.mode == CamMode::FirstPerson || entering()) {
    motionLimit_.track(body_, f.dt);
  } else if (motionLimit_.limit(body_, f.dt, settings_.guard.maxAcceleration)) {
    guarded = guard_.keepPlane(body_) || guarded;
  }
  if (guarded) {
    ++diagnostics_.guardContacts;
    // a way out of the head that meets geometry is left to the spring (followed on, it would
    // go on through)
    search_.abandonExit(context);
  }
  return guarded;
}

void CameraCore::publish(const Frame& f, const Pose& uncorrected, const SearchContext& context) {
  ray_.publish(uses(Avoidance::Ray), mode_, f.player, uncorrected, icLookDir_, settings_.ray);
  search_.publish(uses(Avoidance::ViewpointSearch), f, context, settings_.search);
  const bool retracing = retrace_.active() && retrace_.reachedAny();
  const Eigen::Vector3d aim =
      retracing ? desired_.position : lineOfSight_.limitedDesired(f.player, uncorrected.position);
  // on the way out of the head the desired line is tested to where the way ends, so a way
  // blocked further on is left while the camera is still slow
  const Eigen::Vector3d tested = search_.exiting() ? search_.exitEnd() : uncorrected.position;
  // where one more update like the last (its sub-steps) takes the spring towards `aim` held still
  const int n = step_.h > 0.0 && lastDt_ > 0.0 ? substepCount(lastDt_, settings_.maxSubstep) : 0;
  const Body ahead = predictedBody(body_, step_, aim, n);
  Eigen::Vector3d current =
      ahead.position + ahead.velocity * double(settings_.lineOfSight.sweepLookAhead);
  if (uses(Avoidance::ViewpointSearch)) {
    // tested out to the desired distance: the keep-out moves a camera that came in too near
    // out along its line only into space a sweep proved free
    const Eigen::Vector3d along = current - f.player;
    const double reach = (aim - f.player).norm(), r = along.norm();
    if (r > 1e-6 && r < reach) current = f.player + along * (reach / r);
  }
  lineOfSight_.publish(uses(Avoidance::LineOfSight), !uses(Avoidance::ViewpointSearch), f, tested,
                       current, settings_.lineOfSight);
  // the guard sweeps where the spring will take the camera, kept within the line of sight's
  // limit as the pull-in will keep it
  // (a path followed exactly goes on at its own velocity)
  // (the flight in goes with the player from its first update, when the body has not yet)
  const Eigen::Vector3d velocity = entering() ? search_.enterVelocity() : body_.velocity;
  const Eigen::Vector3d spring =
      following(f) ? Eigen::Vector3d(body_.position + velocity * lastDt_) : ahead.position;
  const Eigen::Vector3d nextFocus = f.player + f.playerVelocity * lastDt_;
  // (pulled in: as far as the pull-in gets, not the limit it heads for)
  Eigen::Vector3d next =
      retracing || entering() ? spring
      : lineOfSight_.pulling() && !following(f)
          ? lineOfSight_.predictedPullIn(f, body_, step_, aim, n, settings_.lineOfSight)
          : limitAlongLine(nextFocus, spring, lineOfSight_.limit());
  // and where the line of sight's rescue will move it from there
  if (uses(Avoidance::Guard) && !following(f) && !retracing) {
    next += lineOfSight_.rescueStep(next, nextFocus, lastDt_, settings_.guard.rescueSpeed,
                                    settings_.guard.rescueAcceleration);
  }
  guard_.publish(uses(Avoidance::Guard), body_.position, next, lastDt_, settings_.guard);
  retrace_.publish(body_.position);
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
