// Game: the headless fixed-time-step loop.
#include <cmath>
#include <stdexcept>

#include <gamecam/game/game.h>
#include <gamecam/game/gamepad.h>

namespace gamecam::game {

void Game::SetTargetElapsedTime(double seconds) {
  if (!std::isfinite(seconds) || seconds <= 0.0) {
    throw std::invalid_argument("Game::SetTargetElapsedTime: the step must be finite and > 0 s");
  }
  frameRate_ = 1.0 / seconds;
}

void Game::SetFrameRate(double hz) {
  if (!std::isfinite(hz) || hz <= 0.0) {
    throw std::invalid_argument("Game::SetFrameRate: the frame rate must be finite and > 0 Hz");
  }
  frameRate_ = hz;
}

void Game::Run() {
  if (hasRun_) throw std::logic_error("Game::Run: a Game runs once");
  hasRun_ = true;
  Initialize();
  LoadContent();
  try {
    GameTime time;
    time.ElapsedGameTime = TargetElapsedTime();
    while (!exitRequested_) {
      time.Frame = framesRun_;
      time.TotalGameTime = FrameTime(framesRun_, frameRate_);
      GamePad::BeginFrame(time.Frame);
      Update(time);
      ++framesRun_;
      Draw(time);
    }
  } catch (...) {
    UnloadContent();
    throw;
  }
  UnloadContent();
}

}  // namespace gamecam::game
