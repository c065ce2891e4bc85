// Per-frame telemetry of a playthrough (telemetry.csv) and the summary metrics
// computed from it (summary.json). Metres, seconds, degrees.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <gamecam/render/json_file.h>

namespace gamecam::game {

/// One simulated frame, as measured by the game against the level.
struct TelemetryRow {
  int frame = 0;
  double time = 0.0;                 ///< s, simulated
  std::string mode;                  ///< first_person | third_person | isometric
  std::string avoidance;             ///< none | ray | sphere | ray+sphere | ...
  Eigen::Vector3f player{0, 0, 0};   ///< feet position, m
  float playerYaw = 0.0f;            ///< deg
  Eigen::Vector3f focus{0, 0, 0};    ///< the point the camera frames, m
  Eigen::Vector3f camera{0, 0, 0};   ///< m
  float cameraYaw = 0.0f;            ///< deg, unbounded
  float cameraPitch = 0.0f;          ///< deg
  Eigen::Vector3f desired{0, 0, 0};  ///< the camera's desired position (corrected), m
  bool occluded = false;             ///< segment camera -> focus hits level geometry
  float penetration = 0.0f;          ///< m, near-plane sphere depth into geometry
  float tpcAngle = 0.0f;             ///< deg
  float tpcDistance = 0.0f;          ///< m
  float rayHit = -1.0f;              ///< m, the t reported to the camera, -1: none
  int sphereContacts = 0;            ///< triangles touching the camera's sphere
  float seenFraction = 0.0f;         ///< of the player's 17 samples seen (shot_quality.h)
  float screenHeight = 0.0f;         ///< picture heights the player's outline covers
  bool badShot = false;              ///< a judged frame (not first person) failing the rules
  unsigned shotFaults = 0;           ///< ShotFault bits of a bad shot
  float viewYaw = 0.0f;              ///< deg, the viewpoint search's chosen heading offset
  float viewElevation = 0.0f;        ///< deg, its elevation offset (0, 0: the user's viewpoint)
  float losLimit = -1.0f;            ///< m, the line of sight's distance limit; -1: none
  float pixelSeenFraction = -1.0f;   ///< of the player's pixels seen (--pixel-check), < 0: not
                                     ///< measured
};

/// The CSV header: the contract columns first (interfaces.md §2), then extras; with
/// `pixelCheck` a last column pixel_seen_fraction (`gamecam play --pixel-check`).
std::string telemetryHeader(bool pixelCheck = false);
/// One CSV line (no newline), fixed precision so runs compare byte for byte; with `pixelCheck`
/// the row's pixelSeenFraction last.
std::string telemetryLine(const TelemetryRow& row, bool pixelCheck = false);

/// Thresholds of the summary metrics, documented with their reasons.
struct MetricThresholds {
  float penetratingDepth = 0.01f;   ///< m: deeper counts as a penetrating frame (1 cm)
  float stuckDistance = 0.5f;       ///< m: farther than this from the desired position...
  float stuckSpeed = 0.1f;          ///< m/s: ...while slower than this counts as stuck...
  float stuckStretch = 0.1f;        ///< s: ...for at least this long (6 frames at 60 Hz): a
                                    ///< spring's speed crosses zero for a frame where it turns
                                    ///< round or starts after a step, which no viewer sees held
  float reversalAmplitude = 0.05f;  ///< m: camera-player distance swings smaller than this
                                    ///< are noise, not a reversal
  float cutAcceleration = 5000.0f;  ///< m/s^2: a frame outside first person whose camera
                                    ///< acceleration (second difference of the position)
                                    ///< exceeds this is a cut: ~1.4 m of position change in
                                    ///< one 60 Hz frame, what a viewer sees as a jump
};

/// The metrics of a playthrough (summary.json).
struct Summary {
  int frames = 0;
  double duration = 0.0;          ///< s, simulated
  double wallTime = 0.0;          ///< s, real
  double occludedFraction = 0.0;  ///< of frames
  double longestOccluded = 0.0;   ///< s
  int occludedFrames = 0;
  double penetratingFraction = 0.0;  ///< of frames deeper than MetricThresholds::penetratingDepth
  int penetratingFrames = 0;
  double maxPenetration = 0.0;              ///< m
  double stuckTime = 0.0;                   ///< s
  double distanceReversalsPerSecond = 0.0;  ///< of the camera-focus distance, every frame
  /// The same over the judged frames only (third person and isometric: a first-person eye's
  /// distance to the focus is its spring's lag behind the head, not a shot's distance), counted
  /// within each stretch of judged frames, per second of judged time
  double judgedReversalsPerSecond = 0.0;
  double maxAcceleration = 0.0;   ///< m/s^2, of the camera position
  double maxJerk = 0.0;           ///< m/s^3
  int judgedFrames = 0;           ///< third-person and isometric frames (shots judged)
  int badShotFrames = 0;          ///< judged frames that are bad shots
  double badShotFraction = 0.0;   ///< of judged frames
  double longestBadShot = 0.0;    ///< s, longest run of consecutive bad shots
  int unseenFrames = 0;           ///< bad shots with fewer than half the samples seen
  int insideFrames = 0;           ///< bad shots with the camera inside the player
  int closeFrames = 0;            ///< bad shots with the player too big in the picture
  double meanSeenFraction = 0.0;  ///< over judged frames
  int cuts = 0;                   ///< frames outside first person accelerating > cutAcceleration
  double maxJudgedAcceleration = 0.0;  ///< m/s^2, the largest outside first person
  int nonFiniteValues = 0;             ///< rows with a non-finite number (none in a sound run)
  std::uint64_t stateHash = 0;         ///< FNV-1a over every row's line: the determinism gate
};

/// The state hash before any row (FNV-1a's offset basis).
constexpr std::uint64_t kStateHashStart = 14695981039346656037ull;
/// The state hash `hash` continued over one row's telemetryLine() (no newline): Summary's
/// stateHash is this over every row from kStateHashStart, so hashes of consecutive parts chain.
std::uint64_t stateHashStep(std::uint64_t hash, const std::string& line);

/// Computes the summary of rows taken at a fixed step `dt` (s).
Summary summarize(const std::vector<TelemetryRow>& rows, double dt,
                  const MetricThresholds& thresholds = MetricThresholds{});
/// The summary as summary.json holds it: the `fields` (script, level, avoidance, backend...)
/// first as strings, then the metrics (keys in snake_case, each rounded to fixed decimals so
/// runs compare byte for byte), then `members` (e.g. {"pixel_check", pixelCheckJson()}), then
/// the state hash as 16 hex digits.
render::Json summaryJson(const Summary& s,
                         const std::vector<std::pair<std::string, std::string>>& fields,
                         const std::vector<std::pair<std::string, render::Json>>& members = {});

}  // namespace gamecam::game
