// SegmentRecord: what a `gamecam play --segment K/N` run leaves in its folder for `gamecam join`
// (segment.json: which frames, of which run and build, and the state hashes that chain the
// segments; run_summary.json: the summary of the run from frame 0 to the segment's end).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gamecam/game/script.h>

#include "play_options.h"
#include "segment.h"

namespace gamecam::game {

class DemoGame;

/// segment.json, in the segment's folder.
constexpr const char* kSegmentRecordFile = "segment.json";
/// run_summary.json: summary.json of the frames 0 .. the segment's end, as an unsplit run
/// writes it; the last segment's is the whole run's.
constexpr const char* kRunSummaryFile = "run_summary.json";

/// One segment's record.
struct SegmentRecord {
  std::string folder;  ///< where it was read from (readSegmentRecord)
  Segment segment;
  FrameRange frames;                     ///< the frames it drew and recorded
  std::int64_t totalFrames = 0;          ///< frames of the whole run
  std::string script;                    ///< the script's path as given
  std::string scriptHash;                ///< FNV-1a of the script file's bytes, hex
  std::string level;                     ///< the script's level path
  std::string avoidance;                 ///< the strategy at the start (script or --avoidance)
  int width = 0;                         ///< pixels
  int height = 0;                        ///< pixels
  double frameRate = 0.0;                ///< Hz
  bool overlay = false;                  ///< --overlay
  bool render = true;                    ///< false: --no-render
  std::string commit;                    ///< buildCommit() of the program that played it
  std::uint64_t prefixStateHash = 0;     ///< state hash of frames 0 .. frames.first
  std::uint64_t runStateHash = 0;        ///< state hash of frames 0 .. frames.end
  std::string video;                     ///< relative to the folder; empty: none
  std::string framesDir;                 ///< --frames, relative to the folder; empty: none
  std::vector<std::string> screenshots;  ///< PNG files, relative to the folder
  double wallTime = 0.0;                 ///< s the segment took
  bool complete = true;                  ///< false: interrupted
};

/// FNV-1a of a file's bytes as 16 hex digits. Throws std::runtime_error when unreadable.
std::string fileHash(const std::string& path);

/// The record as segment.json text.
std::string segmentRecordJson(const SegmentRecord& record);

/// Reads `folder`/segment.json. Throws std::invalid_argument naming the file and the fix when it
/// is missing or malformed.
SegmentRecord readSegmentRecord(const std::string& folder);

/// The folder `gamecam play SCRIPT --segment K/N` writes into by default:
/// out/<script file name without .yaml>/segment_K_of_N.
std::string defaultSegmentOutDir(const std::string& scriptPath, const Segment& segment);

/// Throws std::invalid_argument (with the fix) when `options` (outDir set) cannot play as a
/// segment of `script`: fewer frames than segments, --pixel-check, or a --video / --frames
/// outside the segment's folder (the join finds them only there).
void checkSegmentOptions(const PlayOptions& options, const Script& script);

/// After a segment run (result filled by writeRunRecord): writes segment.json and
/// run_summary.json into result.outDir.
void writeSegmentRecord(const DemoGame& game, const PlayOptions& options, const Script& script,
                        const PlayResult& result, double wallTime);

}  // namespace gamecam::game
