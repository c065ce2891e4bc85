// segment.json and run_summary.json: writing them after a segment, reading them for the join.
#include "segment_record.h"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include <gamecam/render/atomic_file.h>

#include "build_commit.h"
#include "demo_game.h"
#include "telemetry.h"

namespace gamecam::game {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string hex(std::uint64_t v) {
  char b[20];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::uint64_t unhex(const std::string& s) {
  if (s.size() != 16 || s.find_first_not_of("0123456789abcdef") != std::string::npos) {
    throw std::invalid_argument("'" + s + "' is not a 16-digit hex hash");
  }
  return std::stoull(s, nullptr, 16);
}

// `path` relative to `folder` (both as given, made absolute).
std::string relativeTo(const std::string& path, const std::string& folder) {
  if (path.empty()) return "";
  return fs::absolute(path)
      .lexically_normal()
      .lexically_relative(fs::absolute(folder).lexically_normal())
      .string();
}

}  // namespace

std::string fileHash(const std::string& path) {
  std::uint64_t h = kStateHashStart;
  for (std::uint8_t c : render::readWholeFile(path)) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return hex(h);
}

std::string segmentRecordJson(const SegmentRecord& r) {
  Json j;
  j["format"] = "gamecam segment 1";
  j["segment"] = r.segment.index;
  j["segments"] = r.segment.count;
  j["first_frame"] = r.frames.first;
  j["end_frame"] = r.frames.end;
  j["frames_total"] = r.totalFrames;
  j["complete"] = r.complete;
  j["script"] = r.script;
  j["script_hash"] = r.scriptHash;
  j["level"] = r.level;
  j["avoidance"] = r.avoidance;
  j["size"] = {r.width, r.height};
  j["frame_rate"] = r.frameRate;
  j["overlay"] = r.overlay;
  j["render"] = r.render;
  j["commit"] = r.commit;
  j["prefix_state_hash"] = hex(r.prefixStateHash);
  j["run_state_hash"] = hex(r.runStateHash);
  j["video"] = r.video.empty() ? Json() : Json(r.video);
  j["frames"] = r.framesDir.empty() ? Json() : Json(r.framesDir);
  j["screenshots"] = r.screenshots;
  j["wall_time_s"] = r.wallTime;
  return j.dump(2) + "\n";
}

SegmentRecord readSegmentRecord(const std::string& folder) {
  const std::string path = (fs::path(folder) / kSegmentRecordFile).string();
  if (!fs::is_directory(folder)) {
    throw std::invalid_argument("segment '" + folder + "': no such folder");
  }
  if (!fs::exists(path)) {
    throw std::invalid_argument("segment '" + folder + "': it has no " + kSegmentRecordFile +
                                "; give the --out folders of `gamecam play --segment K/N` runs");
  }
  SegmentRecord r;
  r.folder = folder;
  try {
    const std::vector<std::uint8_t> bytes = render::readWholeFile(path);
    const Json j = Json::parse(bytes.begin(), bytes.end());
    if (j.at("format").get<std::string>() != "gamecam segment 1") {
      throw std::invalid_argument("unknown format '" + j.at("format").get<std::string>() + "'");
    }
    r.segment.index = j.at("segment").get<int>();
    r.segment.count = j.at("segments").get<int>();
    r.frames.first = j.at("first_frame").get<std::int64_t>();
    r.frames.end = j.at("end_frame").get<std::int64_t>();
    r.totalFrames = j.at("frames_total").get<std::int64_t>();
    r.complete = j.at("complete").get<bool>();
    r.script = j.at("script").get<std::string>();
    r.scriptHash = j.at("script_hash").get<std::string>();
    r.level = j.at("level").get<std::string>();
    r.avoidance = j.at("avoidance").get<std::string>();
    r.width = j.at("size").at(0).get<int>();
    r.height = j.at("size").at(1).get<int>();
    r.frameRate = j.at("frame_rate").get<double>();
    r.overlay = j.at("overlay").get<bool>();
    r.render = j.at("render").get<bool>();
    r.commit = j.at("commit").get<std::string>();
    r.prefixStateHash = unhex(j.at("prefix_state_hash").get<std::string>());
    r.runStateHash = unhex(j.at("run_state_hash").get<std::string>());
    if (!j.at("video").is_null()) r.video = j.at("video").get<std::string>();
    if (!j.at("frames").is_null()) r.framesDir = j.at("frames").get<std::string>();
    r.screenshots = j.at("screenshots").get<std::vector<std::string>>();
    r.wallTime = j.at("wall_time_s").get<double>();
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": " + e.what() +
                                "; play the segment again (gamecam play --segment K/N)");
  }
  if (r.segment.count < 1 || r.segment.index < 1 || r.segment.index > r.segment.count ||
      r.frames.first < 0 || r.frames.end <= r.frames.first || r.frames.end > r.totalFrames) {
    throw std::invalid_argument(path + ": inconsistent segment " + segmentName(r.segment) +
                                " (frames " + std::to_string(r.frames.first) + ".." +
                                std::to_string(r.frames.end) + " of " +
                                std::to_string(r.totalFrames) + "); play the segment again");
  }
  return r;
}

