// RandomRun: `gamecam random`'s core. For each level seed it generates the random level
// (levelgen's BuildRandomLevel), picks a spawn point and writes a random playthrough script
// (RandomPlayScript), then plays that script headless once per avoidance strategy, and writes
// every run's telemetry and summary plus random_summary.json (per run and per strategy).
//
// Layout of the output folder:
//   levels/random_<seed>.obj|mtl   the generated levels
//   scripts/<seed>.yaml            the random scripts (scripts/tour.yaml with the tour)
//   runs/<seed>/<strategy>/        telemetry.csv and summary.json of each run (runs/tour/...)
//   random_summary.json            every run's Summary fields and each strategy's aggregates
// Results do not depend on `jobs`: the plays are independent, and records keep their order.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "telemetry.h"

namespace gamecam::game {

/// What `gamecam random` runs (its options).
struct RandomRunOptions {
  std::vector<std::uint64_t> levelSeeds;  ///< levels to generate; default (empty): 1-20
  std::uint64_t playSeed = 1;             ///< the random scripts' seed (mixed with the level's)
  double minutes = 2.0;                   ///< length of each script, in (0, 60]
  std::vector<std::string> strategies;    ///< avoidance names; default (empty): all of them
  std::string tourScript;  ///< non-empty: also play randomly on this script's level from its
                           ///< spawn point (--tour: scripts/tour.yaml)
  std::string outDir = "out/random";  ///< see the file comment
  int jobs = 1;                       ///< plays at once (threads), in [1, 64]
  bool xPresses = false;              ///< the scripts press X in rounds (RandomPlayOptions)
  int screenshots = 0;  ///< screenshot events per script, in [0, 100] (shown when the script is
                        ///< played with `gamecam play`; the runs here do not render)
  bool quiet = false;   ///< no line per run on stdout
};

/// One play of one script under one strategy.
struct RandomRunRecord {
  std::string level;                       ///< "random_<seed>" or "tour"
  std::optional<std::uint64_t> levelSeed;  ///< none for the tour
  std::string strategy;                    ///< the avoidance it started with
  std::string spawn;                       ///< the spawn point's feature and note
  std::string script;                      ///< the script file
  std::string outDir;                      ///< its telemetry.csv and summary.json
  Summary summary;
};

/// Everything a RandomRun produced.
struct RandomRunResult {
  std::vector<RandomRunRecord> runs;  ///< level by level (tour last), strategies in the given order
  std::vector<std::string> strategies;  ///< as run
  std::string summaryPath;              ///< random_summary.json
};

/// A play that threw: the message names the level seed, the script and the cause.
class RandomRunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs it all; see the file comment. Throws std::invalid_argument for bad options (naming the
/// option), RandomRunError when a play throws, std::runtime_error when a file cannot be
/// written.
RandomRunResult runRandom(const RandomRunOptions& options);

/// The fixed CI set: level seeds 1-20, 2 minutes each, play seed 1, every strategy, no X
/// presses (each run keeps its strategy), 2 jobs, quiet, files under `outDir`. Headless it
/// takes a few seconds per strategy.
RandomRunOptions randomCiSet(const std::string& outDir);

/// "1-20", "3,7,9" or a mix ("1-5,9"): the seeds in the order given. Throws
/// std::invalid_argument naming the bad part and an example.
std::vector<std::uint64_t> parseSeedList(const std::string& text);

/// A whole number in [0, 2^64) for `option` (named in the message). Throws
/// std::invalid_argument.
std::uint64_t parseSeed(const std::string& text, const std::string& option);

/// "smart,ray": one or more avoidance names, each once. Throws std::invalid_argument.
std::vector<std::string> parseAvoidanceList(const std::string& text);

/// The per-strategy table printed after the runs: one row per strategy, one column per
/// SummaryFields() entry with a column name.
std::string randomRunTable(const RandomRunResult& result);

}  // namespace gamecam::game
