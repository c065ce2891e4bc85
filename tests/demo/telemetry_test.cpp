// Telemetry lines and summary metrics on rows whose answers are worked by hand.
#include "telemetry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "shot_quality.h"

namespace gamecam::game {
namespace {

std::vector<TelemetryRow> still(int n) {
  std::vector<TelemetryRow> rows(n);
  for (int i = 0; i < n; ++i) {
    rows[i].frame = i;
    rows[i].time = i / 10.0;
    rows[i].mode = "third_person";
    rows[i].avoidance = "ray";
    rows[i].focus = {0, 1, 0};
    rows[i].camera = rows[i].desired = {-5, 3, 0};
  }
  return rows;
}

TEST(Telemetry, HeaderStartsWithTheContractColumns) {
  const std::string h = telemetryHeader();
  EXPECT_EQ(h.rfind("frame,time,mode,player_x,player_y,player_z,player_yaw,cam_x,cam_y,cam_z,"
                    "cam_yaw,cam_pitch,des_x,des_y,des_z,occluded,penetration",
                    0),
            0u);
  const TelemetryRow row = still(1)[0];
  const std::string line = telemetryLine(row);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), std::count(h.begin(), h.end(), ','));
  EXPECT_EQ(line.rfind("0,0.000000,third_person,", 0), 0u);
}

TEST(Summary, CountsOccludedStretchesAndPenetration) {
  std::vector<TelemetryRow> rows = still(20);  // 10 Hz
  for (int i : {2, 3, 4, 10, 11}) rows[i].occluded = true;
  rows[5].penetration = 0.005f;  // under 1 cm: not penetrating
  rows[6].penetration = 0.02f;
  rows[7].penetration = 0.3f;
  const Summary s = summarize(rows, 0.1);
  EXPECT_EQ(s.frames, 20);
  EXPECT_EQ(s.occludedFrames, 5);
  EXPECT_DOUBLE_EQ(s.occludedFraction, 0.25);
  EXPECT_NEAR(s.longestOccluded, 0.3, 1e-12);
  EXPECT_EQ(s.penetratingFrames, 2);
  EXPECT_DOUBLE_EQ(s.penetratingFraction, 0.1);
  EXPECT_NEAR(s.maxPenetration, 0.3, 1e-6);
}

TEST(Summary, MeasuresStuckTimeWhenFarFromDesiredAndNotMoving) {
  std::vector<TelemetryRow> rows = still(11);
  for (int i = 3; i <= 7; ++i) rows[i].desired = {-5, 3, 2};  // 2 m away, camera still
  const Summary s = summarize(rows, 0.1);
  EXPECT_NEAR(s.stuckTime, 0.5, 1e-9);
}

// At 60 Hz a camera moving at 1.2 m/s toward a desired point 2 m away, except for stretches of
// held frames (moving 0.05 m/s): one frame (where a spring's speed crosses zero) and five frames
// (0.083 s) are shorter than the 0.1 s a viewer could see held and count nothing; six (0.1 s) and
// seven at the very end count in full: 0.1 + 0.11667 s.
TEST(Summary, CountsOnlyStretchesHeldForATenthOfASecondAsStuck) {
  const double dt = 1.0 / 60.0;
  std::vector<TelemetryRow> rows = still(60);
  const auto held = [](int i) {
    return i == 10 || (i >= 20 && i < 25) || (i >= 35 && i < 41) || i >= 53;
  };
  float x = -5.0f;
  for (int i = 0; i < 60; ++i) {
    x += static_cast<float>((held(i) ? 0.05 : 1.2) * dt);
    rows[i].camera.x() = x;
    rows[i].desired.x() = x + 2.0f;
  }
  const Summary s = summarize(rows, dt);
  EXPECT_NEAR(s.stuckTime, 13 * dt, 1e-9);
}

TEST(Summary, CountsDistanceReversalsWithHysteresis) {
  std::vector<TelemetryRow> rows = still(40);
  // camera-player distance 5.385 m; bump the camera out and back 3 times by 0.5 m,
  // plus 1 cm jitter that must not count.
  for (int i = 0; i < 40; ++i) {
    const int phase = (i / 5) % 2;
    rows[i].camera.x() = -5.0f - 0.5f * phase + ((i % 2) ? 0.01f : 0.0f);
  }
  // 8 plateaus: 7 moves (out, in, out, ...) -> 6 reversals in 4 s
  const Summary s = summarize(rows, 0.1);
  EXPECT_NEAR(s.distanceReversalsPerSecond, 6.0 / 4.0, 1e-9);
}

