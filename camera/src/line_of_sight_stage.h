// The swept-sphere line of sight as a stage of the camera (beyond the thesis): four sphere sweeps
// from the player's focus limit the desired distance with hysteresis, a fast bounded spring
// pulls the camera in, the camera is clamped into the space its sweeps proved free, and
// third-person <-> isometric switches pivot around the player. The math is line_of_sight.h;
// camera/MODEL.md states the model.
#pragma once

#include <cstdint>

#include "camera_state.h"
#include "gamecam/camera_settings.h"
#include "gamecam/camera_types.h"
#include "integrator.h"
#include "line_of_sight.h"

namespace gamecam::detail {

/// The sweeps of this stage: SweepKind Desired, Current, Ahead and Path.
constexpr int kLineOfSightSweeps = 4;

/// How other stages shape this update's line of sight.
struct LineOfSightUpdate {
  bool lineTurns = false;    ///< the desired line is being turned around the player: its limit
                             ///< follows the contact without the hold
  bool holdOnSwitch = true;  ///< after a mode switch the target is held until the new line is
                             ///< answered (false: another stage steers the switch)
  double floor = 0.0;        ///< m, the limit never pulls the camera nearer the focus than this
  double rescueFloor = 0.0;  ///< m, nor does the rescue move it nearer than this
};

class LineOfSightStage {
 public:
  /// The published sweep `kind` (radius 0: nothing to test).
  SphereSweep sweep(SweepKind kind) const;
  /// Takes the reported first-contact distance (>= 0, finite) of sweep `kind`.
  void report(SweepKind kind, double contactDistance);
  /// Whether any sweep report is pending: the stage acts only in updates that received some.
  bool reported() const;
  /// The limit on the desired distance (no nearer than the update's floor), m; kNoLimit when
  /// there is none.
  double limit() const { return effectiveLimit(); }
  /// The pending report of the desired sweep: how far from the focus it found the line free, m
  /// (its length when clear); kNoLimit when none is pending.
  double pendingDesiredFree() const;
  /// Whether a third-person <-> isometric pivot is under way.
  bool pivoting() const { return blending_; }

  /// Before the desired pose: starts the pivot of a mode switch from where `body` is, or ends
  /// one that no longer applies.
  /// `pivot` false: no pivot starts (another stage steers the desired pose on switches).
  void beginUpdate(const Frame& frame, const Body& body, const LineOfSightSettings& settings,
                   bool pivot);
  /// The routine's desired pose `routine`, pivoted around the player while a pivot runs.
  Pose pivoted(const Pose& routine, const Frame& frame, const LineOfSightSettings& settings);
  /// The desired offset's extrapolation for the look-ahead, from the previous and the new
  /// uncorrected desired positions (the first update: `previousDesired` = the new one).
  void trackOffset(const Frame& frame, const Eigen::Vector3d& previousDesired,
                   const Eigen::Vector3d& newDesired, double lookAheadTime);
  /// The first update: forgets the reports and starts the look-ahead from `offset`.
  void start(const Eigen::Vector3d& offset);
  /// The desired line was replaced by another (the way out of the head turned): the pending
  /// desired report and the limit found along the old line are dropped, the pull-in starts afresh.
  void forgetLine();
  /// The camera was put elsewhere (a snap): the pull-in and the rescue start afresh there.
  void placed();

  /// Consumes the reports: limits both ends of `target` along the desired line, proves free
  /// capsules for the clamp and starts or stops the pull-in. `heldDesired` is the last
  /// update's desired position, held while a report is for the previous mode's line.
  void limitTarget(const Frame& frame, const Eigen::Vector3d& heldDesired,
                   const LineOfSightSettings& settings, double nearRadius,
                   const LineOfSightUpdate& update, Target& target, std::uint64_t& ignored);
  /// Whether this update keeps the camera within the pull-in distance.
  bool pulling() const { return pulling_; }
  /// Before sub-step s (fraction of the update) of length h towards `targetPosition`.
  void beforeSubstep(const Frame& frame, const Body& body, const Eigen::Vector3d& targetPosition,
                     double s, double h, const LineOfSightSettings& settings);
  /// After that sub-step, ending at fraction `sEnd`: the camera held on or within the pull-in.
  void afterSubstep(const Frame& frame, Body& body, const Eigen::Vector3d& targetPosition,
                    double sEnd);
  /// After the integration: the camera moved into the free capsules, counted in diagnostics.
  void clamp(Body& body, CameraDiagnostics& diagnostics);
  /// The clamp as a way back instead of a jump: towards the free capsules at a speed that grows
  /// by `acceleration` (m/s^2) per second up to `maxSpeed` (m/s) while the camera is outside,
  /// and falls at that rate to rest again, before their nearest point or, taken in sooner (the
  /// capsules move), on inside them; not when their nearest point lies nearer `focus` than the
  /// update's rescue floor.
  void rescue(Body& body, const Eigen::Vector3d& focus, double dt, double maxSpeed,
              double acceleration);
  /// The displacement (m) the next rescue() would make from `position`, its speed grown once
  /// more (zero when there is nothing to rescue): the guard sweeps it ahead of time.
  Eigen::Vector3d rescueStep(const Eigen::Vector3d& position, const Eigen::Vector3d& focus,
                             double dt, double maxSpeed, double acceleration) const;
  /// Where `body` will be after `substeps` more sub-steps of the spring (`c`) towards `target`
  /// held still, the focus going on at this update's velocity, kept on or within the pull-in as
  /// the next update's sub-steps keep it (this update's limit, pull-in and capsules carried on):
  /// the distance the pull-in reaches, not the limit it heads for, m.
  Eigen::Vector3d predictedPullIn(const Frame& frame, const Body& body, const StepCoefficients& c,
                                  const Eigen::Vector3d& target, int substeps,
                                  const LineOfSightSettings& settings) const;
  /// Whether `point` lies in this update's free capsules (or none were proved).
  bool free(const Eigen::Vector3d& point) const;
  /// The furthest point of the segment from `from` to `to` this update's free capsules hold
  /// (freeAlongSegment(): `to` when none were proved), `clearance` (m) short of where they end.
  Eigen::Vector3d freeTowards(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                              double clearance = 0.0) const;

