// TourFrames: the Frames the demo game renders while it plays the tour, recorded
// once (headless simulation, the real level, camera and overlay composition) so a
// benchmark can draw exactly what `gamecam` draws.
#pragma once

#include <string>
#include <vector>

#include <gamecam/render/frame.h>
#include <gamecam/render/scene_data.h>

#include "frame_composer.h"

namespace gamecam::render::testing {

/// Which frames of the playthrough to keep: `segments` stretches spread evenly
/// over it, each `segmentLength` consecutive frames (so a video of them moves
/// like the real one, and every part of the tour - all three camera modes - counts).
struct TourSampling {
  int segments = 12;       ///< stretches over the playthrough
  int segmentLength = 12;  ///< consecutive frames per stretch
  /// The overlay frames' director's picture is drawn anew on every n-th frame, as the game's
  /// (game::FrameComposerOptions::directorEvery); 1: every frame.
  int directorEvery = game::FrameComposerOptions{}.directorEvery;
};

/// The recorded tour at one size.
struct TourFrames {
  int width = 0;               ///< pixels
  int height = 0;              ///< pixels
  std::vector<Frame> scene;    ///< what `gamecam play` draws without --overlay
  std::vector<Frame> overlay;  ///< the same frames with HUD and director's view (--overlay)
};

/// The tour's level and its frames at each of `sizes` ({width, height}).
struct RecordedTour {
  std::string script;             ///< path of the playthrough script
  SceneData level;                ///< the level, loaded as the game loads it
  double frameRate = 60.0;        ///< Hz, the script's
  int playthroughFrames = 0;      ///< frames of the whole playthrough
  std::vector<TourFrames> sizes;  ///< one per requested size, in order
};

/// Plays `script` headless (as `gamecam play --no-render` does) and composes the
/// sampled frames with the demo game's own FrameComposer at each size (as
/// FrameOutput does with --overlay). No GL. Throws ScriptError or LevelError.
RecordedTour recordTour(const std::string& script, const std::vector<std::pair<int, int>>& sizes,
                        const TourSampling& sampling);

}  // namespace gamecam::render::testing