// The bumps above, with frames 10-19 in first person: the judged frames are 0-9 and 20-39 (3 s).
// 0-9 hold two plateaus (1 move: no reversal), 20-39 four (out, in, out: 2 reversals), and the
// first-person stretch between is not bridged: 2 reversals in 3 s. Every frame: 6 in 4 s.
TEST(Summary, CountsJudgedReversalsWithinEachStretchOutsideFirstPerson) {
  std::vector<TelemetryRow> rows = still(40);
  for (int i = 0; i < 40; ++i) {
    rows[i].camera.x() = -5.0f - 0.5f * float((i / 5) % 2);
    if (i >= 10 && i < 20) rows[i].mode = "first_person";
  }
  const Summary s = summarize(rows, 0.1);
  EXPECT_NEAR(s.distanceReversalsPerSecond, 6.0 / 4.0, 1e-9);
  EXPECT_NEAR(s.judgedReversalsPerSecond, 2.0 / 3.0, 1e-9);
}

TEST(Summary, MeasuresAccelerationAndJerkByFiniteDifferences) {
  std::vector<TelemetryRow> rows = still(6);
  // x = 0.5 a t^2 with a = 2 m/s^2, dt = 0.1 s: constant acceleration, no jerk.
  for (int i = 0; i < 6; ++i) rows[i].camera.x() = float(0.5 * 2.0 * (0.1 * i) * (0.1 * i));
  const Summary s = summarize(rows, 0.1);
  EXPECT_NEAR(s.maxAcceleration, 2.0, 1e-3);
  EXPECT_NEAR(s.maxJerk, 0.0, 1e-2);
}

TEST(Summary, CountsBadShotsOfJudgedFramesAndTheirLongestStretch) {
  std::vector<TelemetryRow> rows = still(20);  // 10 Hz
  for (int i = 0; i < 20; ++i) rows[i].seenFraction = 1.0f;
  for (int i : {2, 3, 4}) {
    rows[i].badShot = true;
    rows[i].shotFaults = kShotUnseen;
    rows[i].seenFraction = 0.25f;
  }
  rows[5].badShot = true;
  rows[5].shotFaults = kShotInside | kShotClose;
  for (int i : {10, 11, 12, 13}) rows[i].mode = "first_person";  // not judged
  rows[14].badShot = true;
  rows[14].shotFaults = kShotClose;
  const Summary s = summarize(rows, 0.1);
  EXPECT_EQ(s.judgedFrames, 16);
  EXPECT_EQ(s.badShotFrames, 5);
  EXPECT_DOUBLE_EQ(s.badShotFraction, 5.0 / 16.0);
  EXPECT_NEAR(s.longestBadShot, 0.4, 1e-12);  // frames 2..5
  EXPECT_EQ(s.unseenFrames, 3);
  EXPECT_EQ(s.insideFrames, 1);
  EXPECT_EQ(s.closeFrames, 2);
  EXPECT_NEAR(s.meanSeenFraction, (13.0 + 3 * 0.25) / 16.0, 1e-6);
}

TEST(Summary, CountsCutsOutsideFirstPersonAndNonFiniteRows) {
  std::vector<TelemetryRow> rows = still(8);  // 10 Hz: 5000 m/s^2 is 50 m of second difference
  rows[3].camera.x() = rows[4].camera.x() = rows[5].camera.x() = rows[6].camera.x() =
      rows[7].camera.x() = 55.0f;  // a jump of 60 m: +-6000 m/s^2 at frames 3 and 4
  const Summary s = summarize(rows, 0.1);
  EXPECT_EQ(s.cuts, 2);
  EXPECT_NEAR(s.maxJudgedAcceleration, 6000.0, 1e-2);
  rows[3].mode = rows[4].mode = "first_person";  // a first-person jump is the head's
  const Summary fp = summarize(rows, 0.1);
  EXPECT_EQ(fp.cuts, 0);
  EXPECT_NEAR(fp.maxAcceleration, 6000.0, 1e-2);
  EXPECT_NEAR(fp.maxJudgedAcceleration, 0.0, 1e-9);
  EXPECT_EQ(fp.nonFiniteValues, 0);
  rows[6].seenFraction = std::nanf("");
  rows[7].camera.y() = std::numeric_limits<float>::infinity();
  EXPECT_EQ(summarize(rows, 0.1).nonFiniteValues, 2);
}

