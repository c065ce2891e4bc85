// SimulatedPad: per-control tracks of segments compiled from the timeline.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gamecam/game/game_time.h>
#include <gamecam/game/simulated_pad.h>

#include "button_names.h"

namespace gamecam::game {

static_assert(detail::kNumScriptButtons == 14, "SimulatedPad::kNumButtons must match");

SimulatedPad::SimulatedPad(const Script& script) {
  const double rate = script.frameRate > 0 ? script.frameRate : 60.0;
  constexpr std::int64_t kForever = std::numeric_limits<std::int64_t>::max();
  for (const TimelineEvent& e : script.timeline) {
    if (!std::isfinite(e.at)) continue;
    const std::int64_t start = FirstFrameAtOrAfter(e.at, rate);
    std::int64_t end = kForever;
    if (e.forSeconds && std::isfinite(*e.forSeconds)) {
      end = std::max(start, FirstFrameAtOrAfter(e.at + *e.forSeconds, rate));
    }
    if (e.leftStick) add(kLeftStick, start, end, *e.leftStick);
    if (e.rightStick) add(kRightStick, start, end, *e.rightStick);
    if (e.leftTrigger) add(kLeftTrigger, start, end, Eigen::Vector2f(*e.leftTrigger, 0.0f));
    if (e.rightTrigger) add(kRightTrigger, start, end, Eigen::Vector2f(*e.rightTrigger, 0.0f));
    const auto buttons = [&](const std::vector<Buttons>& list, std::int64_t until, float down) {
      for (Buttons b : list) {
        const int i = detail::ScriptButtonIndex(b);
        if (i >= 0) add(kFirstButton + i, start, until, Eigen::Vector2f(down, 0.0f));
      }
    };
    buttons(e.release, kForever, 0.0f);
    buttons(e.hold, end, 1.0f);
    buttons(e.press, start + 1, 1.0f);
  }
  std::sort(changeFrames_.begin(), changeFrames_.end());
  changeFrames_.erase(std::unique(changeFrames_.begin(), changeFrames_.end()), changeFrames_.end());
  BeginFrame(0);
}

void SimulatedPad::add(int control, std::int64_t start, std::int64_t end,
                       const Eigen::Vector2f& value) {
  std::vector<Segment>& track = tracks_[static_cast<std::size_t>(control)];
  // Events come in time order; a hand-built script may not: keep the track sorted by start,
  // a later setting on the same frame replacing the earlier one.
  const auto it =
      std::upper_bound(track.begin(), track.end(), start,
                       [](std::int64_t s, const Segment& seg) { return s < seg.start; });
  if (it != track.begin() && std::prev(it)->start == start) {
    *std::prev(it) = Segment{start, end, value};
  } else {
    track.insert(it, Segment{start, end, value});
  }
  changeFrames_.push_back(start);
  if (end != std::numeric_limits<std::int64_t>::max()) changeFrames_.push_back(end);
}

const SimulatedPad::Segment* SimulatedPad::active(int control, std::int64_t frame) const {
  const std::vector<Segment>& track = tracks_[static_cast<std::size_t>(control)];
  const auto it =
      std::upper_bound(track.begin(), track.end(), frame,
                       [](std::int64_t f, const Segment& seg) { return f < seg.start; });
  if (it == track.begin()) return nullptr;
  const Segment& seg = *std::prev(it);
  return frame < seg.end ? &seg : nullptr;
}

GamePadState SimulatedPad::StateAt(std::int64_t frame) const {
  frame = std::max<std::int64_t>(frame, 0);
  GamePadState s;
  s.IsConnected = true;
  s.PacketNumber = static_cast<int>(
      std::upper_bound(changeFrames_.begin(), changeFrames_.end(), frame) - changeFrames_.begin());
  if (const Segment* seg = active(kLeftStick, frame)) s.ThumbSticks.Left = seg->value;
  if (const Segment* seg = active(kRightStick, frame)) s.ThumbSticks.Right = seg->value;
  if (const Segment* seg = active(kLeftTrigger, frame)) s.Triggers.Left = seg->value.x();
  if (const Segment* seg = active(kRightTrigger, frame)) s.Triggers.Right = seg->value.x();
  for (int i = 0; i < kNumButtons; ++i) {
    const Segment* seg = active(kFirstButton + i, frame);
    if (seg && seg->value.x() != 0.0f) {
      SetButton(s, detail::kScriptButtons[i].button, ButtonState::Pressed);
    }
  }
  return s;
}

void SimulatedPad::BeginFrame(std::int64_t frame) {
  frame_ = std::max<std::int64_t>(frame, 0);
  current_ = StateAt(frame_);
}

GamePadState SimulatedPad::GetRawState(PlayerIndex player) const {
  return player == PlayerIndex::One ? current_ : GamePadState{};
}

}  // namespace gamecam::game
