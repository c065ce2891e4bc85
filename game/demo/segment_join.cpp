// Joining segments: checks, then the video (ffmpeg concat, stream copy), telemetry, pictures and
// the summary.
#include "segment_join.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <spawn.h>
#include <stdexcept>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/json_file.h>

#include "cli_parse.h"
#include "segment_record.h"
#include "telemetry.h"

extern char** environ;

namespace gamecam::game {

namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& folder) { return "'" + folder + "'"; }

std::string sizeText(const SegmentRecord& r) {
  return std::to_string(r.width) + "x" + std::to_string(r.height);
}

// Throws unless `r` belongs to the run `first` belongs to.
void checkSameRun(const SegmentRecord& r, const SegmentRecord& first) {
  auto differ = [&](const std::string& what, const std::string& mine, const std::string& theirs,
                    const std::string& fix) {
    throw std::invalid_argument("segment " + quoted(r.folder) + " does not match segment " +
                                quoted(first.folder) + ": " + what + " " + mine + " against " +
                                theirs + "; " + fix);
  };
  const std::string replay = "play the segments again with the same options and build";
  if (r.scriptHash != first.scriptHash || r.totalFrames != first.totalFrames) {
    differ("another script:", r.script, first.script, replay);
  }
  if (r.segment.count != first.segment.count) {
    differ("segment count", segmentName(r.segment), segmentName(first.segment),
           "join the segments of one split");
  }
  if (r.width != first.width || r.height != first.height) {
    differ("size", sizeText(r), sizeText(first), replay);
  }
  if (r.frameRate != first.frameRate) {
    differ("frame rate", std::to_string(r.frameRate), std::to_string(first.frameRate), replay);
  }
  if (r.overlay != first.overlay || r.render != first.render) {
    differ("--overlay / --no-render", r.overlay ? "overlay" : "no overlay",
           first.overlay ? "overlay" : "no overlay", replay);
  }
  if (r.avoidance != first.avoidance) differ("avoidance", r.avoidance, first.avoidance, replay);
  if (r.commit != first.commit) {
    differ("build commit", r.commit, first.commit, "play every segment with one build");
  }
  if (r.video.empty() != first.video.empty() ||
      fs::path(r.video).filename() != fs::path(first.video).filename()) {
    differ("video", r.video.empty() ? "none" : r.video, first.video.empty() ? "none" : first.video,
           "give every segment the same --video name");
  }
  if (r.framesDir.empty() != first.framesDir.empty()) {
    differ("--frames", r.framesDir.empty() ? "none" : r.framesDir,
           first.framesDir.empty() ? "none" : first.framesDir,
           "give every segment --frames or none");
  }
}

// The records, checked and in segment order.
std::vector<SegmentRecord> readSegments(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("no segment folders given");
  std::vector<SegmentRecord> records;
  for (const std::string& d : dirs) {
    records.push_back(readSegmentRecord(d));
    const SegmentRecord& r = records.back();
    if (!r.complete) {
      throw std::invalid_argument("segment " + quoted(d) + " (" + segmentName(r.segment) +
                                  ") was interrupted before its end; play it again with "
                                  "--segment " +
                                  segmentName(r.segment));
    }
    checkSameRun(r, records.front());
  }
  std::map<int, const SegmentRecord*> byIndex;
  for (const SegmentRecord& r : records) {
    const auto [it, fresh] = byIndex.emplace(r.segment.index, &r);
    if (!fresh) {
      throw std::invalid_argument("segments " + quoted(it->second->folder) + " and " +
                                  quoted(r.folder) + " overlap: both are segment " +
                                  segmentName(r.segment) + "; give each segment once");
    }
  }
  const int n = records.front().segment.count;
  for (int k = 1; k <= n; ++k) {
    if (byIndex.count(k) == 0) {
      std::string given;
      for (const auto& [i, r] : byIndex) given += (given.empty() ? "" : ", ") + quoted(r->folder);
      throw std::invalid_argument("segment " + std::to_string(k) + "/" + std::to_string(n) +
                                  " is missing (given: " + given + "); play it with --segment " +
                                  std::to_string(k) + "/" + std::to_string(n) + " and join again");
    }
  }
  std::sort(records.begin(), records.end(), [](const SegmentRecord& a, const SegmentRecord& b) {
    return a.segment.index < b.segment.index;
  });
  return records;
}

// The lines of a telemetry.csv: its header, then its rows (comments left out).
std::vector<std::string> csvLines(const std::string& path) {
  const std::vector<std::uint8_t> bytes = render::readWholeFile(path);
  std::vector<std::string> lines;
  std::string line;
  for (std::uint8_t c : bytes) {
    if (c != '\n') {
      line += char(c);
      continue;
    }
    if (line.empty() || line[0] != '#') lines.push_back(line);
    line.clear();
  }
  return lines;
}

