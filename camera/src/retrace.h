// The way back along the player's trail (beyond the thesis): the focus's positions every
// kCrumbSpacing metres are remembered; a camera held outside the line of sight's free space for
// kTrappedTime (behind a wall the guard keeps it from crossing, the player gone round it) is
// driven along them towards the player, to the newest one a probe from the camera proves
// reachable, until its line to the focus is free again. A camera come down onto a roof over the
// player reaches no trail point below it: while none is, the newest trail point with a free way
// down from its point raised to the camera's height and a free way across to that is the target
// (then, once reachable, the trail point below). The camera knows no geometry: one view probe (from
// the camera to a trail point, no sight targets) per update asks the game. camera/MODEL.md states
// the model.
#pragma once

#include <Eigen/Core>

#include "gamecam/camera_types.h"

namespace gamecam::detail {

constexpr double kCrumbSpacing = 0.5;     ///< m of the focus's travel between trail points
constexpr int kMaxCrumbs = 64;            ///< trail points remembered (32 m of trail)
constexpr double kTrappedTime = 0.5;      ///< s outside the free space before the retrace starts
constexpr double kRetraceRadius = 0.1;    ///< m, the trail probe's sphere
constexpr double kRetraceRetry = 0.25;    ///< s: trail points found blocked are tried again
constexpr double kRetraceFreeTime = 0.1;  ///< s inside the free space that ends the retrace
constexpr double kRetraceMaxTime = 8.0;   ///< s: a retrace that has not ended by then gives up
constexpr double kTrailBreak = 5.0;       ///< m: a focus jump this long starts a new trail
/// m a camera lies above a trail point at least for the point raised to its height to be probed
constexpr double kLiftMin = 0.5;

class Retrace {
 public:
  /// Each update: remembers the focus as a trail point once it is kCrumbSpacing from the last.
  void record(const Eigen::Vector3d& focus);
  /// After the constraints: `enabled` (the search aims the camera), `outsideFree` (the camera
  /// lies outside the line of sight's free space). Starts the retrace after kTrappedTime outside,
  /// ends it after kRetraceFreeTime inside, after kRetraceMaxTime or when `enabled` is false.
  /// Returns true on the update it ends.
  bool track(bool enabled, bool outsideFree, double dt);
  bool active() const { return active_; }
  /// Whether a trail point (or one raised to the camera's height) has been proved reachable in
  /// this retrace.
  bool reachedAny() const { return active_ && (valid(reached_) || valid(lifted_)); }
  /// Ends the retrace now (the camera has come round).
  void stop();
  /// Where the camera is driven while active: the newest trail point proved reachable from it
  /// that lies at least `minDistance` (m) from `focus` (else an older one, the way it came);
  /// while none is, the raised trail point proved reachable, if that lies so far; false, `out`
  /// untouched, while none is known.
  bool target(const Eigen::Vector3d& focus, double minDistance, Eigen::Vector3d& out) const;

  /// Publishes this update's trail probe from `camera` (none unless active).
  void publish(const Eigen::Vector3d& camera);
  int probeCount() const { return probeCount_; }
  const ViewProbe& probe() const { return probe_; }
  /// The answer to the trail probe: its sweep's contact distance (m; >= its length: clear).
  void report(double contactDistance);
  /// Forgets the trail and any retrace.
  void reset();

 private:
  bool valid(long seq) const { return seq >= 0 && seq <= head_ && seq > head_ - kMaxCrumbs; }
  const Eigen::Vector3d& crumb(long seq) const { return crumbs_[seq % kMaxCrumbs]; }
  long candidate() const;
  /// While no trail point is reachable and none is left to probe: the next one to probe raised
  /// to `camera`'s height (-1: none).
  long liftedCandidate(const Eigen::Vector3d& camera) const;
  void restartSearch();
  /// The answer to a probe of a raised trail point.
  void reportLifted(bool clear);

  Eigen::Vector3d crumbs_[kMaxCrumbs];
  long head_ = -1;  // sequence number of the newest trail point; -1: none
  bool active_ = false;
  double outsideFor_ = 0.0;  // s
  double insideFor_ = 0.0;   // s
  double activeFor_ = 0.0;   // s
  double sinceRetry_ = 0.0;  // s
  long reached_ = -1;        // newest trail point proved reachable; -1: none
  long blocked_ = -1;        // oldest trail point newer than reached_ proved blocked; -1: none
  long backStep_ = 0;        // while none is reachable: how far back the next probe looks
  long lifted_ = -1;         // newest trail point proved reachable raised; -1: none
  Eigen::Vector3d liftedPoint_{0, 0, 0};  // m, that point raised to the camera's height then
  long liftStep_ = 0;                     // how far back the next raised probe looks
  bool liftDone_ = false;                 // the raised probes have gone back through the trail
  long probed_ = -1;                      // the published probe's trail point
  bool probedLifted_ = false;             // the published probe goes to the point raised
  bool liftDown_ = true;  // the next raised probe tests the way down (else the way across)
  ViewProbe probe_;
  int probeCount_ = 0;
  bool answered_ = false;  // the published probe's answer was taken
};

}  // namespace gamecam::detail
