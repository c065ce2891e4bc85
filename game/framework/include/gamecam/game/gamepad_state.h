// GamePadState: one snapshot of an Xbox-style game pad, shaped like XNA's GamePadState.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace gamecam::game {

/// Pad buttons as bit flags, with XNA's values (Microsoft.Xna.Framework.Input.Buttons),
/// including the "virtual" buttons XNA derives from stick directions and triggers.
enum class Buttons : std::uint32_t {
  None = 0,
  DPadUp = 1,
  DPadDown = 2,
  DPadLeft = 4,
  DPadRight = 8,
  Start = 16,
  Back = 32,
  LeftStick = 64,    ///< pressing the left stick down
  RightStick = 128,  ///< pressing the right stick down
  LeftShoulder = 256,
  RightShoulder = 512,
  BigButton = 2048,
  A = 4096,
  B = 8192,
  X = 16384,
  Y = 32768,
  LeftThumbstickLeft = 2097152,
  RightTrigger = 4194304,
  LeftTrigger = 8388608,
  RightThumbstickUp = 16777216,
  RightThumbstickDown = 33554432,
  RightThumbstickRight = 67108864,
  RightThumbstickLeft = 134217728,
  LeftThumbstickUp = 268435456,
  LeftThumbstickDown = 536870912,
  LeftThumbstickRight = 1073741824,
};

/// Union of button flags.
constexpr Buttons operator|(Buttons a, Buttons b) {
  return static_cast<Buttons>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
/// Intersection of button flags.
constexpr Buttons operator&(Buttons a, Buttons b) {
  return static_cast<Buttons>(static_cast<std::uint32_t>(a) & static_cast<std::uint32_t>(b));
}
/// Adds flags to a set.
constexpr Buttons& operator|=(Buttons& a, Buttons b) { return a = a | b; }

/// Whether a button is down (Pressed) or up (Released).
enum class ButtonState { Released, Pressed };

/// Stick positions, each axis in [-1, 1]; x right positive, y up (forward) positive.
struct GamePadThumbSticks {
  Eigen::Vector2f Left{0.0f, 0.0f};   ///< left stick position
  Eigen::Vector2f Right{0.0f, 0.0f};  ///< right stick position
};

/// Trigger positions in [0, 1] (0 released, 1 fully pulled).
struct GamePadTriggers {
  float Left = 0.0f;   ///< left trigger
  float Right = 0.0f;  ///< right trigger
};

/// The digital buttons other than the D-pad.
struct GamePadButtons {
  ButtonState A = ButtonState::Released;
  ButtonState B = ButtonState::Released;
  ButtonState X = ButtonState::Released;
  ButtonState Y = ButtonState::Released;
  ButtonState Back = ButtonState::Released;
  ButtonState Start = ButtonState::Released;
  ButtonState BigButton = ButtonState::Released;
  ButtonState LeftShoulder = ButtonState::Released;
  ButtonState RightShoulder = ButtonState::Released;
  ButtonState LeftStick = ButtonState::Released;   ///< left stick pressed in
  ButtonState RightStick = ButtonState::Released;  ///< right stick pressed in
};

/// The directional pad.
struct GamePadDPad {
  ButtonState Up = ButtonState::Released;
  ButtonState Down = ButtonState::Released;
  ButtonState Left = ButtonState::Released;
  ButtonState Right = ButtonState::Released;
};

/// One snapshot of a pad, as GamePad::GetState returns it. A default-constructed state is a
/// disconnected pad at rest.
struct GamePadState {
  GamePadThumbSticks ThumbSticks;  ///< stick positions after the dead zone of GetState
  GamePadTriggers Triggers;        ///< trigger positions
  GamePadButtons Buttons;          ///< digital buttons
  GamePadDPad DPad;                ///< D-pad
  bool IsConnected = false;        ///< false: every other field is at rest
  int PacketNumber = 0;            ///< changes whenever the source's input changed
  /// The stick-direction virtual buttons (LeftThumbstickLeft ... RightThumbstickDown). XNA
  /// derives them from the raw stick positions with the independent-axes thresholds whatever
  /// dead zone mode was asked for; GamePad::GetState fills this in.
  game::Buttons StickDirections = game::Buttons::None;

  /// True when every button in `buttons` is down. Understands the virtual buttons: triggers
  /// count as down above kTriggerThreshold, stick directions as StickDirections says.
  bool IsButtonDown(game::Buttons buttons) const;
  /// True when at least one button in `buttons` is up (the negation of IsButtonDown).
  bool IsButtonUp(game::Buttons buttons) const { return !IsButtonDown(buttons); }
  /// Every button that is down, virtual buttons included, as one flag set.
  game::Buttons DownButtons() const;
};

/// Sets the ButtonState field of `state` that corresponds to one (non-virtual) button flag.
/// Virtual buttons and combined flags are ignored.
void SetButton(GamePadState& state, game::Buttons button, ButtonState value);

}  // namespace gamecam::game
