// SimulatedPad: a GamePadSource that plays a script's timeline frame by frame, as player one.
//
// Timeline semantics (frame i has the time t_i = i / frame_rate):
//  - An event applies at its start frame, the first frame with t_i >= at - 1e-9 (so `at: 0.5`
//    at 60 Hz is frame 30 and `at: 0.51` is frame 31).
//  - Every control the event sets (left_stick, right_stick, left_trigger, right_trigger, each
//    held button) keeps its value until a later event sets that control again.
//  - With `for: F` those controls are active only on frames with at <= t_i < at + F (the
//    frames from the start frame up to, not including, the first frame with t_i >= at + F - 1e-9)
//    and then return to neutral (sticks [0, 0], triggers 0, buttons released), unless a later
//    event set them meanwhile: the later event wins and the earlier `for` no longer applies.
//  - `press: b` holds b down on the start frame only: it is released on the next frame. The
//    loader requires b to be up on the frame before, so every press is a visible down edge.
//  - `hold: b` holds b down (until `for` ends or a later `release: b`, `press: b` or `hold: b`).
//  - `release: b` lets b go (a no-op if it is up).
//  - Stick values are raw positions: GamePad::GetState applies the dead zone, as XNA does, so
//    left_stick [0, 0.2] reads as 0 with the default IndependentAxes dead zone.
//  - The loader rejects setting one control twice on one frame, `for` spans that cover no frame
//    and events out of time order; for a hand-built Script the later event wins.
//  - Only PlayerIndex::One is connected. PacketNumber counts the frames so far on which the
//    timeline set or ended a control.
//  - screenshot, mode and avoidance are not pad input: see ScriptEvents (script_events.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <gamecam/game/gamepad.h>
#include <gamecam/game/script.h>

namespace gamecam::game {

/// Plays the pad input of a script's timeline.
class SimulatedPad : public GamePadSource {
 public:
  /// Compiles the timeline of `script` (its frame rate and events); the script is not kept.
  explicit SimulatedPad(const Script& script);

  /// Moves to frame `frame` (any order, frames < 0 read as frame 0).
  void BeginFrame(std::int64_t frame) override;
  /// Player one: the timeline's raw state at the current frame; other players: not connected.
  GamePadState GetRawState(PlayerIndex player) const override;

  /// The raw state of player one at `frame`, without moving the current frame.
  GamePadState StateAt(std::int64_t frame) const;
  /// The current frame (0 before the first BeginFrame).
  std::int64_t CurrentFrame() const { return frame_; }

 private:
  enum Control : int {
    kLeftStick,
    kRightStick,
    kLeftTrigger,
    kRightTrigger,
    kFirstButton,
  };
  static constexpr int kNumButtons = 14;
  static constexpr int kNumControls = kFirstButton + kNumButtons;

  struct Segment {
    std::int64_t start;     // first frame
    std::int64_t end;       // first frame after (INT64_MAX: until changed)
    Eigen::Vector2f value;  // stick: x, y; trigger: x; button: x != 0 means down
  };

  void add(int control, std::int64_t start, std::int64_t end, const Eigen::Vector2f& value);
  const Segment* active(int control, std::int64_t frame) const;

  std::array<std::vector<Segment>, kNumControls> tracks_;
  std::vector<std::int64_t> changeFrames_;  // sorted, unique
  std::int64_t frame_ = 0;
  GamePadState current_;
};

}  // namespace gamecam::game
