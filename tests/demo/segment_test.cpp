// --segment K/N and `gamecam join`, through the real gamecam binary (real Mesa, ffmpeg and GNU
// parallel): a short script played whole and as 3 segments in parallel, joined: the same
// telemetry, summary and state hash, bit-identical --frames PNGs and screenshots, a video of
// the whole run's frame count with continuous timestamps within PSNR >= 45 dB of the unsplit one;
// bad --segment values and missing, overlapping or mismatched segments exit 2 naming them.
#include "segment.h"

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "demo_test_support.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using test::run;
using test::runGamecam;
using test::slurp;
using test::tempDir;

const std::string kExe = GAMECAM_EXE;

// A 3 s script on the tour level (181 frames: 0 to 3 s): walking, a mode change and back, three
// screenshots, one in each third.
fs::path writeShortScript(const fs::path& dir, const std::string& extra = "") {
  const fs::path path = dir / "short.yaml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f,
               "level: %s/assets/levels/tour.obj\nlevel_up_axis: y\nlevel_scale: 1.0\n"
               "frame_rate: 60\nduration: 3.0\nresolution: [320, 180]\n"
               "player: {position: [-23, 0, -22], yaw: 0}\n"
               "camera: {mode: third_person, tpc_angle: 30, tpc_distance: 8, avoidance: smart}\n"
               "timeline:\n"
               "  - {at: 0.2, screenshot: early}\n"
               "  - {at: 0.3, left_stick: [0, 1]}\n"
               "  - {at: 1.5, mode: isometric}\n"
               "  - {at: 1.7, screenshot: middle}\n"
               "  - {at: 2.2, mode: third_person}\n"
               "  - {at: 2.9, screenshot: late}\n%s",
               GAMECAM_SOURCE_DIR, extra.c_str());
  std::fclose(f);
  return path;
}

// summary.json without the lines that differ between runs of the same frames.
std::string withoutWallTime(const std::string& summary) {
  std::string out;
  std::size_t start = 0;
  while (start < summary.size()) {
    std::size_t end = summary.find('\n', start);
    if (end == std::string::npos) end = summary.size();
    const std::string line = summary.substr(start, end - start);
    if (line.find("\"wall_time_s\"") == std::string::npos &&
        line.find("\"segments\"") == std::string::npos) {
      out += line + "\n";
    }
    start = end + 1;
  }
  return out;
}

TEST(Segment, ParsesKOfN) {
  const Segment s = parseSegment("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(segmentName(parseSegment("1/1")), "1/1");
  for (const char* bad :
       {"", "2", "0/4", "5/4", "a/b", "2/", "/4", "-1/4", "2/4/1", "1/0", "1/10001", " 1/2"}) {
    EXPECT_THROW(parseSegment(bad), std::invalid_argument) << bad;
  }
  try {
    parseSegment("5/4");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--segment 5/4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("e.g. --segment 2/4"), std::string::npos) << e.what();
  }
}

