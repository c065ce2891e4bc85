// ScriptEvents: the timeline's screenshot, mode and avoidance entries sorted by frame.
#include <algorithm>
#include <cmath>

#include <gamecam/game/game_time.h>
#include <gamecam/game/script_events.h>

namespace gamecam::game {

ScriptEvents::ScriptEvents(const Script& script) {
  const double rate = script.frameRate > 0 ? script.frameRate : 60.0;
  for (const TimelineEvent& e : script.timeline) {
    if (!std::isfinite(e.at)) continue;
    ScriptEvent base;
    base.frame = FirstFrameAtOrAfter(e.at, rate);
    base.line = e.line;
    if (e.mode) {
      ScriptEvent m = base;
      m.kind = ScriptEvent::Kind::Mode;
      m.mode = *e.mode;
      events_.push_back(m);
    }
    if (e.avoidance) {
      ScriptEvent a = base;
      a.kind = ScriptEvent::Kind::Avoidance;
      a.name = *e.avoidance;
      events_.push_back(a);
    }
    if (e.screenshot) {
      ScriptEvent s = base;
      s.kind = ScriptEvent::Kind::Screenshot;
      s.name = *e.screenshot;
      events_.push_back(s);
    }
  }
  std::stable_sort(events_.begin(), events_.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
}

ScriptEvents::Range ScriptEvents::dueAt(std::int64_t frame) const {
  const auto lo =
      std::lower_bound(events_.begin(), events_.end(), frame,
                       [](const ScriptEvent& e, std::int64_t f) { return e.frame < f; });
  const auto hi = std::upper_bound(
      lo, events_.end(), frame, [](std::int64_t f, const ScriptEvent& e) { return f < e.frame; });
  const ScriptEvent* base = events_.data();
  return Range(base + (lo - events_.begin()), base + (hi - events_.begin()));
}

}  // namespace gamecam::game
