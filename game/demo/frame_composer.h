// FrameComposer: turns the demo game's state after an update into the render::Frame
// to draw (scene, player, HUD, director's view with the camera rig and its trail).
// Plain CPU code without GL, so one renderer can draw the frames of several games.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

#include <Eigen/Core>

#include <gamecam/game_camera.h>
#include <gamecam/render/frame.h>
#include <gamecam/render/scene_data.h>

#include "shot_quality.h"

namespace gamecam::game {

/// What one frame shows, handed over by the game after its update.
struct FrameState {
  double time = 0.0;                    ///< s
  std::int64_t frame = 0;               ///< the playthrough's frame index, from 0
  const GameCamera* camera = nullptr;   ///< pose, matrices, ray, sphere, mode
  Eigen::Vector3f playerFeet{0, 0, 0};  ///< m
  Eigen::Vector3f focus{0, 0, 0};       ///< m, the point the camera frames
  float playerYaw = 0.0f;               ///< deg
  float playerRadius = 0.35f;           ///< m
  float playerHeight = 1.8f;            ///< m
  float nearRadius = 0.0f;    ///< m, the camera's near-plane sphere (nearPlaneSphereRadius())
  std::string avoidance;      ///< strategy name
  bool occluded = false;      ///< ground truth
  float penetration = 0.0f;   ///< m, ground truth
  float rayHit = -1.0f;       ///< m, the t reported this frame, -1: none
  float seenFraction = 0.0f;  ///< ground truth: of the player's samples seen
  float screenHeight = 0.0f;  ///< ground truth: picture heights the player covers
  bool shotJudged = false;    ///< third person or isometric
  unsigned shotFaults = 0;    ///< ground truth: ShotFault bits (0: a good shot)
};

/// How frames are composed.
struct FrameComposerOptions {
  int width = 1280;           ///< pixels of the picture the frame is drawn into
  int height = 720;           ///< pixels
  double frameRate = 60.0;    ///< Hz, for the trail's length
  bool overlay = false;       ///< HUD + director's view
  bool hudDetails = true;     ///< false: the HUD shows only the occluded flag and penetration
  int hudScale = 0;           ///< HUD pixels per font unit; 0: height / 320, at least 1
  double trailSeconds = 3.0;  ///< s of camera trail in the director's view
  /// The director's picture is drawn on every n-th frame, counted from each key frame (each
  /// second: segments start on one, so a split run draws the same pictures), and shown again
  /// in between (render::DirectorView::redraw): 2 draws it at 30 Hz in a 60 Hz run, which saves
  /// half its cost (a fifth of an overlay frame) and looks the same in a corner picture. 1:
  /// every frame (as one renderer drawing several games' frames needs).
  int directorEvery = 2;
};

/// The HUD's shot line: "good shot" with the seen fraction and the player's height in the
/// picture (green), "BAD SHOT: <why>" with the same figures (red), or "first person: shot not
/// judged".
render::HudLine shotLine(const FrameState& state);

class FrameComposer {
 public:
  /// Takes the ground height, fog and ground extent and the director's far plane from
  /// `scene`'s bounds (viewDistancesFor; the scene is not kept).
  FrameComposer(const render::SceneData& scene, const FrameComposerOptions& options);

  /// Records this frame's camera position for the trail (call every frame).
  void record(const FrameState& state);
  /// The Frame showing `state` (with the trail recorded so far).
  render::Frame compose(const FrameState& state) const;

  const FrameComposerOptions& options() const { return options_; }

 private:
  FrameComposerOptions options_;
  std::deque<Eigen::Vector3f> trail_;
  std::size_t trailLength_ = 180;
  render::Environment environment_;
  float directorFarPlane_ = 2000.0f;  // m
};

}  // namespace gamecam::game
