// The demo game's simulation benchmark.
#include "bench.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_parse.h"
#include "play_options.h"

namespace gamecam::game {

int benchMain(int argc, char** argv, const char* defaultScript) {
  CLI::App app{
      "Simulation speed of a playthrough with --no-render: simulated seconds per wall "
      "second and the per-frame split (player, camera, ray, sphere, ground truth)",
      "gamecam bench"};
  std::string script = defaultScript;
  int repeat = 5;
  std::string avoidance = "ray+sphere";
  app.add_option("script", script, "Playthrough script (default: the tour)");
  app.add_option("--repeat", repeat, "Runs; the median is reported")->check(CLI::Range(1, 100));
  app.add_option("--avoidance", avoidance, "Avoidance during the benchmark (default ray+sphere)");
  GAMECAM_PARSE_OR_RETURN(app, argc, argv);

  struct Run {
    double wall;  // s of Update, all frames
    FrameTimings t;
    int frames;
    double simulated;
    double load;
  };
  std::vector<Run> runs;
  const std::string out = (std::filesystem::temp_directory_path() / "gamecam-bench").string();
  try {
    for (int i = 0; i < repeat; ++i) {
      PlayOptions o;
      o.script = script;
      o.render = false;
      o.quiet = true;
      o.profile = true;
      o.avoidance = avoidance;
      o.outDir = out;
      const PlayResult r = play(o);
      runs.push_back(
          {r.timings.total, r.timings, r.summary.frames, r.summary.duration, r.loadSeconds});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gamecam bench: %s\n", e.what());
    return 2;
  }
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.wall < b.wall; });
  const Run& m = runs[runs.size() / 2];
  const double perFrameUs = 1e6 * m.wall / m.frames;
  std::printf("script %s, avoidance %s, %d frames (%.1f s simulated), median of %d runs\n",
              script.c_str(), avoidance.c_str(), m.frames, m.simulated, repeat);
  std::printf("level load + world build: %.3f s\n", m.load);
  std::printf("simulated seconds per wall second: %.0fx real time (%.2f us per frame)\n",
              m.simulated / m.wall, perFrameUs);
  const double parts[] = {m.t.player, m.t.camera, m.t.ray, m.t.sweeps, m.t.sphere, m.t.groundTruth};
  const char* names[] = {"player", "camera", "ray", "sweeps", "sphere", "ground truth"};
  double accounted = 0;
  for (int i = 0; i < 6; ++i) {
    accounted += parts[i];
    std::printf("  %-13s %8.3f us/frame  %5.1f %%\n", names[i], 1e6 * parts[i] / m.frames,
                100.0 * parts[i] / m.wall);
  }
  std::printf("  %-13s %8.3f us/frame  %5.1f %%\n", "rest", 1e6 * (m.wall - accounted) / m.frames,
              100.0 * (m.wall - accounted) / m.wall);
  return 0;
}

}  // namespace gamecam::game
