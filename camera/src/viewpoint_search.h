// The viewpoint search as a stage of the camera (beyond the thesis): a fixed table of candidate
// viewpoints around the player (the user's own, raised, lowered, swung left and right), a few
// probed by the game each update from where the player's focus will be shortly (a sphere swept
// from there, then sight rays to the subject), each scored by the shot it will give (seen,
// framed, not inside, not pulled in, close to the user's choice and to where the camera is
// heading); the planned viewpoint swings to the best one at a bounded angular speed and
// acceleration, testing the way just ahead and going over the top where the direct way is
// blocked. The camera knows no geometry: it only reads the probes' answers.
// camera/MODEL.md states the model.
#pragma once

#include <cstdint>
#include <limits>

#include "camera_state.h"
#include "gamecam/camera_settings.h"
#include "gamecam/camera_types.h"
#include "probe_memory.h"
#include "shot_model.h"

namespace gamecam::detail {

/// A candidate viewpoint: heading and elevation offsets from the user's viewpoint, degrees.
struct CandidateOffset {
  double yawDeg;
  double elevationDeg;
};

/// The most probes the search publishes in one update (the trail probe takes the last slot).
constexpr int kSearchProbes = kMaxViewProbes - 1;

/// The candidate table; index 0 is the user's own viewpoint.
constexpr int kCandidates = 26;
extern const CandidateOffset kCandidateOffsets[kCandidates];

/// What the search needs to know of one update besides the frame.
struct SearchContext {
  double baseHeadingDeg = 0.0;    ///< heading of the user's viewpoint seen from the focus
  double baseElevationDeg = 0.0;  ///< its elevation above the focus
  /// deg: lowered candidates go down from at most this (third person: under a low ceiling a
  /// steep user angle still has level lines to try); isometric keeps its angle (no bound)
  double loweredFromDeg = 90.0;
  double userDistance = 8.0;   ///< m, the mode's distance
  double allowedHeight = 0.8;  ///< picture heights the subject may cover
  double framingLimit = 0.68;  ///< picture heights the search keeps it within: framingMargin
                               ///< of that, but never below the user's own distance's shot
  Subject subject;             ///< at this update's focus
  Lens lens;
  double nearRadius = 0.138;        ///< m, the camera's near-plane sphere
  Eigen::Vector3d camera{0, 0, 0};  ///< m, the camera's position before this update
  double routineYawDeg = 0.0;       ///< the routine's desired yaw (the yaw is kept near it)
  double plannedFree = 1e30;        ///< m the line to the planned viewpoint was found free from
                                    ///< the focus now (the line of sight's desired sweep)
};

class ViewpointSearch {
 public:
  /// Takes the answer to probe `index` of the last publish: the sweep's contact distance (m, >=
  /// the length: clear) and the bit mask of blocked sight targets.
  void report(int index, double contactDistance, std::uint32_t blockedTargets);
  int probeCount() const { return probeCount_; }
  const ViewProbe& probe(int index) const { return probes_[index]; }

