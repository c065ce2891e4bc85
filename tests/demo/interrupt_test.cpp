// SIGINT / SIGTERM sent to a real `gamecam play` child (tour level, real Mesa and ffmpeg): it
// stops at the next frame, finishes a playable video of the frames played under its final name,
// telemetry and summary cover those frames and say so, no temporary file stays, ffmpeg is reaped
// and the exit code is 128 + the signal; a second signal exits at once (here while ffmpeg hangs),
// still without temporaries.
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/render/json_file.h>

#include "demo_test_support.h"

extern char** environ;

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using test::slurp;
using test::tempDir;

std::string tour() { return std::string(GAMECAM_SOURCE_DIR) + "/scripts/tour.yaml"; }

// `gamecam ARGS` as a child with stdout + stderr into `log`; its pid.
pid_t spawnGamecam(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all{GAMECAM_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, GAMECAM_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Waits (up to 300 s) until `ready` holds or the child has exited; false when it exited.
template <typename Ready>
bool waitUntil(pid_t pid, Ready ready) {
  for (int i = 0; i < 30000; ++i) {
    if (ready()) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// The child's exit code (128 + signal when a signal killed it), waiting up to 300 s.
int exitCode(pid_t pid) {
  int status = 0;
  for (int i = 0; i < 30000; ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

std::size_t countFiles(const fs::path& dir, const std::string& ending) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= ending.size() &&
        name.compare(name.size() - ending.size(), ending.size(), ending) == 0) {
      ++n;
    }
  }
  return n;
}

// Files under `dir` named like a temporary (".NAME.<pid>.<n>.tmp[.ext]").
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

// Processes whose command line mentions `dir` (an ffmpeg writing there), other than ours.
std::vector<std::string> processesUsing(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = slurp(e.path() / "cmdline");
    for (char& c : cmd) c = c == '\0' ? ' ' : c;
    if (cmd.find(dir.string()) != std::string::npos) found.push_back(pid + ": " + cmd);
  }
  return found;
}

// Frames ffprobe decodes from a video; -1 when it cannot read it.
int decodedFrames(const fs::path& video) {
  std::string out;
  const int rc = test::run(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames -of csv=p=0 '" +
          video.string() + "'",
      &out);
  return rc == 0 && !out.empty() ? std::atoi(out.c_str()) : -1;
}

// Data lines of a telemetry.csv (header and the interrupt comment left out).
int telemetryRows(const std::string& csv) {
  int rows = -1;  // the header
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    if (csv[start] != '#') ++rows;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return rows;
}

TEST(Interrupt, SigtermFinishesTheVideoFramesTelemetryAndSummaryOfTheFramesPlayed) {
  const fs::path dir = tempDir("interrupt_term");
  const fs::path frames = dir / "frames";
  const pid_t pid = spawnGamecam(
      {"play", tour(), "--out", dir.string(), "--size", "160x96", "--video",
       (dir / "tour.mp4").string(), "--frames", frames.string(), "--shots-at", "0.1", "-q"},
      dir / "log.txt");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(waitUntil(pid, [&] { return countFiles(frames, ".png") >= 40; }))
      << slurp(dir / "log.txt");
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  EXPECT_EQ(exitCode(pid), 143) << slurp(dir / "log.txt");
  const std::string log = slurp(dir / "log.txt");
  EXPECT_NE(log.find("interrupted by SIGTERM"), std::string::npos) << log;

  EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir).front();
  EXPECT_TRUE(processesUsing(dir).empty()) << processesUsing(dir).front();
  const std::string csv = slurp(dir / "telemetry.csv");
  const int rows = telemetryRows(csv);
  EXPECT_GE(rows, 40);
  EXPECT_LT(rows, 4321);  // stopped well before the tour's end
  EXPECT_NE(
      csv.find("\n# interrupted by SIGTERM: frames " + std::to_string(rows) + " of 4321 played\n"),
      std::string::npos)
      << csv.substr(csv.size() > 300 ? csv.size() - 300 : 0);
  const render::Json summary = render::readJsonFile((dir / "summary.json").string());
  EXPECT_EQ(render::memberOf(summary, "frames"), rows);
  const render::Json expected = {{"signal", "SIGTERM"},
                                 {"frames_played", rows},
                                 {"frames_planned", 4321},
                                 {"video_removed", false}};
  EXPECT_EQ(render::memberOf(summary, "interrupted"), expected) << summary.dump();
  EXPECT_EQ(countFiles(frames, ".png"), std::size_t(rows));
  EXPECT_EQ(decodedFrames(dir / "tour.mp4"), rows);
  EXPECT_TRUE(fs::exists(dir / "at_0.100.png"));
}

TEST(Interrupt, SigintStopsACompareRunWithItsVideoAndEachStrategysRecord) {
  const fs::path dir = tempDir("interrupt_int_compare");
  const pid_t pid =
      spawnGamecam({"play", tour(), "--out", dir.string(), "--size", "192x108", "--compare",
                    "none,smart", "--video", (dir / "cmp.mp4").string(), "-q"},
                   dir / "log.txt");
  ASSERT_GT(pid, 0);
  // frames are flowing once ffmpeg's temporary file has grown
  ASSERT_TRUE(waitUntil(pid, [&] {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.find(".tmp") != std::string::npos && fs::file_size(e.path()) > 20000) return true;
    }
    return false;
  })) << slurp(dir / "log.txt");
  ASSERT_EQ(kill(pid, SIGINT), 0);
  EXPECT_EQ(exitCode(pid), 130) << slurp(dir / "log.txt");
  EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir).front();
  EXPECT_TRUE(processesUsing(dir).empty()) << processesUsing(dir).front();
  const int rows = telemetryRows(slurp(dir / "none" / "telemetry.csv"));
  EXPECT_GT(rows, 0);
  EXPECT_EQ(telemetryRows(slurp(dir / "smart" / "telemetry.csv")), rows);
  for (const char* s : {"none", "smart"}) {
    const render::Json summary = render::readJsonFile((dir / s / "summary.json").string());
    EXPECT_EQ(render::memberOf(render::memberOf(summary, "interrupted"), "signal"), "SIGINT") << s;
  }
  EXPECT_EQ(decodedFrames(dir / "cmp.mp4"), rows);
}

