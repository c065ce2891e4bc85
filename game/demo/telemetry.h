// Per-frame telemetry of a playthrough (telemetry.csv) and the summary metrics
// computed from it (summary.json). Metres, seconds, degrees.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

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
};

/// The CSV header: the contract columns first (interfaces.md §2), then extras.
std::string telemetryHeader();
/// One CSV line (no newline), fixed precision so runs compare byte for byte.
std::string telemetryLine(const TelemetryRow& row);

/// Thresholds of the summary metrics, documented with their reasons.
struct MetricThresholds {
  float penetratingDepth = 0.01f;   ///< m: deeper counts as a penetrating frame (1 cm)
  float stuckDistance = 0.5f;       ///< m: farther than this from the desired position...
  float stuckSpeed = 0.1f;          ///< m/s: ...while slower than this counts as stuck
  float reversalAmplitude = 0.05f;  ///< m: camera-player distance swings smaller than this
                                    ///< are noise, not a reversal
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
  double maxPenetration = 0.0;  ///< m
  double stuckTime = 0.0;       ///< s
  double distanceReversalsPerSecond = 0.0;
  double maxAcceleration = 0.0;  ///< m/s^2, of the camera position
  double maxJerk = 0.0;          ///< m/s^3
  std::uint64_t stateHash = 0;   ///< FNV-1a over every row's line: the determinism gate
};

/// Computes the summary of rows taken at a fixed step `dt` (s).
Summary summarize(const std::vector<TelemetryRow>& rows, double dt,
                  const MetricThresholds& thresholds = MetricThresholds{});
/// `v` as a quoted JSON string (quotes, backslashes and control characters escaped).
std::string jsonString(const std::string& v);

/// The summary as JSON (keys in snake_case, fixed precision), with extra
/// string fields (script, level, avoidance, backend...) first.
std::string summaryJson(const Summary& s,
                        const std::vector<std::pair<std::string, std::string>>& fields);

}  // namespace gamecam::game