// One telemetry for the whole run, checked against every segment's state hashes; returns the
// CSV text and sets `hash` to the whole run's state hash.
std::string joinTelemetry(const std::vector<SegmentRecord>& segments, std::uint64_t& hash) {
  std::string header, csv;
  hash = kStateHashStart;
  const SegmentRecord* previous = nullptr;
  for (const SegmentRecord& s : segments) {
    const std::string path = (fs::path(s.folder) / "telemetry.csv").string();
    std::vector<std::string> lines = csvLines(path);
    if (lines.empty()) throw std::invalid_argument(path + ": empty; play the segment again");
    if (header.empty()) header = lines.front();
    if (lines.front() != header) {
      throw std::invalid_argument(path + ": its columns differ from segment " +
                                  quoted(segments.front().folder) + "'s; play it again");
    }
    if (std::int64_t(lines.size() - 1) != s.frames.end - s.frames.first) {
      throw std::invalid_argument(path + ": " + std::to_string(lines.size() - 1) +
                                  " rows, segment.json says frames " +
                                  std::to_string(s.frames.first) + ".." +
                                  std::to_string(s.frames.end) + "; play the segment again");
    }
    if (s.prefixStateHash != hash || (previous && previous->frames.end != s.frames.first)) {
      throw std::invalid_argument(
          "segment " + quoted(s.folder) + " (" + segmentName(s.segment) +
          ") does not continue segment " + quoted(previous ? previous->folder : "-") +
          ": the state it started from differs (another script, level, option or build); play "
          "the segments again with the same ones");
    }
    for (std::size_t i = 1; i < lines.size(); ++i) {
      hash = stateHashStep(hash, lines[i]);
      csv += lines[i] + "\n";
    }
    if (hash != s.runStateHash) {
      throw std::invalid_argument(path + ": its rows do not hash to the state hash in its " +
                                  kSegmentRecordFile + " (edited or truncated?); play it again");
    }
    previous = &s;
  }
  return header + "\n" + csv;
}

// The last segment's run summary with the joined wall time (the segments' sum) and the count.
std::string joinSummary(const std::vector<SegmentRecord>& segments, std::uint64_t hash) {
  const SegmentRecord& last = segments.back();
  const std::string path = (fs::path(last.folder) / kRunSummaryFile).string();
  const render::Json run = render::readJsonFile(path);
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  const render::Json& stateHash = render::memberOf(run, "state_hash");
  if (!stateHash.is_string() || stateHash.get<std::string>() != hex ||
      render::memberOf(run, "wall_time_s").is_null()) {
    throw std::invalid_argument(path + ": not the whole run's summary (its state hash is not " +
                                std::string(hex) + "); play the last segment again");
  }
  double sum = 0.0;
  for (const SegmentRecord& s : segments) sum += s.wallTime;
  render::Json joined = render::Json::object();
  for (const auto& [key, value] : run.items()) {
    if (key == "state_hash") joined["segments"] = segments.size();
    joined[key] = key == "wall_time_s" ? render::fixedDecimals(sum, 4) : value;
  }
  return render::jsonText(joined);
}