// The pid of `parent`'s child named `name`, or -1.
pid_t childNamed(pid_t parent, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string stat = slurp(e.path() / "stat");  // pid (comm) state ppid ...
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos || stat.find("(" + name + ")") == std::string::npos) continue;
    if (std::atoi(stat.c_str() + close + 4) == parent) return std::atoi(stat.c_str());
  }
  return -1;
}

TEST(Interrupt, ASecondSignalExitsAtOnceWithoutTemporaries) {
  // ffmpeg is stopped (as a hung encoder would be), so the first signal's frame cannot finish:
  // only the second one ends the run, at once.
  const fs::path dir = tempDir("interrupt_twice");
  const pid_t pid = spawnGamecam({"play", tour(), "--out", dir.string(), "--size", "640x360",
                                  "--video", (dir / "tour.mp4").string(), "-q"},
                                 dir / "log.txt");
  ASSERT_GT(pid, 0);
  pid_t ffmpeg = -1;
  ASSERT_TRUE(waitUntil(pid, [&] {
    ffmpeg = childNamed(pid, "ffmpeg");
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.find(".tmp") != std::string::npos && fs::file_size(e.path()) > 20000) return ffmpeg > 0;
    }
    return false;
  })) << slurp(dir / "log.txt");
  ASSERT_EQ(kill(ffmpeg, SIGSTOP), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the pipe and buffers fill
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  ASSERT_TRUE(waitUntil(pid, [&] {
    return slurp(dir / "log.txt").find("stopping after this frame") != std::string::npos;
  })) << slurp(dir / "log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_TRUE(fs::exists(fs::path("/proc") / std::to_string(pid)));  // still waiting for ffmpeg
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  EXPECT_EQ(exitCode(pid), 143);
  const std::string log = slurp(dir / "log.txt");
  EXPECT_NE(log.find("SIGTERM again: stopped at once"), std::string::npos) << log;
  EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir).front();
  EXPECT_TRUE(processesUsing(dir).empty()) << processesUsing(dir).front();
  EXPECT_FALSE(fs::exists(fs::path("/proc") / std::to_string(ffmpeg) / "stat"));  // reaped
  EXPECT_FALSE(fs::exists(dir / "telemetry.csv"));  // nothing half-written
  EXPECT_FALSE(fs::exists(dir / "tour.mp4"));
}

}  // namespace
}  // namespace gamecam::game