  /// The point the current sweep's prediction aims at: the uncorrected desired position
  /// limited along its line.
  Eigen::Vector3d limitedDesired(const Eigen::Vector3d& player,
                                 const Eigen::Vector3d& uncorrected) const;
  /// Publishes the sweeps for the next update (radius 0 when `enabled` is false; the path and
  /// look-ahead sweeps radius 0 too when `lookAheadEnabled` is false: another stage looks
  /// ahead). `predictedCamera`: where the camera will be after one more update like this one, m.
  void publish(bool enabled, bool lookAheadEnabled, const Frame& frame,
               const Eigen::Vector3d& uncorrected, const Eigen::Vector3d& predictedCamera,
               const LineOfSightSettings& settings);

 private:
  struct Sweeps {
    SweepD published[kLineOfSightSweeps];
    bool pending[kLineOfSightSweeps] = {false, false, false, false};
    double contact[kLineOfSightSweeps] = {0.0, 0.0, 0.0, 0.0};
    CamMode mode = CamMode::ThirdPerson;  // of the published desired sweep
  };
  struct Pivot {
    double elapsed = 0.0;
    Eigen::Vector3d direction{1, 0, 0};  // unit, player -> camera at the switch
    double distance = 0.0;               // m, at the switch
  };

  /// The look-ahead's limit on the distance (kNoLimit: none); `usable` when its start was
  /// reachable and it was published for this mode's line.
  double aheadAllowed(bool usable, std::uint64_t& ignored);
  bool aheadReachable(std::uint64_t& ignored);
  bool limitDesired(const Frame& frame, double allowed, const Eigen::Vector3d& heldDesired,
                    const LineOfSightSettings& settings, double nearRadius,
                    const LineOfSightUpdate& update, Target& target, std::uint64_t& ignored);
  double effectiveLimit() const;
  /// One update of the rescue from `position`: its speed (m/s), direction and displacement (m).
  struct RescueMove {
    double speed = 0.0;
    Eigen::Vector3d direction{0, 0, 0};
    Eigen::Vector3d step{0, 0, 0};
  };
  RescueMove rescueMove(const Eigen::Vector3d& position, const Eigen::Vector3d& focus, double dt,
                        double maxSpeed, double acceleration) const;
  /// The nearest point of the free capsules to `position`, and whether a rescue goes there.
  bool rescueTarget(const Eigen::Vector3d& position, const Eigen::Vector3d& focus,
                    Eigen::Vector3d& clamped) const;
  void updateLimit(double allowed, double fullDistance, double dt, bool lineTurns,
                   const LineOfSightSettings& settings);
  void addCapsule(SweepKind kind, double nearRadius, std::uint64_t& ignored);

  Sweeps sweeps_;
  DistanceLimit limit_;
  double floor_ = 0.0;                        // m, of this update
  double rescueFloor_ = 0.0;                  // m, of this update
  double rescueSpeed_ = 0.0;                  // m/s of the way back into the free capsules
  Eigen::Vector3d rescueDirection_{0, 0, 0};  // unit, of that way
  PullIn pullIn_;
  bool pulling_ = false;
  bool pinned_ = false;  // held at the pull-in distance (a spring arm) while the limit holds it
  FreeCapsule capsules_[kLineOfSightSweeps];
  int capsuleCount_ = 0;
  Eigen::Vector3d predictedOffset_{0, 0, 0};  // m, focus -> desired in lookAheadTime
  double aheadPathFraction_ = 1.0;  // of the predicted path the last Path report proved free
  double aheadStart_ = 0.0;         // m along it, where the published look-ahead starts
  double pivotReleaseRate_ = 0.0;   // m/s, a release begun in a pivot; 0: the hysteresis's
  bool blending_ = false;
  Pivot pivot_;
};

}  // namespace gamecam::detail