  /// The desired pose of this update: the routine's in first person (the search rests there; on
  /// the way in from another mode a smooth path from where the camera was), else the planned
  /// viewpoint moved towards the best candidate.
  Pose steer(const Frame& frame, const SearchContext& context, const Pose& routine,
             const ViewpointSearchSettings& settings);
  /// Publishes this update's probes (none when `enabled` is false or in first person): the
  /// path probe (from the focus along its velocity) while the player moves, the lead probe
  /// (the way just ahead) while the planned viewpoint swings, then candidates: the target and
  /// the user's own every update, the others stalest first.
  void publish(bool enabled, const Frame& frame, const SearchContext& context,
               const ViewpointSearchSettings& settings);
  /// Whether the planned viewpoint is moving (the line of sight then turns).
  bool swinging() const { return swinging_; }
  /// After the integration: whether a camera nearer the subject than a framed shot allows (and
  /// nearer than `desiredDistance`, m, the desired position's after the line of sight's limit)
  /// should move out along its line to the focus, and to where (`out`): the camera never comes
  /// into the player, whatever lags.
  /// The distance (m) from the focus nearer than which a camera at `eye`'s bearing frames the
  /// subject too big (or is inside it): the keep-out's, and the line of sight's floor. The
  /// height taken as falling as 1 / distance from `eye`, and from an `eye` further out once
  /// more from where that points.
  double keptDistance(const SearchContext& context, const Eigen::Vector3d& eye) const;
  bool keepOut(const Body& body, const Frame& frame, const SearchContext& context,
               double desiredDistance, Eigen::Vector3d& out) const;
  /// Moves the body towards `out` (from keepOut()), removing the velocity that brought it in:
  /// what came in this update at once, the rest at a speed growing by `acceleration` (m/s^2) up
  /// to `maxSpeed` (m/s).
  void moveOut(Body& body, const Frame& frame, const Eigen::Vector3d& out, double maxSpeed,
               double acceleration);
  /// No keep-out this update: the next way out starts its ramp from rest.
  void holdOut() { outSpeed_ = 0.0; }
  /// Whether the camera is flying into the player's head (a switch to first person): it then
  /// follows the desired position exactly, on a smooth path in.
  bool entering() const { return entering_; }
  /// The flight's velocity (m/s) where it is this update, for the sweep of its next step.
  const Eigen::Vector3d& enterVelocity() const { return enterVelocity_; }
  /// Ends the flight into the head now (it met geometry: the camera is put in the head).
  void finishEnter() { entering_ = false; }
  /// Whether the camera is leaving the player's head (after first person): it then follows the
  /// desired position exactly, on a smooth path out to the planned viewpoint.
  bool exiting() const { return exiting_; }
  /// Where the way out of the head ends (m, world), while exiting().
  const Eigen::Vector3d& exitEnd() const { return exitEnd_; }
  /// Brings the end of the way out of the head in to `reach` (m from the focus: something limits
  /// its line further out), the path's progress kept; false when that would move the path's
  /// point by more than a few centimetres (the way is then to be abandoned).
  bool shortenExit(const SearchContext& context, double reach);
  /// Ends the way out of the head early (something limits the line it takes): the spring takes
  /// the camera on, and the planned distance blends from the camera's own.
  void abandonExit(const SearchContext& context);
  /// Something limits the way out's line too near for a framed shot: the way out waits where its
  /// path has come to (riding with the focus) until the search's target gives a good shot, then
  /// leaves along the target's line; false (nothing changed) when the path is already
  /// kExitDistance out or the way out has waited `exitPatience` in all.
  bool holdExit(const ViewpointSearchSettings& settings);
  /// Whether this update's way out left the head along a new line (the line of sight's limit,
  /// found along the old one, no longer applies).
  bool exitTurned() const { return exitTurned_; }
  /// Plans on from where the camera is (after it went back along the player's trail): the
  /// planned viewpoint at its bearing, the distance blending from its own.
  void restartFrom(const SearchContext& context, const ViewpointSearchSettings& settings);
  ViewpointStatus status() const { return status_; }
  /// Forgets everything (e.g. when the search is switched off).
  void reset();

 private:
  /// A direction around the focus: world heading and elevation, degrees.
  struct Bearing {
    double heading = 0.0;
    double elevation = 0.0;
  };
  struct Planned {
    Bearing bearing;        // where the planned viewpoint is, seen from the focus
    double rate = 0.0;      // deg/s along the way to the target
    double distance = 0.0;  // m
  };
  enum class Way { Direct, OverTop };
  static constexpr int kPathProbe = -1;  // probeCandidate_ of the path probe
  static constexpr int kLeadProbe = -2;  // of the lead probe

  // answers
  void takeReports(const Frame& frame);
  void takeLeadReport(const SearchContext& context, const ViewpointSearchSettings& s);
  Eigen::Vector3d predictedFocus(const Frame& frame, const ViewpointSearchSettings& s) const;

