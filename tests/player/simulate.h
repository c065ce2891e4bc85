// simulate: runs a PlayerController at a fixed frame rate with held input, for player tests.
#pragma once

#include <cmath>

#include <gamecam/game/player_controller.h>

namespace gamecam::game::test {

/// Updates `player` for `seconds` at `hz` frames per second with `input` held, calling
/// `afterFrame(player)` after each update.
template <typename AfterFrame>
void simulate(PlayerController& player, float seconds, float hz, const PlayerInput& input,
              AfterFrame afterFrame) {
  const long frames = std::lround(seconds * hz);
  for (long i = 0; i < frames; ++i) {
    player.update(1.0f / hz, input);
    afterFrame(player);
  }
}

/// simulate() with nothing to do after each frame.
inline void simulate(PlayerController& player, float seconds, float hz, const PlayerInput& input) {
  simulate(player, seconds, hz, input, [](const PlayerController&) {});
}

/// Input that walks with the left stick at (`strafe`, `forward`).
inline PlayerInput walking(float strafe, float forward) {
  PlayerInput input;
  input.move = Eigen::Vector2f(strafe, forward);
  return input;
}

}  // namespace gamecam::game::test
