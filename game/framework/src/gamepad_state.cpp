// GamePadState: button queries over real and virtual buttons.
#include <gamecam/game/gamepad_dead_zone.h>
#include <gamecam/game/gamepad_state.h>

namespace gamecam::game {
namespace {

bool Down(ButtonState s) { return s == ButtonState::Pressed; }

}  // namespace

game::Buttons GamePadState::DownButtons() const {
  game::Buttons b = StickDirections;
  const auto add = [&b](bool down, game::Buttons flag) {
    if (down) b |= flag;
  };
  add(Down(DPad.Up), game::Buttons::DPadUp);
  add(Down(DPad.Down), game::Buttons::DPadDown);
  add(Down(DPad.Left), game::Buttons::DPadLeft);
  add(Down(DPad.Right), game::Buttons::DPadRight);
  add(Down(Buttons.Start), game::Buttons::Start);
  add(Down(Buttons.Back), game::Buttons::Back);
  add(Down(Buttons.LeftStick), game::Buttons::LeftStick);
  add(Down(Buttons.RightStick), game::Buttons::RightStick);
  add(Down(Buttons.LeftShoulder), game::Buttons::LeftShoulder);
  add(Down(Buttons.RightShoulder), game::Buttons::RightShoulder);
  add(Down(Buttons.BigButton), game::Buttons::BigButton);
  add(Down(Buttons.A), game::Buttons::A);
  add(Down(Buttons.B), game::Buttons::B);
  add(Down(Buttons.X), game::Buttons::X);
  add(Down(Buttons.Y), game::Buttons::Y);
  add(Triggers.Left > kTriggerThreshold, game::Buttons::LeftTrigger);
  add(Triggers.Right > kTriggerThreshold, game::Buttons::RightTrigger);
  return b;
}

bool GamePadState::IsButtonDown(game::Buttons buttons) const {
  return (DownButtons() & buttons) == buttons;
}

void SetButton(GamePadState& state, Buttons button, ButtonState value) {
  switch (button) {
    case Buttons::DPadUp:
      state.DPad.Up = value;
      break;
    case Buttons::DPadDown:
      state.DPad.Down = value;
      break;
    case Buttons::DPadLeft:
      state.DPad.Left = value;
      break;
    case Buttons::DPadRight:
      state.DPad.Right = value;
      break;
    case Buttons::Start:
      state.Buttons.Start = value;
      break;
    case Buttons::Back:
      state.Buttons.Back = value;
      break;
    case Buttons::LeftStick:
      state.Buttons.LeftStick = value;
      break;
    case Buttons::RightStick:
      state.Buttons.RightStick = value;
      break;
    case Buttons::LeftShoulder:
      state.Buttons.LeftShoulder = value;
      break;
    case Buttons::RightShoulder:
      state.Buttons.RightShoulder = value;
      break;
    case Buttons::BigButton:
      state.Buttons.BigButton = value;
      break;
    case Buttons::A:
      state.Buttons.A = value;
      break;
    case Buttons::B:
      state.Buttons.B = value;
      break;
    case Buttons::X:
      state.Buttons.X = value;
      break;
    case Buttons::Y:
      state.Buttons.Y = value;
      break;
    default:
      break;  // virtual or combined flags have no field
  }
}

}  // namespace gamecam::game