  // the candidates of this update
  void placeCandidates(const SearchContext& context, const ViewpointSearchSettings& s);
  /// The bearing of candidate offsets from the user's viewpoint (the elevation clamped).
  Bearing bearingOf(const SearchContext& context, const CandidateOffset& offset,
                    const ViewpointSearchSettings& s) const;
  static Eigen::Vector3d unit(const Bearing& b);
  /// unit(b), remembered for the last few bearings (the planned, target and lead bearings come
  /// back within and across updates): the same value, without its trigonometry each time.
  Eigen::Vector3d unitOf(const Bearing& b);
  bool goodView(const Eigen::Vector3d& u, double free, int seen, int targets,
                const SearchContext& context, const ViewpointSearchSettings& s) const;
  /// How far from the focus a viewpoint along unit `u` stands (m): the user's distance, or, where
  /// the subject would show too big from there, as far as it is framed (`framed` false when a
  /// few estimates did not get there); at most framedFrom_, where every bearing is framed.
  struct Reach {
    double distance;
    bool framed;
  };
  Reach reachAlong(const Eigen::Vector3d& u, const SearchContext& context) const;
  /// goodView()'s shot-model part: from `distance` (m) along unit `u` the subject is framed
  /// and the eye outside it.
  bool framedFromOutside(const Eigen::Vector3d& u, double distance,
                         const SearchContext& context) const;
  /// What every candidate's cost of one update shares.
  struct CostBasis {
    double distance = 0.0;     // m, the user's
    double elevation = 0.0;    // deg, the user's, clamped to the search's range
    double comfortable = 0.0;  // m, below which pulling in costs most
  };
  static CostBasis costBasis(const SearchContext& context, const ViewpointSearchSettings& s);
  /// The cost of a viewpoint at bearing `b` (unit `u`) whose answer is `known`, reached from
  /// the planned viewpoint; `good` tells whether it gives a good shot.
  double cost(const Bearing& b, const Eigen::Vector3d& u, const ProbeSample& known, bool reachable,
              const CostBasis& basis, const SearchContext& context,
              const ViewpointSearchSettings& s, bool& good) const;
  void choose(const SearchContext& context, const ViewpointSearchSettings& s, double dt);
  /// Whether the planned viewpoint is at the target's bearing (the line of sight's report then
  /// tells of the target's line).
  bool plannedAtTarget() const;
  void setTarget(int candidate, const Bearing& bearing);
  /// The up to `count` candidates answered longest ago (or never) among those not `taken`
  /// (kCandidates flags), stalest first (ties in table order), written to `out`; how many.
  int stalest(const bool* taken, int count, int* out) const;

  // the planned viewpoint
  void start(const SearchContext& context, const ViewpointSearchSettings& s);
  void rebase(const SearchContext& context);
  void restartChoice();
  /// Where the planned viewpoint heads now: the target, or on the way over the top (up at the
  /// highest elevation, across, down) when the direct way is blocked.
  Bearing waypoint(const ViewpointSearchSettings& s) const;
  /// The bearing `angle` degrees from the planned viewpoint towards `to` (no further than it).
  Bearing towards(const Bearing& to, double angle) const;
  /// The target's bearing this update (after placeCandidates()): the user's own follows the
  /// player.
  void aimTarget();
  void swing(const ViewpointSearchSettings& s, double dt);
  /// While the way out waits: leaves along the target's line once it gives a good shot, or
  /// gives up the way out after `exitPatience`.
  void leaveWhenGood(const SearchContext& context, const ViewpointSearchSettings& s, double dt);
  /// The planned distance of this update, towards the reach along the planned unit `u`.
  void blendDistance(const SearchContext& context, const ViewpointSearchSettings& s, double dt,
                     const Eigen::Vector3d& u);
  /// First person: the routine's pose, reached on a smootherstep path after a switch.
  Pose enter(const Frame& frame, const SearchContext& context, const Pose& routine,
             const ViewpointSearchSettings& s);
  void addProbe(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Subject* subject,
                int candidate, const ViewpointSearchSettings& s);