std::string defaultSegmentOutDir(const std::string& scriptPath, const Segment& segment) {
  return (fs::path("out") / fs::path(scriptPath).stem() /
          ("segment_" + std::to_string(segment.index) + "_of_" + std::to_string(segment.count)))
      .string();
}

void checkSegmentOptions(const PlayOptions& options, const Script& script) {
  const std::string head = "--segment " + segmentName(*options.segment) + ": ";
  segmentFrames(*options.segment, script.frameCount(), keyframeInterval(script.frameRate));
  if (options.pixelCheck) {
    throw std::invalid_argument(head +
                                "--pixel-check needs every frame drawn; run it without "
                                "--segment");
  }
  auto inside = [&](const std::string& path, const char* option) {
    const std::string rel = relativeTo(path, options.outDir);
    if (rel.empty() || rel == "." || rel.rfind("..", 0) == 0) {
      throw std::invalid_argument(
          head + option + " " + path + " is outside the segment's folder " + options.outDir +
          "; gamecam join reads it from there, so give e.g. " + option + " " +
          (fs::path(options.outDir) / (std::string(option) == "--video" ? "video.mp4" : "frames"))
              .string());
    }
  };
  if (!options.video.empty()) inside(options.video, "--video");
  if (!options.framesDir.empty()) inside(options.framesDir, "--frames");
}

void writeSegmentRecord(const DemoGame& game, const PlayOptions& options, const Script& script,
                        const PlayResult& result, double wallTime) {
  const std::vector<TelemetryRow>& rows = game.telemetry();  // from frame 0
  SegmentRecord r;
  r.segment = *options.segment;
  r.frames.first = game.firstFrame();
  r.frames.end = game.endFrame();
  r.totalFrames = script.frameCount();
  r.complete = result.interruptedBy == 0 && std::int64_t(rows.size()) == r.frames.end;
  r.script = options.script;
  r.scriptHash = fileHash(options.script);
  r.level = script.level;
  r.avoidance = options.avoidance.value_or(script.camera.avoidance.value_or("smart"));
  const Eigen::Vector2i size = options.size.value_or(script.resolution);
  r.width = size.x();
  r.height = size.y();
  r.frameRate = script.frameRate;
  r.overlay = options.overlay;
  r.render = options.render;
  r.commit = buildCommit();
  std::uint64_t hash = kStateHashStart;  // chained over the rows from frame 0
  r.prefixStateHash = hash;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (std::int64_t(i) == r.frames.first) r.prefixStateHash = hash;
    hash = stateHashStep(hash, telemetryLine(rows[i]));
  }
  r.runStateHash = hash;
  r.video = relativeTo(result.videoPath, result.outDir);
  if (!options.framesDir.empty() && options.render) {
    r.framesDir = relativeTo(options.framesDir, result.outDir);
  }
  for (const std::string& shot : result.screenshots) {
    r.screenshots.push_back(relativeTo(shot, result.outDir));
  }
  r.wallTime = wallTime;

  Summary run = summarize(rows, 1.0 / script.frameRate);
  run.wallTime = wallTime;
  render::writeFileAtomically(
      (fs::path(result.outDir) / kRunSummaryFile).string(),
      render::jsonText(summaryJson(run, runRecordFields(game, options.script, script, result))));
  render::writeFileAtomically((fs::path(result.outDir) / kSegmentRecordFile).string(),
                              segmentRecordJson(r));
}

}  // namespace gamecam::game
