// DemoGame: the camera's first user. An XNA-style game that plays a script's
// level with a Bullet-moved player read from the (simulated) pad, drives all
// three camera modes with their pad controls, answers the camera's queries,
// measures ground truth and records telemetry; optionally renders each frame.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gamecam/bullet/camera_queries.h>
#include <gamecam/game/collision_world.h>
#include <gamecam/game/game.h>
#include <gamecam/game/gamepad_state.h>
#include <gamecam/game/player_controller.h>
#include <gamecam/game/script.h>
#include <gamecam/game/script_events.h>
#include <gamecam/game_camera.h>
#include <gamecam/render/progress_line.h>
#include <gamecam/render/scene_data.h>

#include "avoidance.h"
#include "frame_output.h"
#include "play_options.h"
#include "shot_quality.h"
#include "shot_times.h"
#include "telemetry.h"

namespace gamecam::game {

/// The demo game. Pad mapping (interfaces.md §3): left stick walks (y forward,
/// x strafe), right stick x turns, right stick y is the TPC angle (the look pitch
/// in first person), D-pad up/down zooms, A jumps, Y cycles the camera mode
/// first -> third -> isometric -> first person, X cycles the avoidance setting.
class DemoGame : public Game {
 public:
  /// Loads nothing yet; Run() does (Initialize, LoadContent).
  DemoGame(const Script& script, const PlayOptions& options);
  ~DemoGame() override;

  const std::vector<TelemetryRow>& telemetry() const { return rows_; }
  const GameCamera& camera() const { return camera_; }
  const PlayerController& player() const { return *player_; }
  const std::string& avoidance() const { return avoidance_; }
  /// The level as loaded by LoadContent (meshes, materials), m.
  const render::SceneData& scene() const { return scene_; }
  /// What the frame of the last Update shows (for the renderer): camera, player, flags.
  FrameState frameState() const;
  FrameOutput* output() { return output_.get(); }
  const std::vector<std::string>& screenshots() const { return screenshots_; }
  const FrameTimings& timings() const { return timings_; }
  double loadSeconds() const { return loadSeconds_; }
  /// --segment, when given.
  const std::optional<Segment>& segment() const { return options_.segment; }
  /// The frame after the last one played: the segment's end, else the script's frame count.
  std::int64_t endFrame() const { return frames_.end; }
  /// The first frame drawn and recorded: the segment's first (PlayOptions::segment), else 0.
  std::int64_t firstFrame() const { return frames_.first; }
  /// Whether each frame's player pixels are counted (--pixel-check).
  bool pixelCheck() const { return options_.pixelCheck; }
  /// Ends the progress line (if one was shown).
  void finishProgress() {
    if (progress_) progress_->finish();
  }

 protected:
  void Initialize() override;
  void LoadContent() override;
  void Update(const GameTime& gameTime) override;
  void Draw(const GameTime& gameTime) override;

 private:
  void setAvoidance(const std::string& name);
  /// Runs the camera kSettleSeconds at the spawn before the first frame (queries answered),
  /// then cuts it to its desired pose.
  void settleCamera(const Eigen::Vector3f& focus, const Eigen::Vector3f& orientation, float dt);
  /// The picture of this frame, for the shot's ground truth.
  ShotView shotView() const;
  /// The player as the shot's ground truth judges it, framed at `focus`.
  ShotSubject shotSubject(const Eigen::Vector3f& focus) const;
  bool pressed(const GamePadState& now, Buttons button) const;

  const Script& script_;
  PlayOptions options_;
  FrameRange frames_;  // the frames played to (end) and of them those drawn (from first)
  ScriptEvents events_;
  render::SceneData scene_;
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<PlayerController> player_;
  std::unique_ptr<bullet::CameraQueries> queries_;  // the camera's, answered from world_
  GameCamera camera_;
  std::string avoidance_ = "smart";
  GamePadState previousPad_;
  float nearRadius_ = 0.0f;
  std::vector<TelemetryRow> rows_;
  std::vector<TimedShot> timedShots_;  // --shots-at
  std::vector<std::string> screenshotsDue_;
  std::vector<std::string> screenshots_;
  FrameTimings timings_;
  std::unique_ptr<render::ProgressLine> progress_;
  double loadSeconds_ = 0.0;
  std::unique_ptr<FrameOutput> output_;
};

/// Seconds the camera runs against the spawn before the first frame (DemoGame::settleCamera).
constexpr float kSettleSeconds = 1.0f;

/// The script's camera mode name for a camera mode.
const char* modeName(CamMode mode);

/// Finishes `out`'s video into result.videoPath; when result.interruptedBy is set and that
/// fails, notes why in result.videoLost (the temporary file is gone) instead of throwing.
void finishVideo(FrameOutput& out, PlayResult& result);
/// The last line telemetry.csv of an interrupted run gets: "# interrupted by SIGTERM: frames
/// 361 of 4320 played".
std::string interruptedComment(const PlayResult& result, std::size_t framesPlayed);
/// summary.json's "interrupted" member: signal, frames played and planned, video_removed.
render::Json interruptedJson(const PlayResult& result, const std::vector<TelemetryRow>& rows);

/// summary.json's string fields: script, level, avoidance, backend ("none" when empty).
std::vector<std::pair<std::string, std::string>> runRecordFields(const DemoGame& game,
                                                                 const std::string& scriptPath,
                                                                 const Script& script,
                                                                 const PlayResult& result);

/// Writes what a finished run leaves in result.outDir: telemetry.csv (every frame from
/// game.firstFrame()) and
/// summary.json (its metrics, the script, level, avoidance and result.backendName, "none"
/// when empty); fills result's paths and summary. wallTime: s the run took. With
/// result.interruptedBy set, both say the run was interrupted (interruptedComment/Json).
void writeRunRecord(const DemoGame& game, const std::string& scriptPath, const Script& script,
                    double wallTime, PlayResult& result);

}  // namespace gamecam::game
