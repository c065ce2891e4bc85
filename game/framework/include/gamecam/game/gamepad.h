// GamePad: XNA's static pad access, served by whichever GamePadSource is installed.
#pragma once

#include <cstdint>
#include <memory>

#include <gamecam/game/gamepad_dead_zone.h>
#include <gamecam/game/gamepad_state.h>

namespace gamecam::game {

/// Which of the four pads (XNA's PlayerIndex).
enum class PlayerIndex { One, Two, Three, Four };

/// Something that produces pad input: a simulated pad playing a script, a recording, a real
/// device. It reports raw stick positions; GamePad::GetState applies the dead zone.
class GamePadSource {
 public:
  virtual ~GamePadSource() = default;
  /// Moves the source to frame `frame` (0, 1, 2, ...). Game::Run calls it before each Update.
  virtual void BeginFrame(std::int64_t frame) = 0;
  /// The raw state of pad `player` at the current frame (IsConnected false if there is none).
  virtual GamePadState GetRawState(PlayerIndex player) const = 0;
};

/// Static access to the pads, as in XNA, per thread: install the source before Run() on the
/// thread that runs the game; games on other threads have their own (none until installed).
class GamePad {
 public:
  GamePad() = delete;

  /// The state of pad `player` at the current frame with the dead zone `deadZone` applied.
  /// With no source installed, every pad reads as not connected.
  static GamePadState GetState(PlayerIndex player,
                               GamePadDeadZone deadZone = GamePadDeadZone::IndependentAxes);
  /// Installs `source` (nullptr: no source). The previous source is released.
  static void SetSource(std::shared_ptr<GamePadSource> source);
  /// The installed source, or nullptr.
  static std::shared_ptr<GamePadSource> Source();
  /// Advances the installed source (if any) to `frame`; Game::Run calls this every frame.
  static void BeginFrame(std::int64_t frame);
};

}  // namespace gamecam::game
