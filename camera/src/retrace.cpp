// The way back along the player's trail: trail points, the trapped test, the trail probe.
#include "retrace.h"

#include <algorithm>

namespace gamecam::detail {

namespace {
constexpr double kTimeSlack = 1e-9;  // s: sums of update lengths that should make a time do
}  // namespace

void Retrace::record(const Eigen::Vector3d& focus) {
  if (head_ >= 0) {
    const double moved = (focus - crumb(head_)).norm();
    if (moved < kCrumbSpacing) return;
    if (moved > kTrailBreak) reset();  // a teleport: the old trail does not lead here
  }
  ++head_;
  crumbs_[head_ % kMaxCrumbs] = focus;
  if (!valid(reached_)) reached_ = -1;
  if (!valid(blocked_)) blocked_ = -1;
  if (!valid(lifted_)) lifted_ = -1;
}

bool Retrace::track(bool enabled, bool outsideFree, double dt) {
  if (!enabled) {
    outsideFor_ = 0.0;
    if (!active_) return false;
    active_ = false;
    return true;
  }
  if (!active_) {
    outsideFor_ = outsideFree ? outsideFor_ + dt : 0.0;
    if (outsideFor_ >= kTrappedTime - kTimeSlack && head_ >= 0) {
      active_ = true;
      activeFor_ = insideFor_ = sinceRetry_ = 0.0;
      reached_ = lifted_ = -1;
      restartSearch();
    }
    return false;
  }
  activeFor_ += dt;
  sinceRetry_ += dt;
  insideFor_ = outsideFree ? 0.0 : insideFor_ + dt;
  if (sinceRetry_ >=
      kRetraceRetry - kTimeSlack) {  // the camera has moved: what was blocked may not be
    sinceRetry_ = 0.0;
    restartSearch();
  }
  if (insideFor_ >= kRetraceFreeTime - kTimeSlack || activeFor_ >= kRetraceMaxTime - kTimeSlack) {
    active_ = false;
    outsideFor_ = 0.0;
    return true;
  }
  return false;
}

void Retrace::stop() {
  active_ = false;
  outsideFor_ = 0.0;
  probeCount_ = 0;
}

void Retrace::restartSearch() {
  blocked_ = -1;
  if (reached_ < 0) backStep_ = 0;
  liftStep_ = 0;
  liftDone_ = false;
  liftDown_ = true;
}

bool Retrace::target(const Eigen::Vector3d& focus, double minDistance, Eigen::Vector3d& out) const {
  if (active_ && !valid(reached_) && valid(lifted_) &&
      (liftedPoint_ - focus).norm() >= minDistance) {
    out = liftedPoint_;  // across first, at the camera's height
    return true;
  }
  if (!active_ || !valid(reached_)) return false;
  for (long seq = reached_; valid(seq); --seq) {
    if ((crumb(seq) - focus).norm() >= minDistance) {
      out = crumb(seq);
      return true;
    }
  }
  return false;
}

long Retrace::candidate() const {
  if (head_ < 0) return -1;
  if (reached_ < 0) {  // none reachable yet: further back each time, doubling the step
    const long c = std::max(head_ - backStep_, std::max(0L, head_ - kMaxCrumbs + 1));
    return blocked_ >= 0 && c >= blocked_ ? -1 : c;
  }
  // newer than the reached one: halfway to the oldest found blocked (or the newest)
  const long hi = blocked_ >= 0 ? blocked_ : head_ + 1;
  return hi - reached_ > 1 ? (reached_ + hi) / 2 : -1;
}

long Retrace::liftedCandidate(const Eigen::Vector3d& camera) const {
  if (reached_ >= 0 || liftDone_ || head_ < 0) return -1;
  // newest first, further back each time, doubling the step, none older than the one reached
  const long c = std::max(head_ - liftStep_, std::max(0L, head_ - kMaxCrumbs + 1));
  if (c <= lifted_) return -1;
  return camera.y() >= crumb(c).y() + kLiftMin ? c : -1;
}

void Retrace::publish(const Eigen::Vector3d& camera) {
  probeCount_ = 0;
  answered_ = false;
  probed_ = active_ ? candidate() : -1;
  probedLifted_ = false;
  if (probed_ < 0 && active_) {  // no trail point left to try: one raised to the camera
    probed_ = liftedCandidate(camera);
    probedLifted_ = probed_ >= 0;
  }
  if (probed_ < 0) return;
  probe_ = ViewProbe{};
  Eigen::Vector3d from = camera, to = crumb(probed_);
  if (probedLifted_) {  // the way down from the raised point, then across to it
    const Eigen::Vector3d raised(to.x(), camera.y(), to.z());
    (liftDown_ ? from : to) = raised;
  }
  probe_.from = from.cast<float>();
  probe_.to = to.cast<float>();
  probe_.radius = float(kRetraceRadius);
  probe_.targetCount = 0;
  if ((probe_.to - probe_.from).norm() < 1e-3f) {  // there already
    if (probedLifted_) {
      reportLifted(true);
    } else {
      reached_ = std::max(reached_, probed_);
    }
    return;
  }
  probeCount_ = 1;
}

void Retrace::reportLifted(bool clear) {
  if (clear && liftDown_) {  // the way down is free: the way across next
    liftDown_ = false;
    return;
  }
  if (clear) {
    lifted_ = probed_;
    liftedPoint_ = probe_.to.cast<double>();
  }
  liftDown_ = true;
  // further back each time; after the oldest (or the one reached) none until the retry
  const long oldest = std::max(0L, head_ - kMaxCrumbs + 1);
  if (clear || probed_ <= oldest) {
    liftDone_ = true;
  } else {
    liftStep_ = 2 * liftStep_ + 1;
  }
}

void Retrace::report(double contactDistance) {
  if (probeCount_ == 0 || answered_ || !valid(probed_)) return;
  answered_ = true;
  const double length = (probe_.to - probe_.from).norm();
  if (probedLifted_) {
    reportLifted(contactDistance >= length);
    return;
  }
  if (contactDistance >= length) {
    reached_ = std::max(reached_, probed_);
    if (blocked_ >= 0 && blocked_ <= reached_) blocked_ = -1;
  } else if (reached_ < 0) {
    blocked_ = probed_;
    backStep_ = 2 * backStep_ + 1;
  } else if (probed_ > reached_ && (blocked_ < 0 || probed_ < blocked_)) {
    blocked_ = probed_;
  }
}

void Retrace::reset() {
  head_ = -1;
  active_ = false;
  outsideFor_ = insideFor_ = activeFor_ = sinceRetry_ = 0.0;
  reached_ = blocked_ = probed_ = lifted_ = -1;
  backStep_ = liftStep_ = 0;
  liftDone_ = probedLifted_ = false;
  probeCount_ = 0;
}

}  // namespace gamecam::detail
