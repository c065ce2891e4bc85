// The viewpoint search: probe answers -> candidate scores -> target -> planned viewpoint.
#include "viewpoint_search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Geometry>
#include <limits>

#include "angles.h"
#include "control_routines.h"
#include "line_of_sight.h"

namespace gamecam::detail {

// The user's viewpoint first, then raised and lowered, swung at the user's elevation, swung and
// raised, swung and lowered. Offsets in degrees (heading: positive counter-clockwise from above).
const CandidateOffset kCandidateOffsets[kCandidates] = {
    {0, 0},     {0, 15},    {0, 30},     {0, 50},    {0, -15},   {0, -30},  {30, 0},
    {-30, 0},   {60, 0},    {-60, 0},    {90, 0},    {-90, 0},   {135, 0},  {-135, 0},
    {180, 0},   {45, 25},   {-45, 25},   {90, 30},   {-90, 30},  {135, 30}, {-135, 30},
    {180, 30},  {45, -15},  {-45, -15},  {90, -15},  {-90, -15},
};

namespace {

constexpr double kNever = -std::numeric_limits<double>::infinity();
constexpr double kNotGood = 10.0;    // added to the cost of a candidate that gives a bad shot
constexpr double kUnseenCost = 1.0;  // times the fraction of sight targets blocked
constexpr double kInsideMargin = 0.1;  // m beyond the grown capsule a viewpoint keeps
constexpr double kPathBackOff = 0.05;
constexpr double kLeadAngle = 12.0;         // deg the lead probe looks ahead along a swing
constexpr double kDirectPatience = 0.15;    // s a swing waits at a blocked way before going over
constexpr double kOverTopPatience = 0.3;    // s it waits over the top before giving up the target
constexpr double kUnreachableFor = 1.0;     // s a target with no free way is not chosen  // m the predicted focus stays short of a path contact

int bitCount(std::uint32_t v) {
  int n = 0;
  for (; v != 0u; v &= v - 1u) ++n;
  return n;
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

}  // namespace

void ViewpointSearch::report(int index, double contactDistance, std::uint32_t blockedTargets) {
  if (index < 0 || index >= probeCount_) return;
  pending_[index] = true;
  contact_[index] = contactDistance;
  blocked_[index] = blockedTargets;
}

void ViewpointSearch::reset() {
  running_ = false;
  restartChoice();
  for (bool& p : pending_) p = false;
  probeCount_ = 0;
  blending_ = swinging_ = false;
  pathKnown_ = false;
  planned_ = Planned{};
  status_ = ViewpointStatus{};
}

void ViewpointSearch::restartChoice() {
  for (CandidateState& c : candidates_) c = CandidateState{};
  target_ = 0;
  targetGood_ = true;
  userGoodFor_ = 0.0;
  way_ = Way::Direct;
  blockedFor_ = 0.0;
  leadClear_ = true;
  leadPending_ = false;
}

void ViewpointSearch::takeReports(const Frame& frame) {
  for (int i = 0; i < probeCount_; ++i) {
    if (!pending_[i]) continue;
    pending_[i] = false;
    const ViewProbe& p = probes_[i];
    const double length = (p.to - p.from).cast<double>().norm();
    const double free = std::clamp(contact_[i], 0.0, length);
    if (probeCandidate_[i] == kLeadProbe) {
      leadPending_ = true;
      leadFree_ = free;
      leadSeen_ = p.targetCount - bitCount(blocked_[i] & ((1u << p.targetCount) - 1u));
      continue;
    }
    if (probeCandidate_[i] == kPathProbe) {
      pathStop_ = (p.from + (p.to - p.from) * float(length > 0.0 ? free / length : 0.0))
                      .cast<double>();
      pathKnown_ = true;
      continue;
    }
    if (probeMode_ != frame.mode) continue;  // the previous mode's candidates
    CandidateState& c = candidates_[probeCandidate_[i]];
    c.known = true;
    c.free = free;
    c.probedAt = probedAt_;
    c.targets = p.targetCount;
    c.seen = p.targetCount - bitCount(blocked_[i] & ((1u << p.targetCount) - 1u));
  }
}

Eigen::Vector3d ViewpointSearch::predictedFocus(const Frame& frame,
                                                const ViewpointSearchSettings& s) const {
  const Eigen::Vector3d ahead =
      limitedDisplacement(frame.playerVelocity * double(s.predictionTime), kMaxPrediction);
  const double length = ahead.norm();
  if (!pathKnown_ || length < 0.01) return frame.player;
  // no further than the last path probe found free, short of its contact, so the probes from
  // there start clear of it
  const Eigen::Vector3d along = ahead / length;
  const double free = std::clamp((pathStop_ - frame.player).dot(along) - kPathBackOff, 0.0, length);
  return frame.player + along * free;
}

Eigen::Vector3d ViewpointSearch::direction(const SearchContext& ctx, double yawOffset,
                                           double elevationOffset,
                                           const ViewpointSearchSettings& s) const {
  const double h = (ctx.baseHeadingDeg + yawOffset) * kDegToRad;
  const double e = clamp(ctx.baseElevationDeg + elevationOffset, s.minElevation, s.maxElevation) *
                   kDegToRad;
  return {std::cos(e) * std::cos(h), std::sin(e), std::cos(e) * std::sin(h)};
}

void ViewpointSearch::start(const SearchContext& ctx) {
  // from where the camera is: its direction and distance from the focus
  const Eigen::Vector3d offset = ctx.camera - ctx.subject.focus;
  const double distance = offset.norm();
  planned_ = Planned{};
  if (distance > 1e-3) {
    const double heading = std::atan2(offset.z(), offset.x()) * kRadToDeg;
    const double elevation = std::asin(clamp(offset.y() / distance, -1.0, 1.0)) * kRadToDeg;
    const double horizontal = std::hypot(offset.x(), offset.z());
    planned_.yaw = horizontal > 1e-3 ? wrap180(heading - ctx.baseHeadingDeg) : 0.0;
    planned_.elevation = elevation - ctx.baseElevationDeg;
  }
  planned_.distance = distance;
  blendFrom_ = distance;
  blendElapsed_ = 0.0;
  blending_ = true;
  restartChoice();
  running_ = true;
}

void ViewpointSearch::rebase(const SearchContext& ctx) {
  // the same absolute direction, expressed against the new mode's viewpoint
  planned_.yaw = wrap180(baseHeading_ + planned_.yaw - ctx.baseHeadingDeg);
  planned_.elevation = baseElevation_ + planned_.elevation - ctx.baseElevationDeg;
  blendFrom_ = planned_.distance;
  blendElapsed_ = 0.0;
  blending_ = true;
  restartChoice();
}

bool ViewpointSearch::goodView(const Eigen::Vector3d& u, double free, int seen, int targets,
                               const SearchContext& ctx, const ViewpointSearchSettings& s) const {
  const Eigen::Vector3d eye = ctx.subject.focus + u * std::min(ctx.userDistance, free);
  const bool framed =
      screenHeightFrom(ctx.subject, eye, ctx.lens) <= s.framingMargin * ctx.allowedHeight;
  const bool inside = insideSubject(ctx.subject, eye, ctx.nearRadius + kInsideMargin);
  return framed && !inside && targets > 0 && double(seen) / targets >= s.minSeenFraction;
}

double ViewpointSearch::cost(int i, const SearchContext& ctx, const ViewpointSearchSettings& s,
                             bool& good) const {
  const CandidateState& c = candidates_[i];
  const CandidateOffset& o = kCandidateOffsets[i];
  const Eigen::Vector3d u = direction(ctx, o.yawDeg, o.elevationDeg, s);
  const double d = ctx.userDistance;
  const double later = std::min(d, c.free);
  const double seen = c.targets > 0 ? double(c.seen) / c.targets : 0.0;
  good = goodView(u, c.free, c.seen, c.targets, ctx, s) && c.unreachableUntil < clock_;
  const double elevation =
      clamp(ctx.baseElevationDeg + o.elevationDeg, s.minElevation, s.maxElevation) -
      ctx.baseElevationDeg;
  const Eigen::Vector3d plannedDir = direction(ctx, planned_.yaw, planned_.elevation, s);
  return s.yawCost * std::abs(o.yawDeg) / 90.0 + s.elevationCost * std::abs(elevation) / 45.0 +
         s.pullInCost * (d > 0.0 ? 1.0 - later / d : 0.0) +
         s.travelCost * angleBetween(plannedDir, u) / 90.0 + kUnseenCost * (1.0 - seen) +
         (good ? 0.0 : kNotGood);
}

void ViewpointSearch::choose(const SearchContext& ctx, const ViewpointSearchSettings& s,
                             double dt) {
  double costs[kCandidates];
  bool goods[kCandidates];
  bool fresh[kCandidates];
  for (int i = 0; i < kCandidates; ++i) {
    const CandidateState& c = candidates_[i];
    fresh[i] = c.known && clock_ - c.probedAt <= s.probeMaxAge;
    costs[i] = fresh[i] ? cost(i, ctx, s, goods[i]) : 0.0;
    if (!fresh[i]) goods[i] = false;
  }
  if (std::getenv("GC_DEBUG") && clock_ > std::atof(std::getenv("GC_DEBUG")) &&
      clock_ < std::atof(std::getenv("GC_DEBUG")) + 1.5) {
    std::fprintf(stderr, "t %.2f target %d\n", clock_, target_);
    for (int i = 0; i < kCandidates; ++i) {
      const CandidateState& c = candidates_[i];
      if (!fresh[i]) continue;
      std::fprintf(stderr, "  %2d (%4.0f %4.0f) free %5.2f age %.2f seen %d/%d good %d cost %.2f\n", i,
                   kCandidateOffsets[i].yawDeg, kCandidateOffsets[i].elevationDeg, c.free,
                   clock_ - c.probedAt, c.seen, c.targets, goods[i], costs[i]);
    }
  }
  userGoodFor_ = goods[0] ? userGoodFor_ + dt : 0.0;
  const bool targetFresh = fresh[target_];
  targetGood_ = targetFresh ? goods[target_] : (target_ == 0);
  int best = -1;
  for (int i = 0; i < kCandidates; ++i) {
    if (!fresh[i]) continue;
    // back to the user's viewpoint only once it has stayed good a while
    if (i == 0 && target_ != 0 && targetGood_ && userGoodFor_ < s.returnDelay) continue;
    if (best < 0 || costs[i] < costs[best]) best = i;
  }
  if (best < 0 || best == target_) return;
  const double margin = targetGood_ ? double(s.switchMargin) : 0.0;
  if (!targetFresh || costs[best] < costs[target_] - margin) {
    target_ = best;
    way_ = Way::Direct;
    blockedFor_ = 0.0;
    leadClear_ = true;
  }
}

CandidateOffset ViewpointSearch::waypoint(const ViewpointSearchSettings& s) const {
  const CandidateOffset& t = kCandidateOffsets[target_];
  if (way_ == Way::Direct) return t;
  const double top = double(s.maxElevation) - baseElevation_;
  const bool across = std::abs(wrap180(t.yawDeg - planned_.yaw)) > 1.0;
  if (across && planned_.elevation < top - 1.0) return {planned_.yaw, top};  // up first
  if (across) return {t.yawDeg, top};                                        // then across
  return t;                                                                  // then down
}

CandidateOffset ViewpointSearch::towards(const CandidateOffset& to, double angle,
                                         const ViewpointSearchSettings& s) const {
  const double dy = wrap180(to.yawDeg - planned_.yaw);
  const double de = to.elevationDeg - planned_.elevation;
  const double e = clamp(baseElevation_ + planned_.elevation, s.minElevation, s.maxElevation);
  const double arc = std::hypot(dy * std::max(0.1, std::cos(e * kDegToRad)), de);
  const double k = arc > angle ? angle / arc : 1.0;
  return {wrap180(planned_.yaw + dy * k), planned_.elevation + de * k};
}

void ViewpointSearch::takeLeadReport(const SearchContext& ctx, const ViewpointSearchSettings& s) {
  if (!leadPending_) return;
  leadPending_ = false;
  leadClear_ = goodView(direction(ctx, lead_.yawDeg, lead_.elevationDeg, s), leadFree_, leadSeen_,
                        kSightTargets, ctx, s);
}

void ViewpointSearch::swing(const ViewpointSearchSettings& s, double dt) {
  const CandidateOffset to = waypoint(s);
  const double dy = wrap180(to.yawDeg - planned_.yaw);
  const double de = to.elevationDeg - planned_.elevation;
  const double e = clamp(baseElevation_ + planned_.elevation, s.minElevation, s.maxElevation);
  const double across = dy * std::max(0.1, std::cos(e * kDegToRad));
  const double arc = std::hypot(across, de);
  const CandidateOffset& t = kCandidateOffsets[target_];
  if (arc < 1e-6) {
    planned_.yaw = to.yawDeg;
    planned_.elevation = to.elevationDeg;
    planned_.rate = 0.0;
    swinging_ = std::abs(wrap180(t.yawDeg - to.yawDeg)) > 1e-6 ||
                std::abs(t.elevationDeg - to.elevationDeg) > 1e-6;
    return;
  }
  swinging_ = true;
  if (!leadClear_) {  // the way ahead is blocked: wait, then try over the top, then give up
    planned_.rate = 0.0;
    blockedFor_ += dt;
    if (way_ == Way::Direct && blockedFor_ > kDirectPatience) {
      way_ = Way::OverTop;
      blockedFor_ = 0.0;
      leadClear_ = true;  // test the new way first
    } else if (way_ == Way::OverTop && blockedFor_ > kOverTopPatience) {
      candidates_[target_].unreachableUntil = clock_ + kUnreachableFor;
    }
    return;
  }
  blockedFor_ = 0.0;
  const double top = std::min(double(s.swingRate), std::sqrt(2.0 * s.swingAcceleration * arc));
  planned_.rate = std::min(top, planned_.rate + s.swingAcceleration * dt);
  const double step = std::min(arc, planned_.rate * dt);
  planned_.yaw = wrap180(planned_.yaw + dy * step / arc);
  planned_.elevation += de * step / arc;
}

void ViewpointSearch::blendDistance(const SearchContext& ctx, const ViewpointSearchSettings& s,
                                    double dt) {
  if (!blending_ || !(s.modeBlendTime > 0.0f)) {
    blending_ = false;
    planned_.distance = ctx.userDistance;
    return;
  }
  blendElapsed_ += dt;
  const double k = smoothstep(blendElapsed_ / s.modeBlendTime);
  planned_.distance = blendFrom_ + (ctx.userDistance - blendFrom_) * k;
  if (k >= 1.0) blending_ = false;
}

Pose ViewpointSearch::steer(const Frame& frame, const SearchContext& ctx, const Pose& routine,
                            const ViewpointSearchSettings& s) {
  if (frame.mode == CamMode::FirstPerson) {
    if (running_) reset();
    return routine;
  }
  takeReports(frame);
  if (!running_) {
    start(ctx);
  } else if (frame.modeChanged) {
    rebase(ctx);
  }
  baseHeading_ = ctx.baseHeadingDeg;
  baseElevation_ = ctx.baseElevationDeg;
  mode_ = frame.mode;
  clock_ += frame.dt;
  takeLeadReport(ctx, s);
  choose(ctx, s, frame.dt);
  swing(s, frame.dt);
  blendDistance(ctx, s, frame.dt);

  const Eigen::Vector3d u = direction(ctx, planned_.yaw, planned_.elevation, s);
  Pose pose;
  pose.position = ctx.subject.focus + u * planned_.distance;
  const double yaw = std::atan2(-u.z(), -u.x()) * kRadToDeg;
  pose.yawDeg = nearestEquivalent(yaw, ctx.routineYawDeg);
  pose.pitchDeg = clamp(std::asin(clamp(-u.y(), -1.0, 1.0)) * kRadToDeg, -kPitchLimitDeg,
                        kPitchLimitDeg);

  const CandidateOffset& t = kCandidateOffsets[target_];
  status_.active = true;
  status_.userViewpoint = target_ == 0;
  status_.yawOffsetDeg = static_cast<float>(t.yawDeg);
  status_.elevationDeg = static_cast<float>(
      clamp(ctx.baseElevationDeg + t.elevationDeg, s.minElevation, s.maxElevation));
  status_.elevationOffsetDeg = static_cast<float>(status_.elevationDeg - ctx.baseElevationDeg);
  status_.goodShot = targetGood_;
  status_.distance = static_cast<float>(planned_.distance);
  return pose;
}

int ViewpointSearch::stalest(const int* taken, int count) const {
  int best = -1;
  double oldest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kCandidates; ++i) {
    if (std::find(taken, taken + count, i) != taken + count) continue;
    const double at = candidates_[i].known ? candidates_[i].probedAt : kNever;
    if (at < oldest) {
      oldest = at;
      best = i;
    }
  }
  return best;
}

void ViewpointSearch::publish(bool enabled, const Frame& frame, const SearchContext& ctx,
                              const ViewpointSearchSettings& s) {
  probeCount_ = 0;
  if (!enabled || !running_ || frame.mode == CamMode::FirstPerson) return;
  probeMode_ = frame.mode;
  probedAt_ = clock_;
  // the path probe first: how far the focus can go along its velocity
  const Eigen::Vector3d ahead =
      limitedDisplacement(frame.playerVelocity * double(s.predictionTime), kMaxPrediction);
  if (ahead.norm() > 0.01) {
    ViewProbe& p = probes_[probeCount_];
    p.from = frame.player.cast<float>();
    p.to = (frame.player + ahead).cast<float>();
    p.radius = s.probeRadius;
    p.targetCount = 0;
    probeCandidate_[probeCount_] = kPathProbe;
    pending_[probeCount_++] = false;
  } else {
    pathKnown_ = false;
  }
  // the lead probe: the way just ahead of a swing, from the focus now
  if (swinging_) {
    lead_ = towards(waypoint(s), kLeadAngle, s);
    const Eigen::Vector3d u = direction(ctx, lead_.yawDeg, lead_.elevationDeg, s);
    const Eigen::Vector3d to = frame.player + u * ctx.userDistance;
    ViewProbe& p = probes_[probeCount_];
    p.from = frame.player.cast<float>();
    p.to = to.cast<float>();
    p.radius = s.probeRadius;
    p.targetCount = kSightTargets;
    sightTargets(ctx.subject, to, p.targets);
    probeCandidate_[probeCount_] = kLeadProbe;
    pending_[probeCount_++] = false;
  }
  // the candidates from where the focus will be: the current target and the user's own
  // viewpoint every update, then the others, stalest first
  const Eigen::Vector3d focus = predictedFocus(frame, s);
  Subject subject = ctx.subject;  // moved with its focus
  subject.feet += focus - subject.focus;
  subject.focus = focus;
  int chosen[kMaxViewProbes];
  int n = 0;
  const int slots = std::clamp(s.probesPerUpdate, 1, kMaxViewProbes - probeCount_);
  chosen[n++] = target_;
  if (target_ != 0 && n < slots) chosen[n++] = 0;
  while (n < slots) {
    const int c = stalest(chosen, n);
    if (c < 0) break;
    chosen[n++] = c;
  }
  for (int k = 0; k < n; ++k) {
    const CandidateOffset& o = kCandidateOffsets[chosen[k]];
    const Eigen::Vector3d u = direction(ctx, o.yawDeg, o.elevationDeg, s);
    const Eigen::Vector3d to = focus + u * ctx.userDistance;
    ViewProbe& p = probes_[probeCount_];
    p.from = focus.cast<float>();
    p.to = to.cast<float>();
    p.radius = s.probeRadius;
    p.targetCount = kSightTargets;
    sightTargets(subject, to, p.targets);
    probeCandidate_[probeCount_] = chosen[k];
    pending_[probeCount_++] = false;
  }
}

}  // namespace gamecam::detail
