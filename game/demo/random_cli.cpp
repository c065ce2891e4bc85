// The `gamecam random` command line.
#include "random_cli.h"

#include <cstdio>
#include <exception>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include <gamecam/game/avoidance.h>
#include <gamecam/game/script_error.h>

#include "cli_parse.h"
#include "random_run.h"

namespace gamecam::game {

int randomMain(int argc, char** argv, const std::string& tourScript) {
  CLI::App app{
      "Generated levels played with random scripts, headless (no rendering). For each level seed:\n"
      "the level (levelgen --random SEED) goes to OUT/levels/random_<seed>.obj|mtl, a random\n"
      "script from one of its spawn points to OUT/scripts/<seed>.yaml, and one run per strategy\n"
      "to OUT/runs/<seed>/<strategy>/ (telemetry.csv, summary.json); OUT/random_summary.json\n"
      "holds every run and each strategy's aggregate. The same seeds give the same files, with\n"
      "any --jobs. Exit codes: 0 success, 2 bad arguments or a run that threw.",
      "gamecam random"};
  std::string seeds = "1-20", playSeed = "1", avoidance, out = "out/random";
  RandomRunOptions o;
  bool tour = false;
  app.add_option("--level-seeds", seeds,
                 "Levels: A-B, a,b,c or a mix (default 1-20, the CI set); seed N is the level "
                 "levelgen --random N writes");
  app.add_option("--play-seed", playSeed,
                 "Seed of the random scripts, mixed with each level's (default 1): another play "
                 "seed plays the same levels differently, from other spawn points");
  app.add_option("--minutes", o.minutes, "Length of each script, minutes in (0, 60] (default 2)");
  app.add_option("--avoidance", avoidance,
                 "Strategies, comma-separated (default all: " + AvoidanceNameList(",") + ")");
  app.add_flag("--tour", tour, "Also play randomly on the tour level from the tour's spawn");
  app.add_option("--out", out, "Output folder (default out/random)");
  app.add_option("--jobs", o.jobs, "Plays at once, 1-64 (default 1); results do not depend on it");
  app.add_flag("--x-presses", o.xPresses,
               "The scripts also press X in rounds of one press per strategy on alternate frames");
  app.add_option("--screenshots", o.screenshots,
                 "Screenshot events per script, 0-100 (default 0): the runs do not render; "
                 "gamecam play OUT/scripts/<seed>.yaml shows them");
  app.add_flag("-q,--quiet", o.quiet, "No line per run and no table");
  GAMECAM_PARSE_OR_RETURN(app, argc, argv);

  try {
    o.levelSeeds = parseSeedList(seeds);
    o.playSeed = parseSeed(playSeed, "--play-seed");
    if (!avoidance.empty()) o.strategies = parseAvoidanceList(avoidance);
    if (tour) o.tourScript = tourScript;
    o.outDir = out;
    const RandomRunResult r = runRandom(o);
    if (!o.quiet) {
      std::printf("\n%s", randomRunTable(r).c_str());
      std::printf(
          "(fractions and rates: mean over the runs; longest and maxima: the largest; stuck and "
          "wall: totals)\nwrote %s\n",
          r.summaryPath.c_str());
    }
    return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "gamecam random: %s\n", e.what());
  } catch (const RandomRunError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const ScriptError& e) {
    std::fprintf(stderr, "gamecam random: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gamecam random: %s\n", e.what());
  }
  return 2;
}

}  // namespace gamecam::game
