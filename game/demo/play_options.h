// Options of `gamecam play` and what a playthrough produced.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "segment.h"
#include "telemetry.h"

namespace gamecam::game {

/// How to run one playthrough (the `gamecam play` options).
struct PlayOptions {
  std::string script;                    ///< the playthrough script (YAML)
  std::string outDir;                    ///< results folder; empty: out/<script name>/
  bool render = true;                    ///< false: --no-render, no GL context at all
  std::string backend = "auto";          ///< auto | egl | osmesa (see render/backend.h)
  std::optional<Eigen::Vector2i> size;   ///< --size WxH, overrides the script's resolution
  std::string video;                     ///< --video FILE.mp4; empty: no video
  std::string framesDir;                 ///< --frames DIR; empty: no PNG sequence
  bool overlay = false;                  ///< --overlay: HUD and director's view
  std::optional<std::string> avoidance;  ///< --avoidance, overrides the script's
  bool quiet = false;                    ///< --quiet: no progress line, no info lines
  bool strictAssets = false;             ///< --strict-assets: a texture warning is an error
  std::vector<double> shotsAt;           ///< --shots-at: extra screenshots at these times, s
  bool pixelCheck = false;               ///< --pixel-check: count the player's pixels each frame
  bool profile = false;                  ///< time the parts of each frame (gamecam bench)
  /// --segment K/N: render, encode and record only segment K of N of the timeline; the frames
  /// before it are simulated without drawing (README 'Splitting a video across machines').
  std::optional<Segment> segment;
};

/// Wall time spent in each part of the frames, s (PlayOptions::profile).
struct FrameTimings {
  double player = 0.0;       ///< PlayerController::update
  double camera = 0.0;       ///< GameCamera::update
  double ray = 0.0;          ///< casting the camera's ray
  double sweeps = 0.0;       ///< answering its sphere sweeps (smart)
  double sphere = 0.0;       ///< contact-testing the camera's sphere
  double groundTruth = 0.0;  ///< occlusion + penetration against the level
  double total = 0.0;        ///< the whole Update, telemetry included
};

/// What a playthrough wrote and measured.
struct PlayResult {
  std::string outDir;                    ///< where the results are
  std::string telemetryPath;             ///< telemetry.csv
  std::string summaryPath;               ///< summary.json
  std::vector<std::string> screenshots;  ///< PNG files written
  std::string videoPath;                 ///< the video, when one was written
  std::string backendName;               ///< the GL backend used; empty with --no-render
  std::string glRenderer;                ///< GL_RENDERER; empty with --no-render
  std::string glVersion;                 ///< GL_VERSION; empty with --no-render
  Summary summary;
  FrameTimings timings;      ///< filled when PlayOptions::profile
  double loadSeconds = 0.0;  ///< s, loading the level and building the world
  /// The SIGINT / SIGTERM that stopped the run after the frames in the telemetry
  /// (render::interruptSignal()); 0: it ran to its end.
  int interruptedBy = 0;
  int framesPlanned = 0;  ///< frames the run was to play (with --segment, the segment's)
  /// Set when the video of an interrupted run could not be finished (it was removed): why.
  std::string videoLost;
};

/// Runs the playthrough. Throws ScriptError, LevelError, render::BackendError or
/// std::runtime_error (outputs that cannot be written) with a message naming the file.
PlayResult play(const PlayOptions& options);

/// The folder `gamecam play` writes into by default: out/<script file name without .yaml>.
std::string defaultOutDir(const std::string& scriptPath);

}  // namespace gamecam::game