TEST(Segment, AutoReadsCiKubernetesAndSlurmEnvironments) {
  auto from = [](std::map<std::string, std::string> vars) {
    return segmentFromEnvironment([vars](const char* name) -> const char* {
      const auto it = vars.find(name);
      return it == vars.end() ? nullptr : it->second.c_str();
    });
  };
  EXPECT_EQ(segmentName(from({{"GAMECAM_SEGMENT", "3/8"}})), "3/8");
  EXPECT_EQ(segmentName(from({{"JOB_COMPLETION_INDEX", "0"}, {"GAMECAM_SEGMENTS", "4"}})), "1/4");
  EXPECT_EQ(segmentName(from({{"JOB_COMPLETION_INDEX", "3"}, {"GAMECAM_SEGMENTS", "4"}})), "4/4");
  EXPECT_EQ(segmentName(from({{"SLURM_ARRAY_TASK_ID", "5"},
                              {"SLURM_ARRAY_TASK_MIN", "5"},
                              {"SLURM_ARRAY_TASK_COUNT", "3"}})),
            "1/3");
  EXPECT_EQ(segmentName(from({{"SLURM_ARRAY_TASK_ID", "2"},
                              {"SLURM_ARRAY_TASK_MIN", "0"},
                              {"SLURM_ARRAY_TASK_COUNT", "4"},
                              {"SLURM_ARRAY_TASK_STEP", "1"}})),
            "3/4");
  // GAMECAM_SEGMENT wins over an engine's variables
  EXPECT_EQ(segmentName(from({{"GAMECAM_SEGMENT", "1/2"}, {"JOB_COMPLETION_INDEX", "3"}})), "1/2");
  const std::vector<std::map<std::string, std::string>> bad = {
      {},
      {{"GAMECAM_SEGMENT", "9/8"}},
      {{"JOB_COMPLETION_INDEX", "1"}},
      {{"JOB_COMPLETION_INDEX", "4"}, {"GAMECAM_SEGMENTS", "4"}},
      {{"SLURM_ARRAY_TASK_ID", "1"}},
      {{"SLURM_ARRAY_TASK_ID", "9"},
       {"SLURM_ARRAY_TASK_MIN", "1"},
       {"SLURM_ARRAY_TASK_COUNT", "4"}},
      {{"SLURM_ARRAY_TASK_ID", "3"},
       {"SLURM_ARRAY_TASK_MIN", "1"},
       {"SLURM_ARRAY_TASK_COUNT", "2"},
       {"SLURM_ARRAY_TASK_STEP", "2"}},
  };
  for (const auto& vars : bad) {
    try {
      from(vars);
      ADD_FAILURE() << "accepted an environment of " << vars.size() << " variables";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--segment auto: ", 0), 0u) << e.what();
    }
  }
}

TEST(Segment, FrameRangesCoverEveryFrameOnce) {
  for (std::int64_t total : {1, 7, 180, 4320, 4321}) {
    for (int n : {1, 2, 3, 7}) {
      if (n > total) {
        EXPECT_THROW(segmentFrames({1, n}, total), std::invalid_argument);
        continue;
      }
      std::int64_t next = 0;
      for (int k = 1; k <= n; ++k) {
        const FrameRange r = segmentFrames({k, n}, total);
        EXPECT_EQ(r.first, next);
        EXPECT_GT(r.end, r.first);
        EXPECT_LE(r.end - r.first, total / n + 1);
        next = r.end;
      }
      EXPECT_EQ(next, total);
    }
  }
}

TEST(Segment, CutsOnKeyFramesOfOneSecond) {
  EXPECT_EQ(keyframeInterval(60.0), 60);
  EXPECT_EQ(keyframeInterval(29.97), 30);
  // the tour: 4321 frames at 60 Hz in 2 and 3 segments
  EXPECT_EQ(segmentFrames({1, 2}, 4321, 60).end, 2160);
  EXPECT_EQ(segmentFrames({2, 2}, 4321, 60).first, 2160);
  EXPECT_EQ(segmentFrames({2, 2}, 4321, 60).end, 4321);
  EXPECT_EQ(segmentFrames({2, 3}, 4321, 60).first, 1440);
  EXPECT_EQ(segmentFrames({3, 3}, 4321, 60).first, 2880);
  for (int n : {1, 2, 5, 13, 72}) {
    std::int64_t next = 0;
    for (int k = 1; k <= n; ++k) {
      const FrameRange r = segmentFrames({k, n}, 4321, 60);
      EXPECT_EQ(r.first, next);
      EXPECT_EQ(r.first % 60, 0);
      EXPECT_GT(r.end, r.first);
      next = r.end;
    }
    EXPECT_EQ(next, 4321);
  }
  EXPECT_THROW(segmentFrames({1, 73}, 4321, 60), std::invalid_argument);
  EXPECT_THROW(segmentFrames({1, 4}, 181, 60), std::invalid_argument);
}