// Runs ffmpeg with `args`; throws std::runtime_error with its stderr when it fails.
void runFfmpeg(const std::string& ffmpeg, std::vector<std::string> args, const std::string& out) {
  args.insert(args.begin(), ffmpeg);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int err = ::memfd_create("gamecam-join-stderr", MFD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  if (err >= 0) posix_spawn_file_actions_adddup2(&actions, err, 2);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    if (err >= 0) ::close(err);
    throw std::runtime_error("cannot write video '" + out + "': cannot start '" + ffmpeg + "' (" +
                             std::strerror(rc) + ")" +
                             (rc == ENOENT ? "; install the Debian package 'ffmpeg'" : ""));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string text;
  if (err >= 0) {
    char buffer[4096];
    ::lseek(err, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(err, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
    ::close(err);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("cannot write video '" + out + "': ffmpeg's concat failed:\n" +
                             text.substr(0, 2000));
  }
}

// The segments' videos one after the other, stream copied, into `out`.
void concatVideos(const std::vector<SegmentRecord>& segments, const std::string& out,
                  const std::string& ffmpeg) {
  std::string list = "ffconcat version 1.0\n";
  for (const SegmentRecord& s : segments) {
    const std::string video = fs::absolute(fs::path(s.folder) / s.video).string();
    if (!fs::exists(video)) {
      throw std::invalid_argument("segment " + quoted(s.folder) + ": its video " + video +
                                  " is missing; play the segment again");
    }
    std::string escaped;
    for (char c : video) escaped += c == '\'' ? std::string("'\\''") : std::string(1, c);
    list += "file '" + escaped + "'\n";
  }
  const std::string listPath = render::temporarySiblingPath(out + ".concat.txt");
  const std::string temp = render::temporarySiblingPath(out);
  render::writeFileAtomically(listPath, list);
  try {
    runFfmpeg(ffmpeg,
              {"-hide_banner", "-nostdin", "-loglevel", "error", "-f", "concat", "-safe", "0", "-i",
               listPath, "-c", "copy", "-movflags", "+faststart", "-y", temp},
              out);
  } catch (...) {
    ::unlink(listPath.c_str());
    ::unlink(temp.c_str());
    throw;
  }
  ::unlink(listPath.c_str());
  if (::rename(temp.c_str(), out.c_str()) != 0) {
    const int e = errno;
    ::unlink(temp.c_str());
    throw std::runtime_error("cannot write video '" + out + "': " + std::strerror(e));
  }
}

// A file copied into place atomically (a hard link where the file system allows).
void copyInto(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) render::writeFileAtomically(to.string(), render::readWholeFile(from.string()));
}

}  // namespace

JoinResult joinSegments(const std::string& outDir, const std::vector<std::string>& dirs,
                        const std::string& ffmpeg) {
  const std::vector<SegmentRecord> segments = readSegments(dirs);
  for (const SegmentRecord& s : segments) {
    if (fs::absolute(s.folder).lexically_normal() == fs::absolute(outDir).lexically_normal()) {
      throw std::invalid_argument("the output folder " + quoted(outDir) + " is segment " +
                                  segmentName(s.segment) + "'s folder; join into another one");
    }
  }
  std::uint64_t hash = 0;
  const std::string csv = joinTelemetry(segments, hash);
  const std::string summary = joinSummary(segments, hash);

  JoinResult result;
  result.outDir = outDir;
  result.segments = static_cast<int>(segments.size());
  result.frames = segments.back().totalFrames;
  char hex[20];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  result.stateHash = hex;
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec) {
    throw std::runtime_error("cannot create the output folder '" + outDir + "': " + ec.message());
  }
  const SegmentRecord& first = segments.front();
  if (!first.video.empty()) {
    result.videoPath = (fs::path(outDir) / fs::path(first.video).filename()).string();
    concatVideos(segments, result.videoPath, ffmpeg);
  }
  if (!first.framesDir.empty()) {
    result.framesDir = (fs::path(outDir) / fs::path(first.framesDir).filename()).string();
    fs::create_directories(result.framesDir, ec);
    for (const SegmentRecord& s : segments) {
      for (std::int64_t f = s.frames.first; f < s.frames.end; ++f) {
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%05lld.png", static_cast<long long>(f));
        const fs::path from = fs::path(s.folder) / s.framesDir / name;
        if (!fs::exists(from)) {
          throw std::invalid_argument("segment " + quoted(s.folder) + ": " + from.string() +
                                      " is missing; play the segment again");
        }
        copyInto(from, fs::path(result.framesDir) / name);
      }
    }
  }
  for (const SegmentRecord& s : segments) {
    for (const std::string& shot : s.screenshots) {
      const fs::path to = fs::path(outDir) / fs::path(shot).filename();
      copyInto(fs::path(s.folder) / shot, to);
      result.screenshots.push_back(to.string());
    }
  }
  result.telemetryPath = (fs::path(outDir) / "telemetry.csv").string();
  render::writeFileAtomically(result.telemetryPath, csv);
  result.summaryPath = (fs::path(outDir) / "summary.json").string();
  render::writeFileAtomically(result.summaryPath, summary);
  return result;
}

int joinMain(int argc, char** argv) {
  CLI::App app{
      "gamecam join OUT SEGMENT_DIR...: puts the segments of one playthrough (the --out folders "
      "of `gamecam play SCRIPT --segment K/N`) back together in OUT: the video concatenated "
      "without re-encoding, telemetry.csv, summary.json (the whole run's), --frames PNGs and "
      "screenshots. Exit codes: 0 joined, 2 a segment missing, overlapping or of another run.",
      "gamecam join"};
  std::string out;
  std::vector<std::string> dirs;
  app.add_option("out", out, "Folder for the joined results")->required();
  app.add_option("segments", dirs, "The segments' folders, in any order")->required();
  GAMECAM_PARSE_OR_RETURN(app, argc, argv);
  try {
    const JoinResult r = joinSegments(out, dirs);
    std::printf("joined %d segments, %lld frames, state hash %s\nwrote %s\n      %s\n", r.segments,
                static_cast<long long>(r.frames), r.stateHash.c_str(), r.telemetryPath.c_str(),
                r.summaryPath.c_str());
    if (!r.videoPath.empty()) std::printf("      %s\n", r.videoPath.c_str());
    if (!r.framesDir.empty()) std::printf("      %s/frame_*.png\n", r.framesDir.c_str());
    for (const auto& p : r.screenshots) std::printf("      %s\n", p.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gamecam join: %s\n", e.what());
    return 2;
  }
}

}  // namespace gamecam::game
