// Button names: the pad buttons a script can press, hold and release, by script name.
#pragma once

#include <string_view>

#include <gamecam/game/gamepad_state.h>

namespace gamecam::game::detail {

/// A script button name and its flag.
struct ButtonName {
  std::string_view name;
  Buttons button;
};

/// Every button a script can name; the index is the SimulatedPad's track index.
inline constexpr ButtonName kScriptButtons[] = {
    {"a", Buttons::A},
    {"b", Buttons::B},
    {"x", Buttons::X},
    {"y", Buttons::Y},
    {"back", Buttons::Back},
    {"start", Buttons::Start},
    {"left_shoulder", Buttons::LeftShoulder},
    {"right_shoulder", Buttons::RightShoulder},
    {"left_stick_button", Buttons::LeftStick},
    {"right_stick_button", Buttons::RightStick},
    {"dpad_up", Buttons::DPadUp},
    {"dpad_down", Buttons::DPadDown},
    {"dpad_left", Buttons::DPadLeft},
    {"dpad_right", Buttons::DPadRight},
};

/// Number of script buttons.
inline constexpr int kNumScriptButtons =
    static_cast<int>(sizeof(kScriptButtons) / sizeof(kScriptButtons[0]));

/// Index of `button` in kScriptButtons, or -1.
inline int ScriptButtonIndex(Buttons button) {
  for (int i = 0; i < kNumScriptButtons; ++i) {
    if (kScriptButtons[i].button == button) return i;
  }
  return -1;
}

}  // namespace gamecam::game::detail
