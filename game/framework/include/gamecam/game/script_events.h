// ScriptEvents: the timeline's game events (screenshot, mode, avoidance) listed per frame.
//
// Each `screenshot`, `mode` and `avoidance` in a timeline event becomes one ScriptEvent due at
// that event's start frame (the first frame with frame / frame_rate >= at - 1e-9, as for pad
// input). The game polls dueAt(gameTime.Frame) in Update; events due on one frame come in
// script order (within one timeline entry: mode, avoidance, screenshot). Game code reads the
// timeline only through SimulatedPad and this list, never from the Script.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <gamecam/game/camera_mode.h>
#include <gamecam/game/script.h>

namespace gamecam::game {

/// One thing the script asks the game to do at a frame.
struct ScriptEvent {
  enum class Kind {
    Screenshot,  ///< save a screenshot named `name` (the game adds .png)
    Mode,        ///< set the camera mode to `mode` (the game's code, not the pad)
    Avoidance,   ///< switch the avoidance strategy to `name` (one of kAvoidanceNames)
  };
  Kind kind = Kind::Screenshot;
  std::int64_t frame = 0;                     ///< frame it is due at
  std::string name;                           ///< Screenshot: file name; Avoidance: strategy
  CameraMode mode = CameraMode::ThirdPerson;  ///< Mode: the mode to set
  int line = 0;                               ///< 1-based script line (for messages)
};

/// The game events of a script, looked up by frame.
class ScriptEvents {
 public:
  /// A contiguous run of events (cheap to copy, valid while the ScriptEvents lives).
  class Range {
   public:
    Range(const ScriptEvent* begin, const ScriptEvent* end) : begin_(begin), end_(end) {}
    const ScriptEvent* begin() const { return begin_; }
    const ScriptEvent* end() const { return end_; }
    std::size_t size() const { return static_cast<std::size_t>(end_ - begin_); }
    bool empty() const { return begin_ == end_; }

   private:
    const ScriptEvent* begin_;
    const ScriptEvent* end_;
  };

  ScriptEvents() = default;
  /// Collects the game events of `script`'s timeline.
  explicit ScriptEvents(const Script& script);

  /// The events due at `frame`, in script order (empty for most frames). O(log n).
  Range dueAt(std::int64_t frame) const;
  /// Every event, ordered by frame.
  const std::vector<ScriptEvent>& all() const { return events_; }

 private:
  std::vector<ScriptEvent> events_;
};

}  // namespace gamecam::game
