// `gamecam join OUT SEGMENT_DIR...`: the segments of one playthrough put back together -- the
// videos concatenated without re-encoding (ffmpeg's concat demuxer, stream copy), telemetry under
// one header, the PNG sequences, screenshots, and the whole run's summary.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gamecam::game {

/// What a join wrote.
struct JoinResult {
  std::string outDir;
  std::string telemetryPath;             ///< OUT/telemetry.csv
  std::string summaryPath;               ///< OUT/summary.json: the whole run's
  std::string videoPath;                 ///< OUT/<the segments' video name>; empty: none
  std::string framesDir;                 ///< OUT/<the segments' frames folder>; empty: none
  std::vector<std::string> screenshots;  ///< copied into OUT
  int segments = 0;
  std::int64_t frames = 0;  ///< of the whole run
  std::string stateHash;    ///< the whole run's, hex
};

/// Joins the segment folders (any order) into `outDir`. Everything is checked before anything is
/// written: each folder must hold a complete segment (segment.json), all of one run (script,
/// size, frame rate, overlay, strategy, build commit, segment count) with every segment 1..N
/// exactly once, and each segment's telemetry must continue the one before it (state hashes).
/// Throws std::invalid_argument naming the segment and the fix otherwise; std::runtime_error
/// when an output cannot be written or ffmpeg fails (no partial output is left).
JoinResult joinSegments(const std::string& outDir, const std::vector<std::string>& segmentDirs,
                        const std::string& ffmpeg = "ffmpeg");

/// The `gamecam join` subcommand (argv[0] is "join"); its exit code (0, or 2 with a message).
int joinMain(int argc, char** argv);

}  // namespace gamecam::game
