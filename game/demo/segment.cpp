// Segment specifications and their frame ranges.
#include "segment.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace gamecam::game {

namespace {

// A whole decimal number in [min, max], or throws std::invalid_argument(`what` ...).
long long wholeNumber(const std::string& text, long long min, long long max,
                      const std::string& what) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      text.size() > 9) {
    throw std::invalid_argument(what + ": '" + text + "' is not a whole number");
  }
  const long long v = std::atoll(text.c_str());
  if (v < min || v > max) {
    throw std::invalid_argument(what + ": " + text + " is outside " + std::to_string(min) + ".." +
                                std::to_string(max));
  }
  return v;
}

const char* read(const EnvironmentReader& env, const char* name) {
  const char* v = env ? env(name) : std::getenv(name);
  return v != nullptr && *v != '\0' ? v : nullptr;
}

Segment fromKubernetes(const EnvironmentReader& env, const char* index) {
  const char* count = read(env, "GAMECAM_SEGMENTS");
  if (!count) {
    throw std::invalid_argument(
        "--segment auto: JOB_COMPLETION_INDEX is set (a Kubernetes Indexed Job) but "
        "GAMECAM_SEGMENTS is not; set it to the Job's spec.completions (README 'Splitting a "
        "video across machines')");
  }
  Segment s;
  s.count = int(wholeNumber(count, 1, kMaxSegments, "GAMECAM_SEGMENTS"));
  s.index = int(wholeNumber(index, 0, s.count - 1,
                            "JOB_COMPLETION_INDEX (from 0, below GAMECAM_SEGMENTS)")) +
            1;
  return s;
}

Segment fromSlurm(const EnvironmentReader& env, const char* id) {
  const char* count = read(env, "SLURM_ARRAY_TASK_COUNT");
  const char* min = read(env, "SLURM_ARRAY_TASK_MIN");
  const char* step = read(env, "SLURM_ARRAY_TASK_STEP");
  if (!count || !min) {
    throw std::invalid_argument(
        "--segment auto: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT or "
        "SLURM_ARRAY_TASK_MIN is not (a Slurm older than 17.11?); give --segment K/N instead");
  }
  if (step && std::string(step) != "1") {
    throw std::invalid_argument(std::string("--segment auto: the Slurm array's step is ") + step +
                                "; submit a contiguous array, e.g. sbatch --array=1-4");
  }
  Segment s;
  s.count = int(wholeNumber(count, 1, kMaxSegments, "SLURM_ARRAY_TASK_COUNT"));
  const long long first = wholeNumber(min, 0, 100000000, "SLURM_ARRAY_TASK_MIN");
  s.index = int(wholeNumber(id, first, first + s.count - 1,
                            "SLURM_ARRAY_TASK_ID (within the array's MIN..MIN+COUNT-1)") -
                first) +
            1;
  return s;
}

}  // namespace

Segment parseSegment(const std::string& text) {
  const std::string head = "--segment " + text + ": ";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw std::invalid_argument(head +
                                "expected K/N (segment K of N, from 1), e.g. --segment "
                                "2/4, or auto");
  }
  Segment s;
  try {
    s.count = int(wholeNumber(text.substr(slash + 1), 1, kMaxSegments, "N"));
    s.index = int(wholeNumber(text.substr(0, slash), 1, s.count, "K (from 1 to N)"));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(head + e.what() + "; expected K/N with 1 <= K <= N <= " +
                                std::to_string(kMaxSegments) + ", e.g. --segment 2/4");
  }
  return s;
}

Segment segmentFromEnvironment(const EnvironmentReader& env) {
  if (const char* v = read(env, "GAMECAM_SEGMENT")) {
    try {
      return parseSegment(v);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--segment auto: GAMECAM_SEGMENT=") + v + ": " +
                                  e.what());
    }
  }
  try {
    if (const char* v = read(env, "JOB_COMPLETION_INDEX")) return fromKubernetes(env, v);
    if (const char* v = read(env, "SLURM_ARRAY_TASK_ID")) return fromSlurm(env, v);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind("--segment auto", 0) == 0) throw;
    throw std::invalid_argument("--segment auto: " + what);
  }
  throw std::invalid_argument(
      "--segment auto: no segment in the environment; set GAMECAM_SEGMENT=K/N (e.g. from a CI "
      "matrix), or run in a Kubernetes Indexed Job (JOB_COMPLETION_INDEX, with GAMECAM_SEGMENTS) "
      "or a Slurm job array (SLURM_ARRAY_TASK_ID), or give --segment K/N");
}

std::string segmentName(const Segment& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

int keyframeInterval(double frameRate) {
  return std::max(1, static_cast<int>(std::lround(frameRate)));
}

FrameRange segmentFrames(const Segment& s, std::int64_t totalFrames, int unit) {
  const std::int64_t n = s.count, u = std::max(1, unit);
  auto bound = [&](std::int64_t k) {
    if (k >= n) return totalFrames;
    return std::min(totalFrames, (2 * k * totalFrames + n * u) / (2 * n * u) * u);
  };
  for (std::int64_t k = 1; k <= n; ++k) {
    if (bound(k) <= bound(k - 1)) {
      const std::int64_t most = std::max<std::int64_t>(1, totalFrames / u);
      throw std::invalid_argument("--segment " + segmentName(s) + ": the script's " +
                                  std::to_string(totalFrames) + " frames make at most " +
                                  std::to_string(most) + " segments (each starts on a key " +
                                  "frame, every " + std::to_string(u) + " frames); use at most " +
                                  std::to_string(most) + " segments");
    }
  }
  return {bound(s.index - 1), bound(s.index)};
}

}  // namespace gamecam::game
