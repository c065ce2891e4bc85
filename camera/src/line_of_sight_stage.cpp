// The swept-sphere line of sight stage: reports -> distance limit -> pull-in -> clamp -> sweeps.
#include "line_of_sight_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "angles.h"
#include "control_routines.h"

namespace gamecam::detail {

namespace {
constexpr int kDesired = static_cast<int>(SweepKind::Desired);
constexpr int kCurrent = static_cast<int>(SweepKind::Current);
constexpr int kAhead = static_cast<int>(SweepKind::Ahead);
constexpr int kPath = static_cast<int>(SweepKind::Path);

bool testable(const SweepD& s) { return sweepLength(s) > 0.0 && s.radius > 0.0; }
}  // namespace

SphereSweep LineOfSightStage::sweep(SweepKind kind) const {
  const SweepD& s = sweeps_.published[static_cast<int>(kind)];
  return SphereSweep{s.from.cast<float>(), s.to.cast<float>(), static_cast<float>(s.radius)};
}

void LineOfSightStage::report(SweepKind kind, double contactDistance) {
  sweeps_.pending[static_cast<int>(kind)] = true;
  sweeps_.contact[static_cast<int>(kind)] = contactDistance;
}

double LineOfSightStage::pendingDesiredFree() const {
  if (!sweeps_.pending[kDesired]) return kNoLimit;
  const double length = sweepLength(sweeps_.published[kDesired]);
  return std::min(sweeps_.contact[kDesired], length);
}

bool LineOfSightStage::reported() const {
  return sweeps_.pending[0] || sweeps_.pending[1] || sweeps_.pending[2] || sweeps_.pending[3];
}

void LineOfSightStage::beginUpdate(const Frame& f, const Body& body, const LineOfSightSettings& s,
                                   bool pivot) {
  const bool any = reported();
  if (pivot && f.modeChanged && any && s.modeBlendTime > 0.0f &&
      sweeps_.mode != CamMode::FirstPerson && f.mode != CamMode::FirstPerson &&
      (body.position - f.player).norm() > 1e-6) {
    blending_ = true;  // pivot from where the camera is
    pivot_.elapsed = 0.0;
    pivot_.distance = (body.position - f.player).norm();
    pivot_.direction = (body.position - f.player) / pivot_.distance;
  } else if (!any || (f.modeChanged && sweeps_.mode != f.mode)) {
    blending_ = false;
  }
}

Pose LineOfSightStage::pivoted(const Pose& routine, const Frame& f, const LineOfSightSettings& s) {
  if (!blending_) return routine;
  pivot_.elapsed += f.dt;
  const double k = smoothstep(pivot_.elapsed / s.modeBlendTime);
  const Eigen::Vector3d offset = routine.position - f.player;
  const double distance = offset.norm();
  if (k >= 1.0 || !(distance > 1e-6)) {
    blending_ = false;
    return routine;
  }
  const Eigen::Vector3d u = slerpDirection(pivot_.direction, offset / distance, k);
  Pose blended;
  blended.position = f.player + u * (pivot_.distance + (distance - pivot_.distance) * k);
  // looking at the player from there; the yaw kept next to the routine's continuous yaw
  const double yaw = std::atan2(-u.z(), -u.x()) * kRadToDeg;
  blended.yawDeg = routine.yawDeg + wrap180(yaw - routine.yawDeg);
  blended.pitchDeg = detail::clamp(std::asin(detail::clamp(-u.y(), -1.0, 1.0)) * kRadToDeg,
                                   -kPitchLimitDeg, kPitchLimitDeg);
  return blended;
}

void LineOfSightStage::trackOffset(const Frame& f, const Eigen::Vector3d& previousDesired,
                                   const Eigen::Vector3d& newDesired, double lookAheadTime) {
  const Eigen::Vector3d offset = newDesired - f.player;
  predictedOffset_ = f.modeChanged ? offset
                                   : extrapolatedOffset(previousDesired - f.previousPlayer, offset,
                                                        lookAheadTime / f.dt);
}

void LineOfSightStage::start(const Eigen::Vector3d& offset) {
  for (bool& pending : sweeps_.pending) pending = false;
  predictedOffset_ = offset;
}

void LineOfSightStage::forgetLine() {
  sweeps_.pending[kDesired] = false;
  limit_ = DistanceLimit{};
  pullIn_ = PullIn{};
  pinned_ = false;
}

void LineOfSightStage::placed() {
  pullIn_ = PullIn{};
  pinned_ = false;
  rescueSpeed_ = 0.0;
}

bool LineOfSightStage::aheadReachable(std::uint64_t& ignored) {
  if (!sweeps_.pending[kPath]) return true;
  sweeps_.pending[kPath] = false;
  const SweepD& sweep = sweeps_.published[kPath];
  const double length = sweepLength(sweep);
  const double contact = sweeps_.contact[kPath];
  if (!testable(sweep)) {
    ++ignored;
    aheadPathFraction_ = 1.0;
    return true;
  }
  const double free = sweepHit(contact, length) ? contact : length;
  aheadPathFraction_ = free / length;
  return aheadStart_ <= free + std::max(1e-4, 1e-6 * length);
}

double LineOfSightStage::aheadAllowed(bool usable, std::uint64_t& ignored) {
  if (!sweeps_.pending[kAhead]) return kNoLimit;
  sweeps_.pending[kAhead] = false;
  const SweepD& sweep = sweeps_.published[kAhead];
  const double length = sweepLength(sweep);
  const double contact = sweeps_.contact[kAhead];
  if (!testable(sweep)) {
    ++ignored;
    return kNoLimit;
  }
  if (usable && contact > 0.0 && sweepHit(contact, length)) {
    // a player backing towards the camera brings its contact closer without the line moving onto
    // anything new (the desired sweep measures that blocker now): that part of the prediction is
    // added back
    const SweepD& d = sweeps_.published[kDesired];
    const Eigen::Vector3d line = d.to - d.from;
    const double towards = line.norm() > 0.0 ? (sweep.from - d.from).dot(line) / line.norm() : 0.0;
    return contact + std::max(0.0, towards);
  }
  return kNoLimit;
}

void LineOfSightStage::updateLimit(double allowed, double fullDistance, double dt, bool lineTurns,
                                   const LineOfSightSettings& s) {
  if (blending_) {  // the line itself turns: follow its contact without a hold, released at the
                    // pivot's mean distance rate (a ramp: the spring's force stays smooth)
    const double pivotRate = std::max(
        double(s.releaseRate), std::abs(pivot_.distance - fullDistance) / double(s.modeBlendTime));
    limit_ = updatedDistanceLimit(limit_, allowed, fullDistance, dt, 0.0, pivotRate);
    pivotReleaseRate_ = limit_.limit != kNoLimit ? pivotRate : 0.0;
    return;
  }
  if (lineTurns) {  // turned by another stage: no hold, released at the release rate
    limit_ = updatedDistanceLimit(limit_, allowed, fullDistance, dt, 0.0, s.releaseRate);
    return;
  }
  // a release begun in a pivot goes on at its rate; a new pull-in restores the hysteresis
  const bool pivotRelease = pivotReleaseRate_ > 0.0;
  const DistanceLimit next = updatedDistanceLimit(
      limit_, allowed, fullDistance, dt, pivotRelease ? 0.0 : double(s.releaseDelay),
      pivotRelease ? pivotReleaseRate_ : double(s.releaseRate));
  if (allowed <= limit_.limit || next.limit == kNoLimit) pivotReleaseRate_ = 0.0;
  limit_ = next;
}

bool LineOfSightStage::limitDesired(const Frame& f, double allowed,
                                    const Eigen::Vector3d& heldDesired,
                                    const LineOfSightSettings& s, double nearRadius,
                                    const LineOfSightUpdate& update, Target& target,
                                    std::uint64_t& ignored) {
  sweeps_.pending[kDesired] = false;
  const SweepD& sweep = sweeps_.published[kDesired];
  const double length = sweepLength(sweep);
  const double contact = sweeps_.contact[kDesired];
  if (testable(sweep)) capsules_[capsuleCount_++] = freeCapsule(sweep, contact, nearRadius);
  allowed = std::min(sweepHit(contact, length) ? contact : kNoLimit, allowed);
  if (sweeps_.mode != f.mode && update.holdOnSwitch) {  // the previous mode's line: hold still
    ++ignored;                                          // until this one answers
    limit_ = DistanceLimit{};
    target.from.position = target.to.position = heldDesired;
    return false;
  }  // (when another stage steers the switch the line turns on continuously: it is tracked)
  if (testable(sweep)) {
    updateLimit(allowed, (target.to.position - f.player).norm(), f.dt, update.lineTurns, s);
  } else {
    ++ignored;
  }
  target.from.position = limitAlongLine(f.previousPlayer, target.from.position, effectiveLimit());
  target.to.position = limitAlongLine(f.player, target.to.position, effectiveLimit());
  return true;
}

double LineOfSightStage::effectiveLimit() const {
  return limit_.limit == kNoLimit ? kNoLimit : std::max(limit_.limit, floor_);
}

void LineOfSightStage::addCapsule(SweepKind kind, double nearRadius, std::uint64_t& ignored) {
  const int i = static_cast<int>(kind);
  if (!sweeps_.pending[i]) return;
  sweeps_.pending[i] = false;
  if (testable(sweeps_.published[i])) {
    capsules_[capsuleCount_++] = freeCapsule(sweeps_.published[i], sweeps_.contact[i], nearRadius);
  } else {
    ++ignored;
  }
}

void LineOfSightStage::limitTarget(const Frame& f, const Eigen::Vector3d& heldDesired,
                                   const LineOfSightSettings& s, double nearRadius,
                                   const LineOfSightUpdate& update, Target& target,
                                   std::uint64_t& ignored) {
  capsuleCount_ = 0;
  floor_ = update.floor;
  rescueFloor_ = update.rescueFloor;
  // the look-ahead's contact, when it has one for this mode's line (a sphere touching already at
  // its start, e.g. a predicted focus inside a wall the player will stop at, tells nothing)
  const bool reachable = aheadReachable(ignored);
  const double allowed = aheadAllowed(reachable && sweeps_.mode == f.mode, ignored);
  bool lineTracked = false;  // this update limits the distance along this mode's line
  if (sweeps_.pending[kDesired]) {
    lineTracked = limitDesired(f, allowed, heldDesired, s, nearRadius, update, target, ignored);
  } else {
    limit_ = DistanceLimit{};  // no sweeps reported: the thesis's model
  }
  // the pull-in: the camera's distance to the focus is kept within a limit that follows the
  // distance limit with a fast, acceleration-bounded spring; while the camera is inside it, it
  // starts over from the camera's own distance and rate (a shadow), so binding is smooth; not in
  // first person, whose eye is not on a line from the focus (held on one as the focus fell into
  // it, the camera kept a velocity of 190 m/s and left 2.7 m through the floor when let go)
  pulling_ = lineTracked && limit_.limit != kNoLimit && f.mode != CamMode::FirstPerson;
  if (!pulling_) {
    pullIn_ = PullIn{};
    pinned_ = false;
  }
  addCapsule(SweepKind::Current, nearRadius, ignored);
}

void LineOfSightStage::beforeSubstep(const Frame& f, const Body& body,
                                     const Eigen::Vector3d& targetPosition, double s, double h,
                                     const LineOfSightSettings& settings) {
  if (!pulling_) return;
  const Eigen::Vector3d focus = f.playerAt(s);
  const Eigen::Vector3d offset = body.position - focus;
  const double r = offset.norm();
  // the spring's target inside the limit: the camera is free to follow it inwards
  if (pinned_ && (targetPosition - focus).norm() <
                     std::min(pullIn_.distance, effectiveLimit()) - kPinTolerance) {
    pinned_ = false;
  }
  if (!pinned_ && !(pullIn_.distance <= r)) {  // inactive or ahead of the camera: shadow it
    pullIn_.distance = r;
    pullIn_.rate = r > 0.0 ? (body.velocity - f.playerVelocity).dot(offset / r) : 0.0;
  }
  pullIn_ = pulledIn(pullIn_, effectiveLimit(), settings.pullInFrequency,
                     settings.pullInMaxAcceleration, h);
}

void LineOfSightStage::afterSubstep(const Frame& f, Body& body,
                                    const Eigen::Vector3d& targetPosition, double sEnd) {
  if (!pulling_) return;
  const Eigen::Vector3d focus = f.playerAt(sEnd);
  // held at the distance only where that stays in a free capsule (a camera lagging off its
  // tested lines would be pushed sideways)
  if (pinned_) {
    const double r = (body.position - focus).norm();
    const Eigen::Vector3d held =
        r > 0.0 ? Eigen::Vector3d(focus + (body.position - focus) * (pullIn_.distance / r))
                : body.position;
    if (clampIntoCapsules(held, capsules_, capsuleCount_) != held) pinned_ = false;
  }
  if (pinned_) {
    keepAtDistance(body.position, body.velocity, focus, f.playerVelocity, pullIn_.distance,
                   pullIn_.rate);
  } else if (keepWithinDistance(body.position, body.velocity, focus, f.playerVelocity,
                                pullIn_.distance, pullIn_.rate)) {
    pinned_ = (targetPosition - focus).norm() >=
              std::min(pullIn_.distance, effectiveLimit()) - kPinTolerance;
  }
}

Eigen::Vector3d LineOfSightStage::predictedPullIn(const Frame& f, const Body& body,
                                                  const StepCoefficients& c,
                                                  const Eigen::Vector3d& target, int substeps,
                                                  const LineOfSightSettings& settings) const {
  LineOfSightStage next = *this;  // a trial of the next update, on a copy
  Frame ahead = f;
  ahead.dt = c.h * substeps;
  ahead.previousPlayer = f.player;
  ahead.player = f.player + f.playerVelocity * ahead.dt;
  Body b = body;
  for (int i = 0; i < substeps; ++i) {
    const double s = static_cast<double>(i) / substeps;
    next.beforeSubstep(ahead, b, target, s, c.h, settings);
    springSubstep(b.position, b.velocity, c, target);
    next.afterSubstep(ahead, b, target, static_cast<double>(i + 1) / substeps);
  }
  return b.position;
}

bool LineOfSightStage::free(const Eigen::Vector3d& point) const {
  return insideCapsules(point, capsules_, capsuleCount_);  // (none proved: inside)
}

Eigen::Vector3d LineOfSightStage::freeTowards(const Eigen::Vector3d& from,
                                              const Eigen::Vector3d& to, double clearance) const {
  return freeAlongSegment(from, to, capsules_, capsuleCount_, clearance);
}

void LineOfSightStage::clamp(Body& body, CameraDiagnostics& diagnostics) {
  if (capsuleCount_ == 0) return;
  const Eigen::Vector3d clamped = clampIntoCapsules(body.position, capsules_, capsuleCount_);
  if (clamped == body.position) return;
  if ((clamped - body.position).norm() > kCutDistance) ++diagnostics.lineOfSightCuts;
  body.velocity = velocityAfterClamp(body.velocity, body.position, clamped);
  body.position = clamped;
  ++diagnostics.lineOfSightClamps;
}

bool LineOfSightStage::rescueTarget(const Eigen::Vector3d& position, const Eigen::Vector3d& focus,
                                    Eigen::Vector3d& clamped) const {
  clamped = capsuleCount_ > 0 ? clampIntoCapsules(position, capsules_, capsuleCount_) : position;
  // never towards a place nearer the focus than the rescue floor (into the player)
  return (clamped - position).norm() > 0.0 && !((clamped - focus).norm() < rescueFloor_);
}

LineOfSightStage::RescueMove LineOfSightStage::rescueMove(const Eigen::Vector3d& position,
                                                          const Eigen::Vector3d& focus, double dt,
                                                          double maxSpeed,
                                                          double acceleration) const {
  RescueMove move;
  Eigen::Vector3d clamped;
  if (rescueTarget(position, focus, clamped)) {
    // the speed grows at a bounded rate, and falls at it again before the end
    const double distance = (clamped - position).norm();
    move.speed = std::min(
        {maxSpeed, rescueSpeed_ + acceleration * dt, arrivingSpeed(distance, dt, acceleration)});
    move.direction = (clamped - position) / distance;
    move.step = move.direction * std::min(distance, move.speed * dt);
    return move;
  }
  // inside again (the capsules came to the camera): on to rest at that rate, while it stays in
  move.speed = std::max(0.0, rescueSpeed_ - acceleration * dt);
  if (!(move.speed > 0.0) || capsuleCount_ == 0) return RescueMove{};
  move.direction = rescueDirection_;
  const Eigen::Vector3d to = position + rescueDirection_ * (move.speed * dt);
  if (!free(to) || (to - focus).norm() < rescueFloor_) {
    return RescueMove{};
  }
  move.step = to - position;
  return move;
}

void LineOfSightStage::rescue(Body& body, const Eigen::Vector3d& focus, double dt, double maxSpeed,
                              double acceleration) {
  // no jump, no jerk: stopped dead where the capsules took the camera in at 12 m/s, it jerked
  // the camera by 45,000-66,000 m/s^3
  const RescueMove move = rescueMove(body.position, focus, dt, maxSpeed, acceleration);
  rescueSpeed_ = move.speed;
  rescueDirection_ = move.direction;
  if (!(move.step.squaredNorm() > 0.0)) return;
  const Eigen::Vector3d to = body.position + move.step;
  body.velocity = velocityAfterClamp(body.velocity, body.position, to);
  body.position = to;
}

Eigen::Vector3d LineOfSightStage::rescueStep(const Eigen::Vector3d& position,
                                             const Eigen::Vector3d& focus, double dt,
                                             double maxSpeed, double acceleration) const {
  return rescueMove(position, focus, dt, maxSpeed, acceleration).step;
}

Eigen::Vector3d LineOfSightStage::limitedDesired(const Eigen::Vector3d& player,
                                                 const Eigen::Vector3d& uncorrected) const {
  return limitAlongLine(player, uncorrected, effectiveLimit());
}

void LineOfSightStage::publish(bool enabled, bool lookAheadEnabled, const Frame& f,
                               const Eigen::Vector3d& uncorrected,
                               const Eigen::Vector3d& predictedCamera,
                               const LineOfSightSettings& s) {
  sweeps_.mode = f.mode;
  SweepD* p = sweeps_.published;
  p[kDesired].radius = enabled ? s.sweepRadius : 0.0;
  p[kCurrent].radius = enabled ? s.clampRadius : 0.0;
  p[kDesired].from = p[kCurrent].from = f.player;
  p[kDesired].to = uncorrected;
  p[kCurrent].to = predictedCamera;
  // the look-ahead: where the focus and the desired position will be in lookAheadTime
  const double lookAhead = s.lookAheadTime;
  const Eigen::Vector3d predicted =
      limitedDisplacement(f.playerVelocity * lookAhead, kMaxPrediction);
  p[kAhead].radius = p[kPath].radius =
      enabled && lookAheadEnabled && lookAhead > 0.0 ? double(s.sweepRadius) : 0.0;
  p[kPath].from = f.player;
  p[kPath].to = f.player + predicted;
  // as far along it as the last path report proved free (a player walking into a wall stops)
  aheadStart_ = predicted.norm() * aheadPathFraction_;
  p[kAhead].from = f.player + predicted * aheadPathFraction_;
  p[kAhead].to = p[kAhead].from + predictedOffset_;
}

}  // namespace gamecam::detail
