// Segments of a playthrough: `gamecam play --segment K/N` (or `auto`, from a CI matrix, a
// Kubernetes Indexed Job or a Slurm job array) renders only the K-th of N equal parts of the
// timeline, cut on frame boundaries.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace gamecam::game {

/// Segment `index` of `count` (both from 1: 1/4 is the first quarter).
struct Segment {
  int index = 1;
  int count = 1;
};

/// The frames [first, end) of a segment.
struct FrameRange {
  std::int64_t first = 0;
  std::int64_t end = 0;
};

/// The most segments a run may be cut into.
constexpr int kMaxSegments = 10000;

/// "K/N" (1 <= K <= N <= kMaxSegments) as a Segment. Throws std::invalid_argument with a message
/// quoting `text` and showing a valid example.
Segment parseSegment(const std::string& text);

/// Reads a variable of the environment: its value or nullptr (getenv by default).
using EnvironmentReader = std::function<const char*(const char*)>;

/// `--segment auto`: the first of GAMECAM_SEGMENT=K/N (a CI matrix sets it); a Kubernetes
/// Indexed Job's JOB_COMPLETION_INDEX (from 0) with GAMECAM_SEGMENTS=N (the Job's completions);
/// a Slurm job array's SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_MIN and
/// SLURM_ARRAY_TASK_COUNT (step 1). Throws std::invalid_argument naming the variable and the fix
/// when none is set or a value is bad.
Segment segmentFromEnvironment(const EnvironmentReader& env = nullptr);

/// "K/N".
std::string segmentName(const Segment& segment);

/// Frames between the key frames of a `gamecam play` video: one second's (at least 1). Segments
/// are cut on multiples of it, so each starts on a key frame of the unsplit run's video too.
int keyframeInterval(double frameRate);

/// The frames of `segment` in a run of `totalFrames`: [b(K-1), b(K)) with b(k) = k T / N rounded
/// to the nearest multiple of `unit` frames (b(N) = T). Throws std::invalid_argument when a
/// segment would be empty (too many segments for the run).
FrameRange segmentFrames(const Segment& segment, std::int64_t totalFrames, int unit = 1);

}  // namespace gamecam::game
