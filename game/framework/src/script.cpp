// Script: frame arithmetic and button names.
#include <gamecam/game/game_time.h>
#include <gamecam/game/script.h>

#include "button_names.h"

namespace gamecam::game {

std::int64_t Script::frameCount() const { return FirstFrameAtOrAfter(duration, frameRate) + 1; }

double Script::frameTime(std::int64_t frame) const { return FrameTime(frame, frameRate); }

std::string_view ScriptButtonName(Buttons button) {
  const int i = detail::ScriptButtonIndex(button);
  return i < 0 ? std::string_view() : detail::kScriptButtons[i].name;
}

}  // namespace gamecam::game
