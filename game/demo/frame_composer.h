// FrameComposer: turns the demo game's state after an update into the render::Frame
// to draw (scene, player, HUD, director's view with the camera rig and its trail).
// Plain CPU code without GL, so one renderer can draw the frames of several games.
#pragma once

#include <deque>
#include <string>

#include <Eigen/Core>

#include <gamecam/game_camera.h>
#include <gamecam/render/frame.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::game {

/// What one frame shows, handed over by the game after its update.
struct FrameState {
  double time = 0.0;                    ///< s
  const GameCamera* camera = nullptr;   ///< pose, matrices, ray, sphere, mode
  Eigen::Vector3f playerFeet{0, 0, 0};  ///< m
  Eigen::Vector3f focus{0, 0, 0};       ///< m, the point the camera frames
  float playerYaw = 0.0f;               ///< deg
  float playerRadius = 0.35f;           ///< m
  float playerHeight = 1.8f;            ///< m
  float nearRadius = 0.0f;   ///< m, the camera's near-plane sphere (nearPlaneSphereRadius())
  std::string avoidance;     ///< strategy name
  bool occluded = false;     ///< ground truth
  float penetration = 0.0f;  ///< m, ground truth
  float rayHit = -1.0f;      ///< m, the t reported this frame, -1: none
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
};

/// Whether a camera at `eye` (m) is inside the player's capsule (feet in m, radius and height
/// in m, as render::PlayerGlyph draws it) or so close that its near plane may cut into it: the
/// eye is nearer to the capsule's surface than `nearRadius` (m, the sphere around the eye that
/// holds the near rectangle, nearPlaneSphereRadius()). Such a camera sees the capsule from
/// inside.
bool eyeInsidePlayer(const Eigen::Vector3f& eye, float nearRadius, const Eigen::Vector3f& feet,
                     float radius, float height);

class FrameComposer {
 public:
  /// Takes the ground height from `scene`'s bounds (the scene is not kept).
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
};

}  // namespace gamecam::game
