// Telemetry lines and the summary metrics of a playthrough.
#include "telemetry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shot_quality.h"

namespace gamecam::game {

std::string telemetryHeader(bool pixelCheck) {
  return std::string(
             "frame,time,mode,player_x,player_y,player_z,player_yaw,cam_x,cam_y,cam_z,cam_yaw,"
             "cam_pitch,des_x,des_y,des_z,occluded,penetration,avoidance,focus_x,focus_y,focus_z,"
             "tpc_angle,tpc_distance,ray_hit,sphere_contacts,seen_fraction,screen_height,bad_shot,"
             "shot_fault,view_yaw,view_elevation,los_limit") +
         (pixelCheck ? ",pixel_seen_fraction" : "");
}

std::string telemetryLine(const TelemetryRow& r, bool pixelCheck) {
  char buf[720];
  std::snprintf(buf, sizeof(buf),
                "%d,%.6f,%s,%.5f,%.5f,%.5f,%.4f,%.5f,%.5f,%.5f,%.4f,%.4f,%.5f,%.5f,%.5f,%d,%.5f,"
                "%s,%.5f,%.5f,%.5f,%.4f,%.4f,%.5f,%d,%.4f,%.4f,%d,%s,%.1f,%.1f,%.4f",
                r.frame, r.time, r.mode.c_str(), r.player.x(), r.player.y(), r.player.z(),
                r.playerYaw, r.camera.x(), r.camera.y(), r.camera.z(), r.cameraYaw, r.cameraPitch,
                r.desired.x(), r.desired.y(), r.desired.z(), r.occluded ? 1 : 0, r.penetration,
                r.avoidance.c_str(), r.focus.x(), r.focus.y(), r.focus.z(), r.tpcAngle,
                r.tpcDistance, r.rayHit, r.sphereContacts, r.seenFraction, r.screenHeight,
                r.badShot ? 1 : 0, shotFaultName(r.shotFaults), r.viewYaw, r.viewElevation,
                r.losLimit);
  if (!pixelCheck) return buf;
  char pixel[32];
  std::snprintf(pixel, sizeof(pixel), ",%.4f", r.pixelSeenFraction);
  return std::string(buf) + pixel;
}

std::uint64_t stateHashStep(std::uint64_t h, const std::string& line) {
  for (unsigned char c : line) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

namespace {

// Counts reversals of x[0, n) with hysteresis: a reversal is a change between rising
// and falling, each move at least `amplitude` long (smaller wiggles are noise).
int countReversals(const double* x, std::size_t n, double amplitude) {
  if (n == 0) return 0;
  int reversals = 0;
  int direction = 0;  // +1 rising, -1 falling, 0 not yet known
  double hi = x[0], lo = x[0], extreme = x[0];
  for (const double* p = x; p != x + n; ++p) {
    const double v = *p;
    if (direction == 0) {
      hi = std::max(hi, v);
      lo = std::min(lo, v);
      if (hi - lo >= amplitude) {
        direction = (v == hi) ? 1 : -1;
        extreme = v;
      }
    } else if (direction == 1) {
      if (v > extreme) {
        extreme = v;
      } else if (extreme - v >= amplitude) {
        ++reversals;
        direction = -1;
        extreme = v;
      }
    } else {
      if (v < extreme) {
        extreme = v;
      } else if (v - extreme >= amplitude) {
        ++reversals;
        direction = 1;
        extreme = v;
      }
    }
  }
  return reversals;
}

bool rowFinite(const TelemetryRow& r) {
  return r.player.allFinite() && r.focus.allFinite() && r.camera.allFinite() &&
         r.desired.allFinite() && std::isfinite(r.playerYaw) && std::isfinite(r.cameraYaw) &&
         std::isfinite(r.cameraPitch) && std::isfinite(r.penetration) &&
         std::isfinite(r.seenFraction) && std::isfinite(r.screenHeight) &&
         std::isfinite(r.tpcAngle) && std::isfinite(r.tpcDistance);
}

// Whether row i is held: far from its desired position and (nearly) still since row i - 1.
bool heldFrame(const std::vector<TelemetryRow>& rows, std::size_t i, double dt,
               const MetricThresholds& th) {
  if (i == 0) return false;
  const TelemetryRow& r = rows[i];
  const double speed = (r.camera - rows[i - 1].camera).cast<double>().norm() / dt;
  const double off = (r.camera - r.desired).cast<double>().norm();
  return off > th.stuckDistance && speed < th.stuckSpeed;
}

// Ends a stretch of `heldRun` held frames: it counts as stuck when it lasted th.stuckStretch.
void endHeldStretch(Summary& s, int& heldRun, double dt, const MetricThresholds& th) {
  if (heldRun * dt >= th.stuckStretch - 1e-6) s.stuckTime += heldRun * dt;
  heldRun = 0;
}

// Occlusion, penetration, distance and the camera's motion derivatives.
void addMotion(Summary& s, const std::vector<TelemetryRow>& rows, std::size_t i, double dt,
               const MetricThresholds& th) {
  const TelemetryRow& r = rows[i];
  if (r.penetration > th.penetratingDepth) ++s.penetratingFrames;
  s.maxPenetration = std::max(s.maxPenetration, double(r.penetration));
  if (i >= 2) {
    const Eigen::Vector3d a =
        (rows[i].camera.cast<double>() - 2.0 * rows[i - 1].camera.cast<double>() +
         rows[i - 2].camera.cast<double>()) /
        (dt * dt);
    s.maxAcceleration = std::max(s.maxAcceleration, a.norm());
    if (r.mode != "first_person") {
      s.maxJudgedAcceleration = std::max(s.maxJudgedAcceleration, a.norm());
      if (a.norm() > th.cutAcceleration) ++s.cuts;
    }
  }
  if (i >= 3) {
    const Eigen::Vector3d j =
        (rows[i].camera.cast<double>() - 3.0 * rows[i - 1].camera.cast<double>() +
         3.0 * rows[i - 2].camera.cast<double>() - rows[i - 3].camera.cast<double>()) /
        (dt * dt * dt);
    s.maxJerk = std::max(s.maxJerk, j.norm());
  }
}

// The shot counters of one row; `badRun` counts the current stretch of bad shots.
void addShot(Summary& s, const TelemetryRow& r, int& badRun, int& longestBadRun, double& seenSum) {
  if (r.mode == "first_person") {
    badRun = 0;
    return;
  }
  ++s.judgedFrames;
  seenSum += r.seenFraction;
  if (!r.badShot) {
    badRun = 0;
    return;
  }
  ++s.badShotFrames;
  longestBadRun = std::max(longestBadRun, ++badRun);
  if (r.shotFaults & kShotUnseen) ++s.unseenFrames;
  if (r.shotFaults & kShotInside) ++s.insideFrames;
  if (r.shotFaults & kShotClose) ++s.closeFrames;
}

}  // namespace

Summary summarize(const std::vector<TelemetryRow>& rows, double dt, const MetricThresholds& th) {
  Summary s;
  s.frames = static_cast<int>(rows.size());
  s.duration = s.frames * dt;
  s.stateHash = kStateHashStart;
  int run = 0, longestRun = 0, badRun = 0, longestBadRun = 0, heldRun = 0;
  double seenSum = 0.0;
  std::vector<double> distances;
  distances.reserve(rows.size());
  int judgedReversals = 0;
  std::size_t judgedFrom = 0;  // where the current stretch of judged frames began
  for (size_t i = 0; i < rows.size(); ++i) {
    const TelemetryRow& r = rows[i];
    s.stateHash = stateHashStep(s.stateHash, telemetryLine(r));
    if (r.occluded) {
      ++s.occludedFrames;
      longestRun = std::max(longestRun, ++run);
    } else {
      run = 0;
    }
    if (!rowFinite(r)) ++s.nonFiniteValues;
    distances.push_back((r.camera - r.focus).cast<double>().norm());
    if (r.mode == "first_person") {  // a stretch of judged frames ends before this one
      judgedReversals +=
          countReversals(distances.data() + judgedFrom, i - judgedFrom, th.reversalAmplitude);
      judgedFrom = i + 1;
    }
    addMotion(s, rows, i, dt, th);
    if (heldFrame(rows, i, dt, th)) {
      ++heldRun;
    } else {
      endHeldStretch(s, heldRun, dt, th);
    }
    addShot(s, r, badRun, longestBadRun, seenSum);
  }
  endHeldStretch(s, heldRun, dt, th);
  if (s.frames > 0) {
    s.occludedFraction = double(s.occludedFrames) / s.frames;
    s.penetratingFraction = double(s.penetratingFrames) / s.frames;
  }
  if (s.judgedFrames > 0) {
    s.badShotFraction = double(s.badShotFrames) / s.judgedFrames;
    s.meanSeenFraction = seenSum / s.judgedFrames;
  }
  s.longestOccluded = longestRun * dt;
  s.longestBadShot = longestBadRun * dt;
  if (s.duration > 0) {
    s.distanceReversalsPerSecond =
        countReversals(distances.data(), distances.size(), th.reversalAmplitude) / s.duration;
  }
  judgedReversals += countReversals(distances.data() + judgedFrom, distances.size() - judgedFrom,
                                    th.reversalAmplitude);
  if (s.judgedFrames > 0) s.judgedReversalsPerSecond = judgedReversals / (s.judgedFrames * dt);
  return s;
}

render::Json summaryJson(const Summary& s,
                         const std::vector<std::pair<std::string, std::string>>& fields,
                         const std::vector<std::pair<std::string, render::Json>>& members) {
  using render::fixedDecimals;
  render::Json o = render::Json::object();
  for (const auto& [k, v] : fields) o[k] = v;
  o["frames"] = s.frames;
  o["duration_s"] = fixedDecimals(s.duration, 4);
  o["wall_time_s"] = fixedDecimals(s.wallTime, 4);
  o["occluded_fraction"] = fixedDecimals(s.occludedFraction, 6);
  o["longest_occluded_s"] = fixedDecimals(s.longestOccluded, 4);
  o["occluded_frames"] = s.occludedFrames;
  o["penetrating_fraction"] = fixedDecimals(s.penetratingFraction, 6);
  o["penetrating_frames"] = s.penetratingFrames;
  o["max_penetration_m"] = fixedDecimals(s.maxPenetration, 5);
  o["stuck_time_s"] = fixedDecimals(s.stuckTime, 4);
  o["distance_reversals_per_s"] = fixedDecimals(s.distanceReversalsPerSecond, 4);
  o["judged_reversals_per_s"] = fixedDecimals(s.judgedReversalsPerSecond, 4);
  o["max_acceleration_m_s2"] = fixedDecimals(s.maxAcceleration, 3);
  o["max_jerk_m_s3"] = fixedDecimals(s.maxJerk, 3);
  o["judged_frames"] = s.judgedFrames;
  o["bad_shot_frames"] = s.badShotFrames;
  o["bad_shot_fraction"] = fixedDecimals(s.badShotFraction, 6);
  o["longest_bad_shot_s"] = fixedDecimals(s.longestBadShot, 4);
  o["unseen_frames"] = s.unseenFrames;
  o["inside_frames"] = s.insideFrames;
  o["close_frames"] = s.closeFrames;
  o["mean_seen_fraction"] = fixedDecimals(s.meanSeenFraction, 4);
  o["cuts"] = s.cuts;
  o["max_judged_acceleration_m_s2"] = fixedDecimals(s.maxJudgedAcceleration, 3);
  o["non_finite_values"] = s.nonFiniteValues;
  for (const auto& [k, v] : members) o[k] = v;
  char hex[24];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(s.stateHash));
  o["state_hash"] = hex;
  return o;
}

}  // namespace gamecam::game
