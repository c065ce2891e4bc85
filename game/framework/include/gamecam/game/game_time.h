// GameTime: the simulated clock an XNA-style Game hands to Update and Draw, on a fixed time step.
#pragma once

#include <cmath>
#include <cstdint>

namespace gamecam::game {

/// Snapshot of the simulated clock for one frame (XNA's GameTime, in seconds).
///
/// Frame i has the time t_i = i / frame_rate: TotalGameTime is computed from the frame index,
/// never accumulated, so it does not drift over long runs. Every frame advances the simulation
/// by exactly ElapsedGameTime (the fixed step), including frame 0.
struct GameTime {
  double TotalGameTime = 0.0;    ///< s, time of this frame: Frame / frame rate (0 on frame 0)
  double ElapsedGameTime = 0.0;  ///< s, the fixed step this frame advances by (1/60 at 60 Hz)
  std::int64_t Frame = 0;        ///< index of this frame, 0 for the first Update
  bool IsRunningSlowly = false;  ///< always false: the headless loop never falls behind
};

/// Tolerance for "frame time >= event time": 1e-9 s, so `at: 0.5` at 60 Hz lands on frame 30
/// although 30/60 may round below 0.5.
inline constexpr double kFrameTimeEpsilon = 1e-9;

/// The first frame i with i / frameRate >= seconds - kFrameTimeEpsilon (0 for seconds <= 0 or
/// NaN, saturating at 2^62 for huge times). frameRate in Hz, > 0.
inline std::int64_t FirstFrameAtOrAfter(double seconds, double frameRate) {
  const double f = std::ceil((seconds - kFrameTimeEpsilon) * frameRate);
  if (!(f > 0.0)) return 0;
  constexpr double kMaxFrame = 4611686018427387904.0;  // 2^62
  return f >= kMaxFrame ? static_cast<std::int64_t>(kMaxFrame) : static_cast<std::int64_t>(f);
}

/// Time of frame `frame` at `frameRate` Hz, in seconds: frame / frameRate.
inline double FrameTime(std::int64_t frame, double frameRate) {
  return static_cast<double>(frame) / frameRate;
}

}  // namespace gamecam::game