TEST(SegmentCli, BadSegmentValuesExit2WithTheFix) {
  const fs::path dir = tempDir("segment_cli");
  const fs::path script = writeShortScript(dir);
  const std::string s = script.string() + " --out " + (dir / "o").string();
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"--segment 0/2", "--segment 0/2: K (from 1 to N)"},
      {"--segment 3/2", "e.g. --segment 2/4"},
      {"--segment two", "expected K/N"},
      {"--segment 4/4", "the script's 181 frames make at most 3 segments"},
      {"--segment 1/2 --compare none,smart", "--segment does not combine with --compare"},
      {"--segment 1/2 --pixel-check", "--pixel-check needs every frame drawn"},
      {"--segment 1/2 --video " + (dir / "elsewhere.mp4").string(),
       "is outside the segment's folder"},
  };
  for (const Case& c : cases) {
    std::string out;
    EXPECT_EQ(runGamecam("play " + s + " " + c.args, &out), 2) << c.args << "\n" << out;
    EXPECT_NE(out.find(c.says), std::string::npos) << c.args << "\n" << out;
  }
  std::string out;
  EXPECT_EQ(run("env -u GAMECAM_SEGMENT -u JOB_COMPLETION_INDEX -u SLURM_ARRAY_TASK_ID " + kExe +
                    " play " + s + " --segment auto",
                &out),
            2);
  EXPECT_NE(out.find("--segment auto: no segment in the environment"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "o" / "telemetry.csv"));
}

