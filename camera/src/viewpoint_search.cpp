// The viewpoint search: probe answers -> candidate scores -> target -> planned viewpoint.
#include "viewpoint_search.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Geometry>

#include "angles.h"
#include "control_routines.h"
#include "line_of_sight.h"

namespace gamecam::detail {

// The user's viewpoint first, then raised and lowered, swung at the user's elevation, swung and
// raised, swung and lowered. Offsets in degrees (heading: positive counter-clockwise from above).
const CandidateOffset kCandidateOffsets[kCandidates] = {
    {0, 0},    {0, 15},   {0, 30},    {0, 50},   {0, -15},   {0, -30},  {30, 0},
    {-30, 0},  {60, 0},   {-60, 0},   {90, 0},   {-90, 0},   {135, 0},  {-135, 0},
    {180, 0},  {45, 25},  {-45, 25},  {90, 30},  {-90, 30},  {135, 30}, {-135, 30},
    {180, 30}, {45, -15}, {-45, -15}, {90, -15}, {-90, -15},
};

namespace {

constexpr double kNotGood = 10.0;         // added to the cost of a candidate that gives a bad shot
constexpr double kUnseenCost = 1.0;       // times the fraction of sight targets blocked
constexpr double kInsideMargin = 0.1;     // m beyond the grown capsule a viewpoint keeps
constexpr double kPathBackOff = 0.05;     // m the predicted focus stays short of a path contact
constexpr double kLeadAngle = 12.0;       // deg the lead probe looks ahead along a swing
constexpr double kDirectPatience = 0.15;  // s a swing waits at a blocked way before going over
constexpr double kOverTopPatience = 0.3;  // s it waits over the top before giving up the target
constexpr double kUnreachableFor = 1.0;   // s a target with no free way is not chosen
constexpr double kMatchCos = 0.9848;      // cos 10 deg: an answer still describes a direction
constexpr double kComfortable = 10.0;     // m: pulling in from further costs little
constexpr double kShortenedShare = 0.2;   // of the pull-in cost for any shortening of the user's
constexpr double kArrived = 0.5;          // deg: a swing this close to its waypoint is there
constexpr double kExitDistance = 1.0;     // m: a camera starting this close leaves the head
constexpr double kExitElevation = 70.0;   // deg: a way out of the head starts at least this high
constexpr double kExitReach = 4.0;        // m: how far its path out goes before the blend
constexpr double kExitShortening = 0.05;  // m the path's point may move when its end comes in
constexpr double kNotWorse = 0.05;        // m of free distance a way on may lose
constexpr double kKeepOutMargin = 0.98;   // of the framing limit the keep-out aims at
constexpr int kReachSteps = 4;            // estimates of where a shot stands back to
constexpr double kReachOvershoot = 1.01;  // each a little beyond where 1 / distance says
constexpr double kReachTolerance = 1e-3;  // m a probe's answer may fall short of its reach

int bitCount(std::uint32_t v) {
  int n = 0;
  for (; v != 0u; v &= v - 1u) ++n;
  return n;
}

int seenOf(const ViewProbe& p, std::uint32_t blocked) {
  const std::uint32_t mask = p.targetCount >= 32 ? ~0u : (1u << p.targetCount) - 1u;
  return p.targetCount - bitCount(blocked & mask);
}

}  // namespace

// ---- answers ----

void ViewpointSearch::report(int index, double contactDistance, std::uint32_t blockedTargets) {
  if (index < 0 || index >= probeCount_) return;
  pending_[index] = true;
  contact_[index] = contactDistance;
  blocked_[index] = blockedTargets;
}

void ViewpointSearch::takeReports(const Frame& frame) {
  for (int i = 0; i < probeCount_; ++i) {
    if (!pending_[i]) continue;
    pending_[i] = false;
    const ViewProbe& p = probes_[i];
    const Eigen::Vector3d from = p.from.cast<double>();
    const Eigen::Vector3d line = p.to.cast<double>() - from;
    const double length = line.norm();
    if (!(length > 0.0)) continue;
    const double free = std::clamp(contact_[i], 0.0, length);
    if (probeCandidate_[i] == kPathProbe) {
      pathStop_ = from + line * (free / length);
      pathKnown_ = true;
    } else if (probeCandidate_[i] == kLeadProbe) {
      leadPending_ = true;
      leadFree_ = free;
      leadSeen_ = seenOf(p, blocked_[i]);
    } else if (probeMode_ == frame.mode) {  // not the previous mode's candidates
      memory_.add(probeCandidate_[i], ProbeSample{line / length, free, seenOf(p, blocked_[i]),
                                                  p.targetCount, probedAt_});
    }
  }
}

void ViewpointSearch::takeLeadReport(const SearchContext& ctx, const ViewpointSearchSettings& s) {
  if (!leadPending_) return;
  leadPending_ = false;
  // a way on into a worse view is waited at; from a bad view any way not worse is taken
  const bool hereGood = goodView(plannedDirection_, ctx.plannedFree, 1, 1, ctx, s);
  leadClear_ = goodView(unitOf(lead_), leadFree_, leadSeen_, kSightTargets, ctx, s) ||
               (!hereGood && leadFree_ >= std::min(ctx.plannedFree, ctx.userDistance) - kNotWorse);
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

// ---- the candidates of this update ----

inline ViewpointSearch::Bearing ViewpointSearch::bearingOf(const SearchContext& ctx,
                                                           const CandidateOffset& o,
                                                           const ViewpointSearchSettings& s) const {
  const double from = o.elevationDeg < 0.0 ? std::min(ctx.baseElevationDeg, ctx.loweredFromDeg)
                                           : ctx.baseElevationDeg;
  return Bearing{ctx.baseHeadingDeg + o.yawDeg,
                 clamp(from + o.elevationDeg, s.minElevation, s.maxElevation)};
}

Eigen::Vector3d ViewpointSearch::unit(const Bearing& b) {
  const double h = b.heading * kDegToRad, e = b.elevation * kDegToRad;
  return {std::cos(e) * std::cos(h), std::sin(e), std::cos(e) * std::sin(h)};
}

namespace {
// cos and sin of each candidate's heading and elevation offset, computed once
struct OffsetTrig {
  double c[kCandidates], s[kCandidates];
  double ce[kCandidates], se[kCandidates];
  OffsetTrig() {
    for (int i = 0; i < kCandidates; ++i) {
      c[i] = std::cos(kCandidateOffsets[i].yawDeg * kDegToRad);
      s[i] = std::sin(kCandidateOffsets[i].yawDeg * kDegToRad);
      ce[i] = std::cos(kCandidateOffsets[i].elevationDeg * kDegToRad);
      se[i] = std::sin(kCandidateOffsets[i].elevationDeg * kDegToRad);
    }
  }
};

// Whether two doubles are the same value to the bit (0 and -0 differ: their sines do).
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// cos and sin of an angle (deg), computed on first use.
struct LazyTrig {
  double deg;
  bool known = false;
  double c = 1.0, s = 0.0;
  void get() {
    if (known) return;
    c = std::cos(deg * kDegToRad);
    s = std::sin(deg * kDegToRad);
    known = true;
  }
};
}  // namespace

Eigen::Vector3d ViewpointSearch::unitOf(const Bearing& b) {
  for (int i = 0; i < kUnitMemo; ++i) {
    if (unitKnown_[i] && sameBits(unitBearings_[i].heading, b.heading) &&
        sameBits(unitBearings_[i].elevation, b.elevation)) {
      return unitVectors_[i];
    }
  }
  const int i = unitNext_;
  unitNext_ = (unitNext_ + 1) % kUnitMemo;
  unitBearings_[i] = b;
  unitVectors_[i] = unit(b);
  unitKnown_[i] = true;
  return unitVectors_[i];
}

void ViewpointSearch::placeCandidates(const SearchContext& ctx, const ViewpointSearchSettings& s) {
  // the directions by angle addition: the heading's on the base heading's cos and sin, an
  // elevation's on the cos and sin of the elevation it is offset from (the user's, or the bound
  // lowered ones go down from), a clamped one's kept while it stays: the search's update is
  // mostly trigonometry otherwise
  static const OffsetTrig offsets;
  const double h = ctx.baseHeadingDeg * kDegToRad;
  const double ch = std::cos(h), sh = std::sin(h);
  LazyTrig base{ctx.baseElevationDeg};
  LazyTrig lowered{std::min(ctx.baseElevationDeg, ctx.loweredFromDeg)};
  const double since = clock_ - s.probeMaxAge;
  for (int i = 0; i < kCandidates; ++i) {
    bearings_[i] = bearingOf(ctx, kCandidateOffsets[i], s);
    const double e = bearings_[i].elevation;
    if (!elevationKnown_[i] || !sameBits(elevations_[i], e)) {
      elevations_[i] = e;
      elevationKnown_[i] = true;
      LazyTrig& from = kCandidateOffsets[i].elevationDeg < 0.0 ? lowered : base;
      if (sameBits(from.deg + kCandidateOffsets[i].elevationDeg, e)) {  // not clamped
        from.get();
        cosElevation_[i] = from.c * offsets.ce[i] - from.s * offsets.se[i];
        sinElevation_[i] = from.s * offsets.ce[i] + from.c * offsets.se[i];
      } else {
        cosElevation_[i] = std::cos(e * kDegToRad);
        sinElevation_[i] = std::sin(e * kDegToRad);
      }
    }
    const double ce = cosElevation_[i], se = sinElevation_[i];
    const double cosHeading = ch * offsets.c[i] - sh * offsets.s[i];
    const double sinHeading = sh * offsets.c[i] + ch * offsets.s[i];
    directions_[i] = Eigen::Vector3d(ce * cosHeading, se, ce * sinHeading);
    known_[i] = memory_.find(i, directions_[i], kMatchCos, since);
  }
}

inline bool ViewpointSearch::goodView(const Eigen::Vector3d& u, double free, int seen, int targets,
                                      const SearchContext& ctx,
                                      const ViewpointSearchSettings& s) const {
  // the cheap tests first
  if (targets <= 0 || double(seen) / targets < s.minSeenFraction) return false;
  const double distance = std::min(ctx.userDistance, free);
  if (distance >= framedFrom_) return true;  // proven framed and outside, whatever the bearing
  if (!(free > ctx.userDistance)) return framedFromOutside(u, distance, ctx);
  // free beyond the user's distance: framed there, or as far as the viewpoint stands back to
  const Reach reach = reachAlong(u, ctx);
  return reach.framed && free >= reach.distance - kReachTolerance;
}

ViewpointSearch::Reach ViewpointSearch::reachAlong(const Eigen::Vector3d& u,
                                                   const SearchContext& ctx) const {
  double r = ctx.userDistance;
  if (!(r < framedFrom_)) return {r, true};
  const double grown = ctx.nearRadius + kInsideMargin;
  for (int k = 0; k <= kReachSteps; ++k) {
    const Eigen::Vector3d eye = ctx.subject.focus + u * r;
    if (insideSubject(ctx.subject, eye, grown)) {
      r *= 2.0;
    } else {
      // the subject's height falls about as 1 / distance: where that says it fits, a little on
      const double h = screenHeightFrom(ctx.subject, eye, ctx.lens);
      if (h <= ctx.framingLimit) return {r, true};
      r *= kReachOvershoot * h / ctx.framingLimit;
    }
    if (r >= framedFrom_) return {framedFrom_, true};
  }
  return {r, false};
}

bool ViewpointSearch::framedFromOutside(const Eigen::Vector3d& u, double distance,
                                        const SearchContext& ctx) const {
  const Eigen::Vector3d eye = ctx.subject.focus + u * distance;
  if (insideSubject(ctx.subject, eye, ctx.nearRadius + kInsideMargin)) return false;
  return screenHeightFrom(ctx.subject, eye, ctx.lens) <= ctx.framingLimit;
}

ViewpointSearch::CostBasis ViewpointSearch::costBasis(const SearchContext& ctx,
                                                      const ViewpointSearchSettings& s) {
  CostBasis basis;
  basis.distance = ctx.userDistance;
  basis.elevation = clamp(ctx.baseElevationDeg, double(s.minElevation), double(s.maxElevation));
  // pulling in costs most below a comfortable distance (the user's, at most kComfortable)
  basis.comfortable = std::min(ctx.userDistance, kComfortable);
  return basis;
}

inline double ViewpointSearch::cost(const Bearing& b, const Eigen::Vector3d& u,
                                    const ProbeSample& k, bool reachable, const CostBasis& basis,
                                    const SearchContext& ctx, const ViewpointSearchSettings& s,
                                    bool& good) const {
  const double d = basis.distance;
  const double free = std::min(d, k.free);
  const double seen = k.targets > 0 ? double(k.seen) / k.targets : 0.0;
  good = goodView(u, k.free, k.seen, k.targets, ctx, s) && reachable;
  const double yaw = std::abs(wrap180(b.heading - ctx.baseHeadingDeg));
  const double elevation = std::abs(b.elevation - basis.elevation);
  const double comfortable = basis.comfortable;
  const double pull = comfortable > 0.0 ? 1.0 - std::min(free, comfortable) / comfortable : 0.0;
  const double shortened = d > 0.0 ? 1.0 - free / d : 0.0;
  return s.yawCost * yaw / 90.0 + s.elevationCost * elevation / 45.0 +
         s.pullInCost * (pull + kShortenedShare * shortened) +
         s.travelCost * (1.0 - plannedDirection_.dot(u)) + kUnseenCost * (1.0 - seen) +
         (good ? 0.0 : kNotGood);
}

void ViewpointSearch::choose(const SearchContext& ctx, const ViewpointSearchSettings& s,
                             double dt) {
  const CostBasis basis = costBasis(ctx, s);
  double costs[kCandidates];
  bool goods[kCandidates];
  for (int i = 0; i < kCandidates; ++i) {
    goods[i] = false;
    costs[i] = known_[i] ? cost(bearings_[i], directions_[i], *known_[i],
                                unreachableUntil_[i] < clock_, basis, ctx, s, goods[i])
                         : 0.0;
  }
  // the current target at the bearing it keeps
  const Eigen::Vector3d targetDir = unitOf(targetBearing_);
  const ProbeSample* targetKnown =
      memory_.find(target_, targetDir, kMatchCos, clock_ - s.probeMaxAge);
  double targetCost = 0.0;
  bool targetGood = target_ == 0;
  if (targetKnown) {
    targetCost = cost(targetBearing_, targetDir, *targetKnown, unreachableUntil_[target_] < clock_,
                      basis, ctx, s, targetGood);
  }
  // arrived there, the line to it is blocked too close now: a bad shot, whatever the probes
  // from where the focus will be say
  const bool blockedNow = !swinging_ && plannedAtTarget() &&
                          !goodView(plannedDirection_, ctx.plannedFree, 1, 1, ctx, s);
  if (blockedNow) {
    targetGood = false;
    targetCost += kNotGood;
    if (target_ == 0) goods[0] = false;
  }
  targetGood_ = targetGood;
  userGoodFor_ = goods[0] ? userGoodFor_ + dt : 0.0;
  int best = -1;
  for (int i = 0; i < kCandidates; ++i) {
    if (!known_[i]) continue;
    // back to the user's viewpoint only once it has stayed good a while
    if (i == 0 && target_ != 0 && targetGood_ && userGoodFor_ < s.returnDelay) continue;
    if (best < 0 || costs[i] < costs[best]) best = i;
  }
  if (best < 0) return;
  if (best == target_ &&
      (target_ == 0 || std::abs(wrap180(targetBearing_.heading - bearings_[best].heading)) < 1.0)) {
    return;
  }
  const double margin = targetGood_ ? double(s.switchMargin) : 0.0;
  // (the user's own viewpoint without an answer yet, e.g. just after a fast turn, is kept: it is
  // probed every update)
  if ((!targetKnown && target_ != 0) || (targetKnown && costs[best] < targetCost - margin)) {
    setTarget(best, bearings_[best]);
  }
}

bool ViewpointSearch::plannedAtTarget() const {
  // (apart only while the way out of the head waits: it jumps to the target when it leaves)
  if (!exitWaiting_) return true;
  const double dh = wrap180(targetBearing_.heading - planned_.bearing.heading);
  const double de = targetBearing_.elevation - planned_.bearing.elevation;
  return std::hypot(dh, de) < kArrived;
}

void ViewpointSearch::setTarget(int candidate, const Bearing& bearing) {
  target_ = candidate;
  targetBearing_ = bearing;
  locked_ = false;
  way_ = Way::Direct;
  blockedFor_ = 0.0;
  leadClear_ = true;
}

void ViewpointSearch::aimTarget() {
  if (target_ == 0) targetBearing_ = bearings_[0];  // this update's
}

int ViewpointSearch::stalest(const bool* taken, int count, int* out) const {
  // one pass keeping the `count` oldest in order (a later one only displaces a strictly newer)
  double at[kCandidates];
  int n = 0;
  for (int i = 0; i < kCandidates && count > 0; ++i) {
    if (taken[i]) continue;
    const double a = known_[i] ? known_[i]->at : -std::numeric_limits<double>::infinity();
    if (n == count && !(a < at[n - 1])) continue;
    int k = n < count ? n++ : n - 1;
    for (; k > 0 && a < at[k - 1]; --k) {
      at[k] = at[k - 1];
      out[k] = out[k - 1];
    }
    at[k] = a;
    out[k] = i;
  }
  return n;
}

// ---- the planned viewpoint ----

void ViewpointSearch::reset() {
  running_ = false;
  exiting_ = false;
  inFirstPerson_ = false;
  outSpeed_ = 0.0;
  restartChoice();
  for (bool& p : pending_) p = false;
  probeCount_ = 0;
  blending_ = swinging_ = false;
  pathKnown_ = false;
  planned_ = Planned{};
  status_ = ViewpointStatus{};
}

void ViewpointSearch::restartChoice() {
  memory_.clear();
  for (double& u : unreachableUntil_) u = -1.0;
  for (const ProbeSample*& k : known_) k = nullptr;
  setTarget(0, planned_.bearing);
  targetGood_ = true;
  userGoodFor_ = 0.0;
  leadPending_ = false;
}

void ViewpointSearch::start(const SearchContext& ctx, const ViewpointSearchSettings& s) {
  // from where the camera is: its bearing and distance from the focus
  const Eigen::Vector3d offset = ctx.camera - ctx.subject.focus;
  const double distance = offset.norm();
  planned_ = Planned{};
  planned_.bearing = bearingOf(ctx, kCandidateOffsets[0], s);
  // after first person wherever the spring left the camera (a walking player's lags 1.4 m)
  exiting_ = (inFirstPerson_ || distance < kExitDistance) && s.exitTime > 0.0f;
  inFirstPerson_ = false;
  if (exiting_) {  // out of the player's head: straight towards the user's viewpoint, smoothly,
                   // as far as a framed shot; the distance blends on from there
    exitFrom_ = offset;
    exitElapsed_ = 0.0;
    exitProgress_ = 0.0;
    exitLimit_ = kNoLimit;
    exitWaiting_ = false;
    exitWaited_ = 0.0;
    exitPoint_ = offset;
    planned_.bearing.elevation = std::max(planned_.bearing.elevation, kExitElevation);
    planned_.distance = std::min(ctx.userDistance, kExitReach);
    blendFrom_ = planned_.distance;
    blending_ = ctx.userDistance > kExitReach;
    restartChoice();
    running_ = true;
    return;
  }
  if (distance > 1e-3) {
    if (std::hypot(offset.x(), offset.z()) > 1e-3) {
      planned_.bearing.heading =
          nearestEquivalent(std::atan2(offset.z(), offset.x()) * kRadToDeg, ctx.baseHeadingDeg);
    }
    planned_.bearing.elevation = std::asin(clamp(offset.y() / distance, -1.0, 1.0)) * kRadToDeg;
  }
  planned_.distance = distance;
  blendFrom_ = distance;
  blendElapsed_ = 0.0;
  blending_ = true;
  restartChoice();
  running_ = true;
}

void ViewpointSearch::restartFrom(const SearchContext& ctx, const ViewpointSearchSettings& s) {
  if (!running_ || inFirstPerson_) return;
  start(ctx, s);
}

bool ViewpointSearch::shortenExit(const SearchContext& ctx, double reach) {
  if (!exiting_) return false;
  const double now = (exitEnd_ - ctx.subject.focus).norm();
  if (!(reach < now)) return true;
  // the path's end moves in by (now - reach): its point now by that times the progress
  if ((now - reach) * exitProgress_ > kExitShortening) return false;
  exitLimit_ = reach;
  return true;
}

void ViewpointSearch::abandonExit(const SearchContext& ctx) {
  if (!exiting_) return;
  exiting_ = false;
  blendFrom_ = std::max((ctx.camera - ctx.subject.focus).norm(), 1e-3);
  blendElapsed_ = 0.0;
  blending_ = true;
}

bool ViewpointSearch::holdExit(const ViewpointSearchSettings& s) {
  if (!exiting_) return false;
  if (exitWaiting_) return true;
  if (!(exitPoint_.norm() < kExitDistance) || !(exitWaited_ < s.exitPatience)) return false;
  exitWaiting_ = true;
  exitFrom_ = exitPoint_;
  exitElapsed_ = 0.0;
  exitProgress_ = 0.0;
  exitLimit_ = kNoLimit;
  return true;
}

void ViewpointSearch::leaveWhenGood(const SearchContext& ctx, const ViewpointSearchSettings& s,
                                    double dt) {
  swinging_ = false;  // the planned viewpoint jumps when the way out leaves: nothing swings
  planned_.rate = 0.0;
  exitWaited_ += dt;
  const ProbeSample* known =
      memory_.find(target_, unitOf(targetBearing_), kMatchCos, clock_ - s.probeMaxAge);
  // a good shot at once; after the patience the best there is, if its line is freer
  const bool late = !(exitWaited_ < s.exitPatience);
  if (known && (targetGood_ || (late && known->free > ctx.plannedFree + kNotWorse))) {
    planned_.bearing = targetBearing_;
    locked_ = target_ == 0;
    exitWaiting_ = false;
    exitLimit_ = known->free;
    exitTurned_ = true;
  } else if (late) {
    abandonExit(ctx);
  }
}

void ViewpointSearch::rebase(const SearchContext& ctx) {
  // the planned bearing is a world one: it stays; the distance blends from the camera's own
  blendFrom_ = std::max((ctx.camera - ctx.subject.focus).norm(), 1e-3);
  blendElapsed_ = 0.0;
  blending_ = true;
  restartChoice();
}

ViewpointSearch::Bearing ViewpointSearch::waypoint(const ViewpointSearchSettings& s) const {
  const Bearing& t = targetBearing_;
  if (way_ == Way::Direct) return t;
  const double top = s.maxElevation;
  const bool across = std::abs(wrap180(t.heading - planned_.bearing.heading)) > 1.0;
  if (across && planned_.bearing.elevation < top - 1.0) {
    return Bearing{planned_.bearing.heading, top};  // up first
  }
  if (across) return Bearing{t.heading, top};  // then across
  return t;                                    // then down
}

namespace {
// The arc in degrees from `a` to `b` moving heading and elevation linearly: the heading's part
// counted at the current elevation (a turn near the top is short).
double arcBetween(double dHeading, double dElevation, double elevation) {
  return std::hypot(dHeading * std::max(0.1, std::cos(elevation * kDegToRad)), dElevation);
}
}  // namespace

ViewpointSearch::Bearing ViewpointSearch::towards(const Bearing& to, double angle) const {
  const double dh = wrap180(to.heading - planned_.bearing.heading);
  const double de = to.elevation - planned_.bearing.elevation;
  const double arc = arcBetween(dh, de, planned_.bearing.elevation);
  const double k = arc > angle ? angle / arc : 1.0;
  return Bearing{planned_.bearing.heading + dh * k, planned_.bearing.elevation + de * k};
}

void ViewpointSearch::swing(const ViewpointSearchSettings& s, double dt) {
  if (locked_) {  // the user's own viewpoint, followed exactly
    planned_.bearing = targetBearing_;
    swinging_ = false;
    return;
  }
  const Bearing to = waypoint(s);
  const double dh = wrap180(to.heading - planned_.bearing.heading);
  const double de = to.elevation - planned_.bearing.elevation;
  const double arc = arcBetween(dh, de, planned_.bearing.elevation);
  const bool final = std::abs(wrap180(to.heading - targetBearing_.heading)) < 1e-6 &&
                     std::abs(to.elevation - targetBearing_.elevation) < 1e-6;
  if (arc < kArrived) {
    planned_.bearing = Bearing{planned_.bearing.heading + dh, to.elevation};
    planned_.rate = 0.0;
    swinging_ = !final;
    locked_ = final && target_ == 0;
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
      unreachableUntil_[target_] = clock_ + kUnreachableFor;
    }
    return;
  }
  blockedFor_ = 0.0;
  const double top = std::min(double(s.swingRate), std::sqrt(2.0 * s.swingAcceleration * arc));
  planned_.rate = std::min(top, planned_.rate + s.swingAcceleration * dt);
  const double step = std::min(arc, planned_.rate * dt);
  planned_.bearing.heading += dh * step / arc;
  planned_.bearing.elevation += de * step / arc;
}

void ViewpointSearch::blendDistance(const SearchContext& ctx, const ViewpointSearchSettings& s,
                                    double dt, const Eigen::Vector3d& u) {
  if (exiting_) return;  // the exit path sets the distance
  const double reach = reachAlong(u, ctx).distance;
  if (!blending_ || !(s.modeBlendTime > 0.0f)) {
    blending_ = false;
    planned_.distance = reach;
    return;
  }
  blendElapsed_ += dt;
  const double k = smootherstep(blendElapsed_ / s.modeBlendTime);
  planned_.distance = blendFrom_ + (reach - blendFrom_) * k;
  if (k >= 1.0) blending_ = false;
}

Pose ViewpointSearch::steer(const Frame& frame, const SearchContext& ctx, const Pose& routine,
                            const ViewpointSearchSettings& s) {
  if (frame.mode == CamMode::FirstPerson) return enter(frame, ctx, routine, s);
  entering_ = false;
  framedFrom_ =
      surelyFramed_.from(ctx.subject, ctx.lens, ctx.framingLimit, ctx.nearRadius + kInsideMargin);
  takeReports(frame);
  if (!running_) {
    start(ctx, s);
  } else if (frame.modeChanged) {
    rebase(ctx);
  }
  clock_ += frame.dt;
  placeCandidates(ctx, s);
  aimTarget();
  plannedDirection_ = unitOf(planned_.bearing);  // until the swing
  takeLeadReport(ctx, s);
  choose(ctx, s, frame.dt);
  aimTarget();
  exitTurned_ = false;
  if (exiting_ && exitWaiting_) {
    leaveWhenGood(ctx, s, frame.dt);
  } else {
    swing(s, frame.dt);
  }
  const Eigen::Vector3d u = unitOf(planned_.bearing);
  blendDistance(ctx, s, frame.dt, u);

  Pose pose;
  pose.position = ctx.subject.focus + u * planned_.distance;
  if (exiting_ && exitWaiting_) {  // riding with the focus where the way has come to
    exitEnd_ = ctx.subject.focus + u * std::min(ctx.userDistance, kExitReach);
    pose.position = ctx.subject.focus + exitFrom_;
  } else if (exiting_) {
    exitElapsed_ += frame.dt;
    const double k = smootherstep(exitElapsed_ / s.exitTime);
    const double reach = std::min({ctx.userDistance, kExitReach, exitLimit_});
    exitEnd_ = ctx.subject.focus + u * reach;
    exitProgress_ = k;
    pose.position = ctx.subject.focus + exitFrom_ + (u * reach - exitFrom_) * k;
    if (k >= 1.0) {
      exiting_ = false;
      blendElapsed_ = 0.0;  // the distance blend starts where the exit ends
    }
  }
  exitPoint_ = pose.position - ctx.subject.focus;
  const double yaw = std::atan2(-u.z(), -u.x()) * kRadToDeg;
  pose.yawDeg = nearestEquivalent(yaw, ctx.routineYawDeg);
  pose.pitchDeg =
      clamp(std::asin(clamp(-u.y(), -1.0, 1.0)) * kRadToDeg, -kPitchLimitDeg, kPitchLimitDeg);

  status_.active = true;
  status_.userViewpoint = target_ == 0;
  status_.yawOffsetDeg = static_cast<float>(wrap180(targetBearing_.heading - ctx.baseHeadingDeg));
  status_.elevationDeg = static_cast<float>(targetBearing_.elevation);
  status_.elevationOffsetDeg = static_cast<float>(targetBearing_.elevation - ctx.baseElevationDeg);
  status_.goodShot = targetGood_;
  status_.distance = static_cast<float>(planned_.distance);
  return pose;
}

double ViewpointSearch::keptDistance(const SearchContext& ctx, const Eigen::Vector3d& eye) const {
  const double r = (eye - ctx.subject.focus).norm();
  // the subject's height in the picture falls about as 1 / distance: where it fits (the outline
  // falls a little faster near, so from close this errs outwards)
  const double height = r > 1e-3 ? screenHeightFrom(ctx.subject, eye, ctx.lens) : 9.0;
  double framed = height < 9.0 ? r * height / (kKeepOutMargin * ctx.framingLimit) : 0.0;
  // from further out the estimate errs inwards (from above, the head nears the eye faster than
  // the focus does): once more from where it points, never nearer
  if (framed > 1e-3 && framed < r) {
    const Eigen::Vector3d at = ctx.subject.focus + (eye - ctx.subject.focus) * (framed / r);
    const double there = screenHeightFrom(ctx.subject, at, ctx.lens);
    if (there < 9.0) framed = std::max(framed, framed * there / ctx.framingLimit);
  }
  return std::max(framed, ctx.subject.radius + ctx.nearRadius + kInsideMargin);
}

bool ViewpointSearch::keepOut(const Body& body, const Frame& frame, const SearchContext& ctx,
                              double desiredDistance, Eigen::Vector3d& out) const {
  if (!running_ || exiting_) return false;
  const Eigen::Vector3d offset = body.position - frame.player;
  const double r = offset.norm();
  if (!(r > 1e-3)) return false;
  const double keep = std::min(desiredDistance, keptDistance(ctx, body.position));
  if (!(r < keep)) return false;
  out = frame.player + offset * (keep / r);
  return true;
}

void ViewpointSearch::moveOut(Body& body, const Frame& frame, const Eigen::Vector3d& out,
                              double maxSpeed, double acceleration) {
  const Eigen::Vector3d u = (out - frame.player).normalized();
  const double gap = (out - body.position).norm();
  const double inward = (body.velocity - frame.playerVelocity).dot(u);
  // what came in this update is taken back at once (a player walking into the camera carries
  // it); more at a speed that grows at a bounded rate (no jump when the limit itself moves) and
  // falls at it again before the end (stopped dead there from 12 m/s, it jerked the camera)
  const double carried = std::max(0.0, -inward) * frame.dt;
  outSpeed_ = std::min({maxSpeed, outSpeed_ + acceleration * frame.dt,
                        arrivingSpeed(gap - carried, frame.dt, acceleration)});
  const double step = std::min(gap, carried + outSpeed_ * frame.dt);
  if (step >= gap) outSpeed_ = 0.0;
  body.position += u * step;
  if (inward < 0.0) body.velocity -= u * inward;
}

Pose ViewpointSearch::enter(const Frame& frame, const SearchContext& ctx, const Pose& routine,
                            const ViewpointSearchSettings& s) {
  if (running_) {  // just switched: into the head from where the camera is
    reset();
    entering_ = s.enterTime > 0.0f;
    enterFrom_ = ctx.camera - frame.player;
    enterElapsed_ = 0.0;
  }
  inFirstPerson_ = true;
  if (!entering_) return routine;
  enterElapsed_ += frame.dt;
  const double k = smootherstep(enterElapsed_ / s.enterTime);
  const Eigen::Vector3d way = routine.position - frame.player - enterFrom_;
  Pose pose = routine;
  pose.position = frame.player + enterFrom_ + way * k;
  // carried by the player, on along the way in
  enterVelocity_ =
      frame.playerVelocity + way * (smootherstepSlope(enterElapsed_ / s.enterTime) / s.enterTime);
  if (k >= 1.0) entering_ = false;
  return pose;
}

// ---- the probes ----

void ViewpointSearch::addProbe(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               const Subject* subject, int candidate,
                               const ViewpointSearchSettings& s) {
  ViewProbe& p = probes_[probeCount_];
  p.from = from.cast<float>();
  p.to = to.cast<float>();
  p.radius = s.probeRadius;
  p.targetCount = subject ? kSightTargets : 0;
  if (subject) sightTargets(*subject, to, p.targets);
  probeCandidate_[probeCount_] = candidate;
  pending_[probeCount_++] = false;
}

void ViewpointSearch::publish(bool enabled, const Frame& frame, const SearchContext& ctx,
                              const ViewpointSearchSettings& s) {
  probeCount_ = 0;
  if (!enabled || !running_ || frame.mode == CamMode::FirstPerson) return;
  probeMode_ = frame.mode;
  probedAt_ = clock_;
  const Eigen::Vector3d ahead =
      limitedDisplacement(frame.playerVelocity * double(s.predictionTime), kMaxPrediction);
  if (ahead.norm() > 0.01) {
    addProbe(frame.player, frame.player + ahead, nullptr, kPathProbe, s);
  } else {
    pathKnown_ = false;
  }
  if (swinging_) {  // the way just ahead, from the focus now
    lead_ = towards(waypoint(s), kLeadAngle);
    const Eigen::Vector3d u = unitOf(lead_);
    addProbe(frame.player, frame.player + u * reachAlong(u, ctx).distance, &ctx.subject, kLeadProbe,
             s);
  }
  // the candidates from where the focus will be
  const Eigen::Vector3d focus = predictedFocus(frame, s);
  Subject subject = ctx.subject;  // moved with its focus
  subject.feet += focus - subject.focus;
  subject.focus = focus;
  int chosen[kSearchProbes];
  bool taken[kCandidates] = {};
  int n = 0;
  const int slots = std::min(s.probesPerUpdate, kSearchProbes - probeCount_);
  const auto take = [&](int c) {
    chosen[n++] = c;
    taken[c] = true;
  };
  if (n < slots) take(target_);
  if (target_ != 0 && n < slots) take(0);
  if (n < slots) n += stalest(taken, slots - n, chosen + n);
  for (int k = 0; k < n; ++k) {  // the target at the bearing it keeps
    const Eigen::Vector3d u =
        chosen[k] == target_ ? unitOf(targetBearing_) : directions_[chosen[k]];
    addProbe(focus, focus + u * reachAlong(u, ctx).distance, &subject, chosen[k], s);
  }
}

}  // namespace gamecam::detail
