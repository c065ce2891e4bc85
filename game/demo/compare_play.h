// comparePlay: `gamecam play SCRIPT --compare A,B,C`: one playthrough under 2 to 4
// avoidance strategies at once, each an independent DemoGame stepped in lockstep,
// drawn as a labelled split screen (video, PNG sequence, screenshots).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "play_options.h"

namespace gamecam::game {

/// What a comparison wrote and measured.
struct CompareResult {
  std::string outDir;                    ///< where the results are
  std::vector<std::string> strategies;   ///< the tiles' strategies, in order
  std::vector<PlayResult> plays;         ///< per strategy: <outDir>/<strategy>/telemetry.csv,
                                         ///< summary.json and the summary
  std::vector<std::string> screenshots;  ///< split-screen PNGs written, <outDir>/<name>.png
  std::string videoPath;                 ///< the video, when one was written
  std::string framesDir;                 ///< the PNG sequence's folder, when one was written
  int width = 0;                         ///< pixels of the split screen
  int height = 0;                        ///< pixels
  std::string backendName;               ///< the GL backend used
  std::string glRenderer;                ///< GL_RENDERER
  int interruptedBy = 0;                 ///< as PlayResult::interruptedBy
  std::string videoLost;                 ///< as PlayResult::videoLost
};

/// The strategies of a `--compare` list: comma-separated names from kAvoidanceNames, each
/// once, 2 to 4 of them. Throws std::invalid_argument with a message that quotes the list,
/// names the problem and shows a valid example.
std::vector<std::string> parseStrategyList(const std::string& list);

/// The folder `gamecam play SCRIPT --compare ...` writes into by default:
/// out/<script file name without .yaml>/compare.
std::string defaultCompareOutDir(const std::string& scriptPath);

/// The label colour (linear RGB) of a strategy's tile: one fixed colour per name.
Eigen::Vector3f strategyColor(const std::string& strategy);

/// Plays `options.script` once per strategy in lockstep, each game with
/// `options.avoidance` set to its strategy exactly as `--avoidance` does, and draws every
/// frame (with `options.video` / `options.framesDir`; otherwise only the script's
/// screenshots) as a split screen of options.size or the script's resolution. Each tile
/// shows its game's picture with the director's view and the HUD's penetration and
/// occluded lines (all HUD lines with `options.overlay`). Per strategy, telemetry.csv and
/// summary.json go to <outDir>/<strategy>/, byte for byte what `--avoidance <strategy>
/// --no-render` writes (summary.json's wall time and backend aside). Throws what play()
/// throws, and std::invalid_argument for a bad strategy list or an unrenderable size.
CompareResult comparePlay(const PlayOptions& options, const std::vector<std::string>& strategies);

}  // namespace gamecam::game