// Frames ffprobe decodes, and the last frame's presentation time (s).
std::pair<int, double> probe(const fs::path& video) {
  std::string out;
  run("ffprobe -v error -select_streams v:0 -show_entries frame=pts_time -of csv=p=0 '" +
          video.string() + "'",
      &out);
  int frames = 0;
  double last = -1.0;
  std::size_t start = 0;
  while (start < out.size()) {
    const std::size_t end = out.find('\n', start);
    const std::string line = out.substr(start, end - start);
    if (!line.empty()) {
      const double t = std::atof(line.c_str());
      EXPECT_GT(t, last) << "timestamps go back at frame " << frames;
      last = t;
      ++frames;
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return {frames, last};
}

double psnr(const fs::path& a, const fs::path& b) {
  std::string out;
  run("ffmpeg -hide_banner -nostdin -i '" + a.string() + "' -i '" + b.string() +
          "' -lavfi psnr -f null -",
      &out);
  const std::size_t at = out.find("average:");
  return at == std::string::npos ? -1.0 : std::atof(out.c_str() + at + 8);
}

class SegmentJoin : public ::testing::Test {
 protected:
  // The unsplit run and the 3 segments (GNU parallel, as the README shows), once for the suite.
  static void SetUpTestSuite() {
    // one folder per process: CTest runs each test of the suite in its own, in parallel
    dir_ = new fs::path(tempDir("segment_join_" + std::to_string(getpid())));
    const fs::path& d = *dir_;
    script_ = new fs::path(writeShortScript(d));
    const std::string common =
        " --overlay --shots-at 0.95 -q";  // 0.95 s: frame 57, in segment 1, near its end
    std::string out;
    wholeRc_ = runGamecam(
        "play " + script_->string() + common + " --out " + (d / "whole").string() + " --video " +
            (d / "whole" / "v.mp4").string() + " --frames " + (d / "whole" / "frames").string(),
        &out);
    wholeLog_ = new std::string(out);
    if (run("command -v parallel", nullptr) != 0) return;
    parallelRc_ = run("parallel --halt now,fail=1 -j3 " + kExe + " play " + script_->string() +
                          common + " --segment {}/3 --out " + (d / "seg{}").string() + " --video " +
                          (d / "seg{}" / "v.mp4").string() + " --frames " +
                          (d / "seg{}" / "frames").string() + " ::: 1 2 3",
                      &out);
    parallelLog_ = new std::string(out);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete dir_;
    delete script_;
    delete wholeLog_;
    delete parallelLog_;
  }
  void SetUp() override {
    ASSERT_EQ(wholeRc_, 0) << *wholeLog_;
    if (!parallelLog_) GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps test)";
    ASSERT_EQ(parallelRc_, 0) << *parallelLog_;
  }
  static fs::path seg(int k) { return *dir_ / ("seg" + std::to_string(k)); }
  static std::string segs(const std::vector<int>& ks) {
    std::string s;
    for (int k : ks) s += " " + seg(k).string();
    return s;
  }

  static fs::path* dir_;
  static fs::path* script_;
  static int wholeRc_, parallelRc_;
  static std::string* wholeLog_;
  static std::string* parallelLog_;
};
fs::path* SegmentJoin::dir_ = nullptr;
fs::path* SegmentJoin::script_ = nullptr;
int SegmentJoin::wholeRc_ = -1;
int SegmentJoin::parallelRc_ = -1;
std::string* SegmentJoin::wholeLog_ = nullptr;
std::string* SegmentJoin::parallelLog_ = nullptr;

TEST_F(SegmentJoin, EqualsTheUnsplitRun) {
  const fs::path whole = *dir_ / "whole";
  const fs::path joined = *dir_ / "joined";
  // each segment recorded only its own frames
  EXPECT_EQ(test::slurp(seg(2) / "telemetry.csv").find("\n59,"), std::string::npos);
  EXPECT_NE(test::slurp(seg(2) / "telemetry.csv").find("\n60,"), std::string::npos);
  EXPECT_TRUE(fs::exists(seg(2) / "middle.png"));
  EXPECT_FALSE(fs::exists(seg(2) / "early.png"));
  EXPECT_TRUE(fs::exists(seg(2) / "frames" / "frame_00060.png"));
  EXPECT_FALSE(fs::exists(seg(2) / "frames" / "frame_00059.png"));

  std::string out;
  ASSERT_EQ(runGamecam("join " + joined.string() + segs({3, 1, 2}), &out), 0) << out;
  EXPECT_NE(out.find("joined 3 segments, 181 frames"), std::string::npos) << out;
  EXPECT_EQ(slurp(joined / "telemetry.csv"), slurp(whole / "telemetry.csv"));
  const std::string summary = slurp(joined / "summary.json");
  EXPECT_EQ(withoutWallTime(summary), withoutWallTime(slurp(whole / "summary.json")));
  EXPECT_NE(summary.find("\"segments\": 3,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"state_hash\""), std::string::npos);
  for (const char* shot : {"early.png", "middle.png", "late.png", "at_0.950.png"}) {
    EXPECT_EQ(slurp(joined / shot), slurp(whole / shot)) << shot;
    EXPECT_FALSE(slurp(joined / shot).empty()) << shot;
  }
  int frames = 0;
  for (const auto& e : fs::directory_iterator(whole / "frames")) {
    const fs::path j = joined / "frames" / e.path().filename();
    ASSERT_TRUE(fs::exists(j)) << j;
    EXPECT_EQ(slurp(j), slurp(e.path())) << e.path().filename();
    ++frames;
  }
  EXPECT_EQ(frames, 181);
  EXPECT_EQ(std::distance(fs::directory_iterator(joined / "frames"), fs::directory_iterator()),
            181);

  const auto [videoFrames, lastTime] = probe(joined / "v.mp4");
  EXPECT_EQ(videoFrames, 181);
  EXPECT_NEAR(lastTime, 180.0 / 60.0, 1e-3);
  EXPECT_EQ(probe(whole / "v.mp4").first, 181);
  const double db = psnr(joined / "v.mp4", whole / "v.mp4");
  EXPECT_GE(db, 45.0) << "PSNR of the joined video against the unsplit one";
  std::printf("joined video against the unsplit one: PSNR %.2f dB\n", db);
  for (const auto& e : fs::recursive_directory_iterator(joined)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST_F(SegmentJoin, MissingOrOverlappingSegmentsExit2NamingThem) {
  const fs::path out = *dir_ / "bad_join";
  std::string log;
  EXPECT_EQ(runGamecam("join " + out.string() + segs({1, 3}), &log), 2);
  EXPECT_NE(log.find("segment 2/3 is missing"), std::string::npos) << log;
  EXPECT_NE(log.find("--segment 2/3"), std::string::npos) << log;

  const fs::path copy = *dir_ / "seg2_copy";
  fs::remove_all(copy);
  fs::copy(seg(2), copy, fs::copy_options::recursive);
  EXPECT_EQ(runGamecam("join " + out.string() + segs({1, 2, 3}) + " " + copy.string(), &log), 2);
  EXPECT_NE(log.find("overlap: both are segment 2/3"), std::string::npos) << log;
  EXPECT_NE(log.find(copy.string()), std::string::npos) << log;

  EXPECT_EQ(runGamecam("join " + out.string() + segs({1, 2}) + " " + dir_->string(), &log), 2);
  EXPECT_NE(log.find("it has no segment.json"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(out / "v.mp4"));
}

TEST_F(SegmentJoin, SegmentsOfAnotherRunExit2NamingThem) {
  const fs::path d = *dir_;
  const fs::path out = d / "bad_join2";
  std::string log;
  // another size
  ASSERT_EQ(
      runGamecam("play " + script_->string() +
                     " --overlay -q --size 160x90 --segment 2/3 "
                     "--out " +
                     (d / "small2").string() + " --video " + (d / "small2" / "v.mp4").string() +
                     " --frames " + (d / "small2" / "frames").string(),
                 &log),
      0)
      << log;
  EXPECT_EQ(runGamecam("join " + out.string() + segs({1, 3}) + " " + (d / "small2").string(), &log),
            2);
  EXPECT_NE(log.find("segment '" + (d / "small2").string() + "' does not match"), std::string::npos)
      << log;
  EXPECT_NE(log.find("size 160x90 against 320x180"), std::string::npos) << log;

  // another script (one more event)
  const fs::path other = d / "other";
  fs::create_directories(other);
  const fs::path otherScript = writeShortScript(other, "  - {at: 2.95, mode: isometric}\n");
  ASSERT_EQ(
      runGamecam("play " + otherScript.string() + " --overlay -q --segment 3/3 --out " +
                     (d / "other3").string() + " --video " + (d / "other3" / "v.mp4").string() +
                     " --frames " + (d / "other3" / "frames").string(),
                 &log),
      0)
      << log;
  EXPECT_EQ(runGamecam("join " + out.string() + segs({1, 2}) + " " + (d / "other3").string(), &log),
            2);
  EXPECT_NE(log.find("another script"), std::string::npos) << log;
  EXPECT_NE(log.find((d / "other3").string()), std::string::npos) << log;

  // another build: the commit in segment.json
  const fs::path edited = d / "seg3_other_build";
  fs::remove_all(edited);
  fs::copy(seg(3), edited, fs::copy_options::recursive);
  std::string record = slurp(edited / "segment.json");
  const std::size_t at = record.find("\"commit\": \"");
  ASSERT_NE(at, std::string::npos);
  record.insert(at + 11, "0000");
  std::FILE* f = std::fopen((edited / "segment.json").c_str(), "w");
  std::fputs(record.c_str(), f);
  std::fclose(f);
  EXPECT_EQ(runGamecam("join " + out.string() + segs({1, 2}) + " " + edited.string(), &log), 2);
  EXPECT_NE(log.find("build commit"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "telemetry.csv"));
}

}  // namespace
}  // namespace gamecam::game
