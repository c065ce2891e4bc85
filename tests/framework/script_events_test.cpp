// Tests of ScriptEvents: screenshot, mode and avoidance entries due at their frames.
#include <gtest/gtest.h>

#include <gamecam/game/script_events.h>

#include "test_scripts.h"

namespace gamecam::game {
namespace {

using testing::ScriptWithTimeline;

TEST(ScriptEvents, GameEventsAreDueAtTheFrameTheirTimeLandsOn) {
  const ScriptEvents events(
      ScriptWithTimeline("  - {at: 0.0, left_stick: [0, 1]}\n"
                         "  - {at: 6.0, screenshot: courtyard_iso}\n"
                         "  - {at: 7.0, mode: first_person}\n"
                         "  - {at: 8.0, avoidance: none}\n"));
  ASSERT_EQ(events.all().size(), 3u);  // the stick is pad input, not a game event
  EXPECT_TRUE(events.dueAt(0).empty());
  EXPECT_TRUE(events.dueAt(359).empty());
  const auto shot = events.dueAt(360);
  ASSERT_EQ(shot.size(), 1u);
  EXPECT_EQ(shot.begin()->kind, ScriptEvent::Kind::Screenshot);
  EXPECT_EQ(shot.begin()->name, "courtyard_iso");
  EXPECT_EQ(shot.begin()->line, 6);  // level, frame_rate, duration, timeline, then events
  const auto mode = events.dueAt(420);
  ASSERT_EQ(mode.size(), 1u);
  EXPECT_EQ(mode.begin()->kind, ScriptEvent::Kind::Mode);
  EXPECT_EQ(mode.begin()->mode, CameraMode::FirstPerson);
  const auto avoidance = events.dueAt(480);
  ASSERT_EQ(avoidance.size(), 1u);
  EXPECT_EQ(avoidance.begin()->kind, ScriptEvent::Kind::Avoidance);
  EXPECT_EQ(avoidance.begin()->name, "none");
  EXPECT_TRUE(events.dueAt(481).empty());
}

TEST(ScriptEvents, SeveralEventsOnOneFrameComeInScriptOrder) {
  const ScriptEvents events(ScriptWithTimeline(
      "  - {at: 1.0, screenshot: first}\n"
      "  - {at: 1.0, mode: isometric, avoidance: ray+sphere, screenshot: second}\n"
      "  - {at: 1.001, screenshot: third}\n"));  // 60.06 -> frame 61
  const auto due = events.dueAt(60);
  ASSERT_EQ(due.size(), 4u);
  const ScriptEvent* e = due.begin();
  EXPECT_EQ(e[0].name, "first");
  EXPECT_EQ(e[1].kind, ScriptEvent::Kind::Mode);
  EXPECT_EQ(e[2].name, "ray+sphere");
  EXPECT_EQ(e[3].name, "second");
  ASSERT_EQ(events.dueAt(61).size(), 1u);
  EXPECT_EQ(events.dueAt(61).begin()->name, "third");
}

TEST(ScriptEvents, AnEmptyTimelineHasNoEvents) {
  const ScriptEvents events(ScriptWithTimeline("  []\n"));
  EXPECT_TRUE(events.all().empty());
  EXPECT_TRUE(events.dueAt(0).empty());
  EXPECT_TRUE(ScriptEvents().dueAt(5).empty());
}

}  // namespace
}  // namespace gamecam::game
