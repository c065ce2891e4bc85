// The viewpoint search as a stage of the camera (beyond the thesis): a fixed table of candidate
// viewpoints around the player (the user's own, raised, lowered, swung left and right), a few
// probed by the game each update from where the player's focus will be shortly (a sphere swept
// from there, then sight rays to the subject), each scored by the shot it will give (seen,
// framed, not inside, not pulled in, close to the user's choice and to where the camera is
// heading); the planned viewpoint swings to the best one at a bounded angular speed and
// acceleration. The camera knows no geometry: it only reads the probes' answers.
// camera/MODEL.md states the model.
#pragma once

#include <cstdint>

#include "camera_state.h"
#include "gamecam/camera_settings.h"
#include "gamecam/camera_types.h"
#include "shot_model.h"

namespace gamecam::detail {

/// A candidate viewpoint: heading and elevation offsets from the user's viewpoint, degrees.
struct CandidateOffset {
  double yawDeg;
  double elevationDeg;
};

/// The candidate table; index 0 is the user's own viewpoint.
constexpr int kCandidates = 26;
extern const CandidateOffset kCandidateOffsets[kCandidates];

/// What the search needs to know of one update besides the frame.
struct SearchContext {
  double baseHeadingDeg = 0.0;    ///< heading of the user's viewpoint seen from the focus
  double baseElevationDeg = 0.0;  ///< its elevation above the focus
  double userDistance = 8.0;      ///< m, the mode's distance
  double allowedHeight = 0.8;     ///< picture heights the subject may cover
  Subject subject;                ///< at this update's focus
  Lens lens;
  double nearRadius = 0.138;            ///< m, the camera's near-plane sphere
  Eigen::Vector3d camera{0, 0, 0};      ///< m, the camera's position before this update
  double routineYawDeg = 0.0;           ///< the routine's desired yaw (the yaw is kept near it)
};

/// One candidate's last answer.
struct CandidateState {
  bool known = false;
  double unreachableUntil = -1.0;  ///< s on the search's clock: no free way there till then
  double free = 0.0;      ///< m, the probe's free distance from the (predicted) focus
  double probedAt = 0.0;  ///< s on the search's clock
  int seen = 0;           ///< sight targets unblocked
  int targets = 0;        ///< sight targets tested
};

class ViewpointSearch {
 public:
  /// Takes the answer to probe `index` of the last publish: the sweep's contact distance (m, >=
  /// the length: clear) and the bit mask of blocked sight targets. Probe 0 is the path probe
  /// (from the focus to where it will be) when the player moves, else a candidate.
  void report(int index, double contactDistance, std::uint32_t blockedTargets);
  int probeCount() const { return probeCount_; }
  const ViewProbe& probe(int index) const { return probes_[index]; }

  /// The desired pose of this update: the routine's in first person (the search rests there),
  /// else the planned viewpoint moved towards the best candidate.
  Pose steer(const Frame& frame, const SearchContext& context, const Pose& routine,
             const ViewpointSearchSettings& settings);
  /// Publishes this update's probes (none when `enabled` is false or in first person).
  void publish(bool enabled, const Frame& frame, const SearchContext& context,
               const ViewpointSearchSettings& settings);
  /// Whether the planned viewpoint is moving (the line of sight then turns).
  bool swinging() const { return swinging_; }
  ViewpointStatus status() const { return status_; }
  /// Forgets everything (e.g. when the search is switched off).
  void reset();

 private:
  struct Planned {
    double yaw = 0.0;        // deg, offset from the user's heading
    double elevation = 0.0;  // deg, offset from the user's elevation
    double rate = 0.0;       // deg/s along the way to the target
    double distance = 0.0;   // m
  };

  void takeReports(const Frame& frame);
  /// Forgets the candidates and the target (a new start, a new mode).
  void restartChoice();
  void start(const SearchContext& context);
  void rebase(const SearchContext& context);
  double cost(int candidate, const SearchContext& context, const ViewpointSearchSettings& s,
              bool& good) const;
  void choose(const SearchContext& context, const ViewpointSearchSettings& settings, double dt);
  /// Whether a viewpoint in direction u with `free` metres free and `seen` of `targets` sight
  /// targets unblocked gives a good shot.
  bool goodView(const Eigen::Vector3d& u, double free, int seen, int targets,
                const SearchContext& context, const ViewpointSearchSettings& s) const;
  /// The offsets the planned viewpoint heads for now: the target, or on the way over the top
  /// (up at the highest elevation, across, down) when the direct way is blocked.
  CandidateOffset waypoint(const ViewpointSearchSettings& s) const;
  /// The offsets `angle` degrees from the planned viewpoint towards `to` (no further than it).
  CandidateOffset towards(const CandidateOffset& to, double angle,
                          const ViewpointSearchSettings& s) const;
  void takeLeadReport(const SearchContext& context, const ViewpointSearchSettings& s);
  void swing(const ViewpointSearchSettings& settings, double dt);
  void blendDistance(const SearchContext& context, const ViewpointSearchSettings& s, double dt);
  Eigen::Vector3d direction(const SearchContext& context, double yawOffset,
                            double elevationOffset, const ViewpointSearchSettings& s) const;
  /// The candidate probed longest ago (never probed first) that is not among `taken`.
  int stalest(const int* taken, int count) const;

  /// Where candidates are probed from this update: the focus moved on by its velocity for
  /// predictionTime, as far as the last path probe found free.
  Eigen::Vector3d predictedFocus(const Frame& frame, const ViewpointSearchSettings& s) const;

  static constexpr int kPathProbe = -1;  // probeCandidate_ of the path probe
  static constexpr int kLeadProbe = -2;  // of the lead probe (the way ahead of a swing)
  enum class Way { Direct, OverTop };

  CandidateState candidates_[kCandidates];
  ViewProbe probes_[kMaxViewProbes];
  int probeCandidate_[kMaxViewProbes] = {};
  bool pending_[kMaxViewProbes] = {};
  double contact_[kMaxViewProbes] = {};
  std::uint32_t blocked_[kMaxViewProbes] = {};
  Eigen::Vector3d pathStop_{0, 0, 0};  // m, where the last path probe's sphere stopped
  bool pathKnown_ = false;
  CandidateOffset lead_{0, 0};  // the offsets the lead probe tested
  bool leadPending_ = false;    // a lead probe answer arrived this update
  bool leadClear_ = true;       // the last lead probe found a good view
  double leadFree_ = 0.0;       // m, its free distance
  int leadSeen_ = 0;            // its sight targets unblocked
  Way way_ = Way::Direct;
  double blockedFor_ = 0.0;  // s the swing has waited at a blocked lead
  int probeCount_ = 0;
  CamMode probeMode_ = CamMode::FirstPerson;  // of the published probes
  double probedAt_ = 0.0;                      // s, the clock when they were published

  bool running_ = false;  // planned state valid (third person or isometric)
  CamMode mode_ = CamMode::ThirdPerson;
  double baseHeading_ = 0.0;    // deg, of the last update
  double baseElevation_ = 0.0;  // deg
  Planned planned_;
  int target_ = 0;
  bool targetGood_ = true;
  double userGoodFor_ = 0.0;  // s the user's viewpoint has been good
  double clock_ = 0.0;        // s
  double blendElapsed_ = 0.0;
  double blendFrom_ = 0.0;  // m
  bool blending_ = false;
  bool swinging_ = false;
  ViewpointStatus status_;
};

}  // namespace gamecam::detail
