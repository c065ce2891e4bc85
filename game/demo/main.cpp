// gamecam: the demo program. Subcommands: play (a scripted playthrough,
// headless, with screenshots, video and telemetry; --compare plays it under several
// avoidance strategies as a split screen; --segment K/N one part of it), join (segments put
// back together), compare (the golden-image comparator), random
// (generated levels played with random scripts), bench, golden. With no arguments
// it plays the tour with the overlay and writes out/tour/tour.mp4, its screenshots, telemetry and
// summary.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/level_error.h>
#include <gamecam/game/script_error.h>
#include <gamecam/render/backend.h>
#include <gamecam/render/compare_cli.h>
#include <gamecam/render/interrupt.h>
#include <gamecam/render/llvmpipe_tuning.h>

#include "bench.h"
#include "cli_parse.h"
#include "compare_play.h"
#include "golden.h"
#include "play_options.h"
#include "random_cli.h"
#include "segment.h"
#include "segment_join.h"
#include "shot_times.h"

#ifndef GAMECAM_SOURCE_DIR
#define GAMECAM_SOURCE_DIR "."
#endif

namespace {

using gamecam::game::PlayOptions;

// The built-in tour: scripts/tour.yaml next to the working directory, else in the source tree.
std::string tourScript() {
  if (std::filesystem::exists("scripts/tour.yaml")) return "scripts/tour.yaml";
  return std::string(GAMECAM_SOURCE_DIR) + "/scripts/tour.yaml";
}

// What an interrupted run says, and its exit code (128 + the signal: 130 SIGINT, 143 SIGTERM);
// 0 when it was not interrupted.
int reportInterrupt(int signal, int played, int planned, const std::string& videoLost) {
  if (signal == 0) return 0;
  std::fprintf(stderr,
               "gamecam play: interrupted by %s: %d of %d frames played; telemetry, summary and "
               "pictures cover them\n",
               gamecam::render::signalName(signal).c_str(), played, planned);
  if (!videoLost.empty()) {
    std::fprintf(stderr,
                 "gamecam play: the video so far could not be finished and was removed: %s\n",
                 videoLost.c_str());
  }
  return 128 + signal;
}

int runPlay(PlayOptions options) {
  gamecam::render::tuneMallocForLlvmpipe();
  const gamecam::render::InterruptHandling interrupts;  // SIGINT/SIGTERM: stop at the next frame
  try {
    const gamecam::game::PlayResult r = gamecam::game::play(options);
    if (!options.quiet) {
      if (!r.backendName.empty()) {
        std::printf("rendered with %s (%s)\n", r.backendName.c_str(), r.glRenderer.c_str());
      }
      const auto& s = r.summary;
      std::printf(
          "%d frames, %.1f s simulated in %.2f s: occluded %.1f %% (longest %.2f s), "
          "penetrating %.1f %% (max %.3f m)\n",
          s.frames, s.duration, s.wallTime, 100 * s.occludedFraction, s.longestOccluded,
          100 * s.penetratingFraction, s.maxPenetration);
      std::printf("wrote %s\n      %s\n", r.telemetryPath.c_str(), r.summaryPath.c_str());
      for (const auto& p : r.screenshots) std::printf("      %s\n", p.c_str());
      if (!r.videoPath.empty()) std::printf("      %s\n", r.videoPath.c_str());
    }
    std::fflush(stdout);
    return reportInterrupt(r.interruptedBy, r.summary.frames, r.framesPlanned, r.videoLost);
  } catch (const gamecam::game::ScriptError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const gamecam::game::LevelError& e) {
    std::fprintf(stderr, "gamecam play: %s\n", e.what());
  } catch (const gamecam::render::BackendError& e) {
    std::fprintf(stderr, "gamecam play: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gamecam play: %s\n", e.what());
  }
  return 2;
}

// `gamecam play SCRIPT --compare A,B,...`: the split screen, then each strategy's figures.
int runCompare(const PlayOptions& options, const std::vector<std::string>& strategies) {
  gamecam::render::tuneMallocForLlvmpipe();
  const gamecam::render::InterruptHandling interrupts;  // SIGINT/SIGTERM: stop at the next frame
  try {
    const gamecam::game::CompareResult r = gamecam::game::comparePlay(options, strategies);
    if (!options.quiet) {
      std::printf("rendered with %s (%s), %dx%d split screen of %zu strategies\n",
                  r.backendName.c_str(), r.glRenderer.c_str(), r.width, r.height,
                  r.strategies.size());
      for (std::size_t i = 0; i < r.plays.size(); ++i) {
        const auto& s = r.plays[i].summary;
        std::printf(
            "%-10s %d frames: occluded %.1f %% (longest %.2f s), penetrating %.1f %% "
            "(max %.3f m)\n",
            r.strategies[i].c_str(), s.frames, 100 * s.occludedFraction, s.longestOccluded,
            100 * s.penetratingFraction, s.maxPenetration);
      }
      const char* lead = "wrote";
      for (const auto& p : r.plays) {
        std::printf("%s %s\n      %s\n", lead, p.telemetryPath.c_str(), p.summaryPath.c_str());
        lead = "     ";
      }
      for (const auto& p : r.screenshots) std::printf("      %s\n", p.c_str());
      if (!r.framesDir.empty()) std::printf("      %s/frame_*.png\n", r.framesDir.c_str());
      if (!r.videoPath.empty()) std::printf("      %s\n", r.videoPath.c_str());
    }
    std::fflush(stdout);
    const int played = r.plays.empty() ? 0 : r.plays.front().summary.frames;
    const int planned = r.plays.empty() ? 0 : r.plays.front().framesPlanned;
    return reportInterrupt(r.interruptedBy, played, planned, r.videoLost);
  } catch (const gamecam::game::ScriptError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gamecam play: %s\n", e.what());
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 1) {  // the main job
    PlayOptions tour;
    tour.script = tourScript();
    tour.outDir = "out/tour";
    tour.overlay = true;
    tour.video = "out/tour/tour.mp4";
    return runPlay(tour);
  }
  if (std::string(argv[1]) == "compare") return gamecam::render::compareMain(argc - 1, argv + 1);
  if (std::string(argv[1]) == "bench") {
    return gamecam::game::benchMain(argc - 1, argv + 1, tourScript().c_str());
  }
  if (std::string(argv[1]) == "join") return gamecam::game::joinMain(argc - 1, argv + 1);
  if (std::string(argv[1]) == "random") {
    return gamecam::game::randomMain(argc - 1, argv + 1, tourScript());
  }
  if (std::string(argv[1]) == "golden") {
    gamecam::render::tuneMallocForLlvmpipe();
    return gamecam::game::goldenMain(argc - 1, argv + 1,
                                     std::string(GAMECAM_SOURCE_DIR) + "/tests/golden");
  }

  CLI::App app{
      "gamecam: a reusable game camera and the headless demo game that proves it.\n"
      "With no arguments: plays the tour with the overlay into out/tour/ (video, screenshots,\n"
      "telemetry.csv, summary.json).\n"
      "Exit codes: 0 success, 1 a check failed, 2 bad input or environment.",
      "gamecam"};
  app.require_subcommand(1);
  PlayOptions o;
  std::string size;
  CLI::App* play = app.add_subcommand("play", "Run a playthrough script headless");
  play->add_option("script", o.script, "Playthrough script (YAML, see README 'Scripts')")
      ->required();
  play->add_option("--out", o.outDir,
                   "Folder for screenshots, telemetry.csv, summary.json (default out/<script>)");
  play->add_option("--backend", o.backend, "GL backend: auto (EGL, then OSMesa), egl, osmesa")
      ->check(CLI::IsMember({"auto", "egl", "egl-surfaceless", "egl-device", "osmesa"}));
  play->add_option("--size", size, "Picture size WxH, overrides the script's resolution");
  play->add_flag("--no-render", "Simulate only: no GL context, no pictures (metrics and speed)");
  play->add_option("--video", o.video, "Write an MP4 (H.264) of the playthrough");
  play->add_option("--frames", o.framesDir, "Write every frame as DIR/frame_NNNNN.png");
  play->add_flag("--overlay", o.overlay,
                 "HUD (time, mode, avoidance, TPC angle/distance, occluded) and director's view");
  std::string avoidance;
  play->add_option(
      "--avoidance", avoidance,
      "Camera avoidance: " + gamecam::game::AvoidanceNameList() + " (overrides the script)");
  std::string compare;
  play->add_option(
      "--compare", compare,
      "A,B,...: 2 to 4 strategies side by side in a labelled split screen (README 'Comparing "
      "strategies'); OUT/<strategy>/ gets each one's telemetry (default OUT out/<script>/compare)");
  std::string shotsAt;
  play->add_option("--shots-at", shotsAt,
                   "T1,T2,...: also screenshots at these times (s, each the frame at or after "
                   "it) as OUT/at_<T with 3 decimals>.png, e.g. at_12.350.png");
  play->add_flag("--pixel-check", o.pixelCheck,
                 "Also count the player's rendered pixels every frame: telemetry gets "
                 "pixel_seen_fraction, summary.json pixel_check (README 'The pixel check')");
  std::string segment;
  play->add_option("--segment", segment,
                   "K/N: render only the K-th of N equal parts of the timeline (from 1; the frames "
                   "before it are simulated without drawing); auto: K and N from a CI matrix "
                   "(GAMECAM_SEGMENT), a Kubernetes Indexed Job or a Slurm job array. `gamecam "
                   "join` puts the parts together (README 'Splitting a video across machines')");
  play->add_flag("-q,--quiet", o.quiet, "No progress line, no summary lines, no warnings");
  play->add_flag("--strict-assets", o.strictAssets,
                 "A missing or unreadable texture is an error (exit 2), not a warning (as the "
                 "script's strict_assets: true)");
  app.add_subcommand("bench",
                     "Simulation speed (no rendering): gamecam bench [SCRIPT] [--repeat N]");
  app.add_subcommand("random",
                     "Generated levels played with random scripts, headless, per strategy: "
                     "gamecam random [--level-seeds 1-20] [--minutes 2] ... (see gamecam random "
                     "--help)");
  app.add_subcommand("golden",
                     "Golden-image checks: gamecam golden check|update SCRIPT... (see gamecam "
                     "golden --help)");
  app.add_subcommand("join",
                     "Put the segments of a playthrough back together: gamecam join OUT "
                     "SEGMENT_DIR... (see gamecam join --help)");
  app.add_subcommand("compare",
                     "Compare two PNGs with the golden tolerance: gamecam compare ACTUAL EXPECTED "
                     "[--diff DIFF] (see gamecam compare --help)");
  GAMECAM_PARSE_OR_RETURN(app, argc, argv);

  if (play->parsed()) {
    o.render = play->count("--no-render") == 0;
    if (play->count("--avoidance") > 0) o.avoidance = avoidance;
    if (!size.empty()) {
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 ||
          w > 16384 || h > 16384) {
        std::fprintf(stderr, "gamecam play: --size %s: expected WxH, e.g. 1280x720 (16..16384)\n",
                     size.c_str());
        return 2;
      }
      o.size = Eigen::Vector2i(w, h);
    }
    if (!o.render && (!o.video.empty() || !o.framesDir.empty())) {
      std::fprintf(stderr, "gamecam play: --video and --frames need rendering; drop --no-render\n");
      return 2;
    }
    if (!o.render && (o.pixelCheck || play->count("--shots-at") > 0)) {
      std::fprintf(stderr,
                   "gamecam play: --pixel-check and --shots-at need rendering; drop "
                   "--no-render\n");
      return 2;
    }
    if (play->count("--shots-at") > 0) {
      try {
        o.shotsAt = gamecam::game::parseShotTimes(shotsAt);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "gamecam play: %s\n", e.what());
        return 2;
      }
    }
    if (play->count("--segment") > 0) {
      try {
        o.segment = segment == "auto" ? gamecam::game::segmentFromEnvironment()
                                      : gamecam::game::parseSegment(segment);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "gamecam play: %s\n", e.what());
        return 2;
      }
      if (play->count("--compare") > 0) {
        std::fprintf(stderr,
                     "gamecam play: --segment does not combine with --compare; split a "
                     "comparison by running --avoidance NAME --segment K/N per strategy\n");
        return 2;
      }
    }
    if (play->count("--compare") > 0) {
      if (play->count("--avoidance") > 0) {
        std::fprintf(stderr,
                     "gamecam play: --compare sets each tile's avoidance; drop --avoidance\n");
        return 2;
      }
      if (!o.render) {
        std::fprintf(stderr,
                     "gamecam play: --compare draws a split screen; drop --no-render (for "
                     "figures alone run --avoidance NAME --no-render per strategy)\n");
        return 2;
      }
      if (o.pixelCheck) {
        std::fprintf(stderr,
                     "gamecam play: --pixel-check does not combine with --compare; run "
                     "--avoidance NAME --pixel-check once per strategy\n");
        return 2;
      }
      std::vector<std::string> strategies;
      try {
        strategies = gamecam::game::parseStrategyList(compare);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "gamecam play: %s\n", e.what());
        return 2;
      }
      return runCompare(o, strategies);
    }
    return runPlay(o);
  }
  return 0;
}
