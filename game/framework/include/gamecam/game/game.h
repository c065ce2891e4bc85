// Game: an XNA-style game base class whose Run() drives a headless fixed-time-step loop.
#pragma once

#include <cstdint>

#include <gamecam/game/game_time.h>

namespace gamecam::game {

/// Base class of a game, shaped like XNA's Microsoft.Xna.Framework.Game.
///
/// Run() calls Initialize(), LoadContent(), then for frame 0, 1, 2, ...: advances the installed
/// GamePad source to the frame (GamePadSource::BeginFrame), Update(gameTime), Draw(gameTime);
/// after the loop UnloadContent(). The loop is headless: it never sleeps and never reads a wall
/// clock; simulated time advances by exactly one TargetElapsedTime per frame. Exit() finishes
/// the current frame (its Update and its Draw) and then ends the loop; Exit() called from
/// Initialize or LoadContent runs no frame at all. If Update or Draw throws, UnloadContent()
/// still runs and the exception propagates out of Run().
class Game {
 public:
  Game() = default;
  virtual ~Game() = default;
  Game(const Game&) = delete;
  Game& operator=(const Game&) = delete;

  /// Runs the game loop until Exit(). May be called once; a second call throws std::logic_error.
  void Run();
  /// Ends the loop after the current frame.
  void Exit() { exitRequested_ = true; }
  /// True once Exit() has been called.
  bool IsExiting() const { return exitRequested_; }

  /// s, the fixed step per frame (XNA's TargetElapsedTime); default 1/60.
  double TargetElapsedTime() const { return 1.0 / frameRate_; }
  /// Sets the fixed step, in seconds (finite, > 0); throws std::invalid_argument otherwise.
  void SetTargetElapsedTime(double seconds);
  /// Hz, frames per simulated second, 1 / TargetElapsedTime; default 60.
  double FrameRate() const { return frameRate_; }
  /// Sets the frame rate in Hz (finite, > 0); throws std::invalid_argument otherwise.
  void SetFrameRate(double hz);
  /// Always true: the headless loop only runs on a fixed time step.
  bool IsFixedTimeStep() const { return true; }
  /// Number of frames run so far (Update calls).
  std::int64_t FramesRun() const { return framesRun_; }

 protected:
  /// Called once before LoadContent: set up non-graphics state here.
  virtual void Initialize() {}
  /// Called once after Initialize: load levels, meshes, textures.
  virtual void LoadContent() {}
  /// Called once per frame: read input (GamePad::GetState), advance the world by
  /// gameTime.ElapsedGameTime.
  virtual void Update(const GameTime& gameTime) { (void)gameTime; }
  /// Called once per frame after Update: render the world (or nothing, headless).
  virtual void Draw(const GameTime& gameTime) { (void)gameTime; }
  /// Called once after the loop ends.
  virtual void UnloadContent() {}

 private:
  double frameRate_ = 60.0;
  bool exitRequested_ = false;
  bool hasRun_ = false;
  std::int64_t framesRun_ = 0;
};

}  // namespace gamecam::game