  // probe answers, remembered by direction
  ProbeMemory memory_;
  ViewProbe probes_[kSearchProbes];
  int probeCandidate_[kSearchProbes] = {};
  bool pending_[kSearchProbes] = {};
  double contact_[kSearchProbes] = {};
  std::uint32_t blocked_[kSearchProbes] = {};
  int probeCount_ = 0;
  CamMode probeMode_ = CamMode::FirstPerson;  // of the published probes
  double probedAt_ = 0.0;                     // s, the clock when they were published
  Eigen::Vector3d pathStop_{0, 0, 0};         // m, where the last path probe's sphere stopped
  bool pathKnown_ = false;

  // this update's candidates: bearings, world directions and what the memory knows of them
  Bearing bearings_[kCandidates];
  Eigen::Vector3d directions_[kCandidates];
  // cos and sin of each candidate's elevation (deg), kept while the elevation stays the same
  double elevations_[kCandidates] = {};
  bool elevationKnown_[kCandidates] = {};
  double cosElevation_[kCandidates] = {};
  double sinElevation_[kCandidates] = {};
  // unit() of the last few bearings (their bits), replaced in turn
  static constexpr int kUnitMemo = 4;
  Bearing unitBearings_[kUnitMemo];
  Eigen::Vector3d unitVectors_[kUnitMemo];
  bool unitKnown_[kUnitMemo] = {};
  int unitNext_ = 0;
  // m from the focus at and beyond which any viewpoint gives a framed shot from outside the
  // subject (surelyFramedFrom()), for this update's context
  double framedFrom_ = std::numeric_limits<double>::infinity();
  SurelyFramed surelyFramed_;
  const ProbeSample* known_[kCandidates] = {};
  double unreachableUntil_[kCandidates] = {};  // s: no free way there until then

  // the target and the way there: an alternative keeps the world bearing it was chosen at
  int target_ = 0;
  Bearing targetBearing_;
  bool locked_ = false;  // the planned viewpoint follows the user's own exactly
  bool targetGood_ = true;
  double userGoodFor_ = 0.0;  // s the user's viewpoint has been good
  Bearing lead_;              // the bearing the lead probe tested
  bool leadPending_ = false;  // a lead probe answer arrived this update
  bool leadClear_ = true;     // the last lead probe found a good view
  double leadFree_ = 0.0;     // m, its free distance
  int leadSeen_ = 0;          // its sight targets unblocked
  Way way_ = Way::Direct;
  double blockedFor_ = 0.0;  // s the swing has waited at a blocked lead

  // the planned viewpoint
  bool running_ = false;  // planned state valid (third person or isometric)
  Planned planned_;
  double clock_ = 0.0;  // s
  bool exiting_ = false;
  bool entering_ = false;
  Eigen::Vector3d enterFrom_{0, 0, 0};      // m, the camera's offset from the focus as it began
  double enterElapsed_ = 0.0;               // s
  Eigen::Vector3d enterVelocity_{0, 0, 0};  // m/s
  Eigen::Vector3d exitFrom_{0, 0, 0};       // m, the camera's offset from the focus as it began
  double exitElapsed_ = 0.0;                // s
  double exitProgress_ = 0.0;               // of the way out, smootherstep of the elapsed time
  double exitLimit_ = 1e30;                 // m, how far out the way ends at most
  bool exitWaiting_ = false;                // the way out waits for a line free enough
  double exitWaited_ = 0.0;                 // s it has waited in all
  bool exitTurned_ = false;                 // this update it left along a new line
  Eigen::Vector3d exitPoint_{0, 0, 0};      // m, this update's point of the way, from the focus
  double blendElapsed_ = 0.0;
  double blendFrom_ = 0.0;  // m
  bool blending_ = false;
  bool swinging_ = false;
  double outSpeed_ = 0.0;                      // m/s of the keep-out's way out
  Eigen::Vector3d exitEnd_{0, 0, 0};           // m
  Eigen::Vector3d plannedDirection_{1, 0, 0};  // unit(planned_.bearing) while choosing
  bool inFirstPerson_ = false;  // the last steer was in first person: the next start leaves it
  ViewpointStatus status_;
};

}  // namespace gamecam::detail