TEST(Summary, StateHashChangesWithAnyRow) {
  std::vector<TelemetryRow> a = still(10), b = still(10);
  EXPECT_EQ(summarize(a, 0.1).stateHash, summarize(b, 0.1).stateHash);
  b[7].camera.y() += 0.001f;
  EXPECT_NE(summarize(a, 0.1).stateHash, summarize(b, 0.1).stateHash);
}

TEST(Summary, JsonHasEveryMetric) {
  const std::string j =
      render::jsonText(summaryJson(summarize(still(5), 0.1), {{"script", "a\"b.yaml"}}));
  for (const char* key :
       {"\"frames\": 5", "\"occluded_fraction\"", "\"longest_occluded_s\"",
        "\"penetrating_fraction\"", "\"max_penetration_m\"", "\"max_acceleration_m_s2\"",
        "\"max_jerk_m_s3\"", "\"wall_time_s\"", "\"stuck_time_s\"", "\"distance_reversals_per_s\"",
        "\"judged_reversals_per_s\"", "\"state_hash\"", "\"bad_shot_fraction\"",
        "\"longest_bad_shot_s\"", "\"cuts\"", "\"max_judged_acceleration_m_s2\"",
        "\"non_finite_values\"", "\"judged_frames\"", "\"script\": \"a\\\"b.yaml\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key;
  }
}

TEST(Summary, JsonKeepsItsLayout) {
  // summary.json as scripts/report.py, random_sets.py and users' tools read it: strings first,
  // counts as integers, the figures rounded to their decimals, extra members, the hash last.
  Summary s;
  s.frames = 3;
  s.duration = 0.1;
  s.wallTime = 1.23456;
  s.occludedFraction = 1.0 / 3.0;
  s.maxPenetration = 0.0123456;
  s.maxAcceleration = 2.0;
  s.stateHash = 0xabcdefull;
  const std::string expected =
      "{\n  \"script\": \"s.yaml\",\n  \"level\": \"l\\\\x.obj\",\n  \"frames\": 3,\n"
      "  \"duration_s\": 0.1,\n  \"wall_time_s\": 1.2346,\n  \"occluded_fraction\": 0.333333,\n"
      "  \"longest_occluded_s\": 0.0,\n  \"occluded_frames\": 0,\n"
      "  \"penetrating_fraction\": 0.0,\n  \"penetrating_frames\": 0,\n"
      "  \"max_penetration_m\": 0.01235,\n  \"stuck_time_s\": 0.0,\n"
      "  \"distance_reversals_per_s\": 0.0,\n  \"judged_reversals_per_s\": 0.0,\n"
      "  \"max_acceleration_m_s2\": 2.0,\n"
      "  \"max_jerk_m_s3\": 0.0,\n  \"judged_frames\": 0,\n  \"bad_shot_frames\": 0,\n"
      "  \"bad_shot_fraction\": 0.0,\n  \"longest_bad_shot_s\": 0.0,\n  \"unseen_frames\": 0,\n"
      "  \"inside_frames\": 0,\n  \"close_frames\": 0,\n  \"mean_seen_fraction\": 0.0,\n"
      "  \"cuts\": 0,\n  \"max_judged_acceleration_m_s2\": 0.0,\n  \"non_finite_values\": 0,\n"
      "  \"extra\": {\n    \"n\": 1\n  },\n  \"state_hash\": \"0000000000abcdef\"\n}\n";
  EXPECT_EQ(render::jsonText(summaryJson(s, {{"script", "s.yaml"}, {"level", "l\\x.obj"}},
                                         {{"extra", render::Json({{"n", 1}})}})),
            expected);
}

}  // namespace
}  // namespace gamecam::game
