// FrameOutput: the demo game's pictures. Owns the GL backend and renderer,
// turns the game's state into a render::Frame (through a FrameComposer: scene,
// player, HUD, director's view with the camera rig and its trail) and writes
// screenshots, the video and the PNG sequence.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <gamecam/game_camera.h>
#include <gamecam/render/frame.h>
#include <gamecam/render/player_coverage.h>
#include <gamecam/render/scene_data.h>

#include "frame_composer.h"

namespace gamecam::render {
class Backend;
class Renderer;
class VideoWriter;
class FrameSequence;
}  // namespace gamecam::render

namespace gamecam::game {

struct FrameOutputOptions {
  int width = 1280;              ///< pixels
  int height = 720;              ///< pixels
  double frameRate = 60.0;       ///< Hz, for the video
  std::string backend = "auto";  ///< render::createBackend name
  bool overlay = false;          ///< HUD + director's view
  std::string video;             ///< MP4 path; empty: none
  std::string framesDir;         ///< PNG sequence folder; empty: none
  int firstFrameIndex = 0;       ///< the sequence's first file is frame_<this>.png (segments)
  double trailSeconds = 3.0;     ///< s of camera trail in the director's view
};

class FrameOutput {
 public:
  /// Starts the backend, uploads the level, opens the video. Throws render::BackendError,
  /// render::SceneDataError or std::runtime_error.
  FrameOutput(const render::SceneData& scene, const FrameOutputOptions& options);
  ~FrameOutput();

  /// Records this frame's camera position for the trail (call every frame).
  void record(const FrameState& state);
  /// True when every frame is drawn (video or PNG sequence), not only screenshots.
  bool drawsEveryFrame() const;
  /// Draws the frame and feeds the video / sequence; writes `screenshots` (full paths).
  void draw(const FrameState& state, const std::vector<std::string>& screenshots);
  /// Counts the player's pixels in the frame draw() would render for `state`, seen and alone
  /// (render::Renderer::playerCoverage); the pictures drawn are not touched. `mask`, when
  /// given, receives the count's picture.
  render::PlayerCoverage playerCoverage(const FrameState& state, render::Image* mask = nullptr);
  /// Closes the video (renames it into place). Throws std::runtime_error on failure.
  void finish();

  /// The Frame for a state (what draw() renders), exposed for tests.
  render::Frame compose(const FrameState& state) const;
  const std::string& backendName() const { return backendName_; }
  const std::string& glRenderer() const { return glRenderer_; }
  const std::string& glVersion() const { return glVersion_; }
  const std::string& videoPath() const;

 private:
  FrameOutputOptions options_;
  std::unique_ptr<render::Backend> backend_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::VideoWriter> video_;
  std::unique_ptr<render::FrameSequence> frames_;
  FrameComposer composer_;
  render::Image image_;
  std::string backendName_, glRenderer_, glVersion_;
};

}  // namespace gamecam::game
