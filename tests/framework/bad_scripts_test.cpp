// Table of malformed scripts (bad_scripts/*.yaml): each must throw ScriptError at the exact
// line:column with a message naming the problem, in the format FILE:L:C: error: ...; expected ...
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <gamecam/game/script.h>

#include "test_scripts.h"

namespace gamecam::game {
namespace {

struct BadScript {
  const char* file;     // in bad_scripts/
  int line;             // 1-based
  int column;           // 1-based
  const char* message;  // a substring of what()
};

const BadScript kBadScripts[] = {
    // unknown keys, with a suggestion when one is close
    {"unknown_top_key.yaml", 2, 1,
     "unknown key 'durration' in the top level (did you mean 'duration'?)"},
    {"unknown_camera_key.yaml", 5, 3,
     "unknown key 'tpc_angel' in camera (did you mean 'tpc_angle'?)"},
    {"unknown_event_key.yaml", 4, 13,
     "unknown key 'jump' in timeline[0]; expected one of at, for,"},
    {"complex_key.yaml", 3, 1, "a key in the top level is a list; expected a key name"},
    // wrong types
    {"duration_is_a_list.yaml", 2, 11, "duration is a list; expected a number in (0, 3600]"},
    {"quoted_number.yaml", 2, 11,
     "duration is the quoted text \"5\"; expected a number in (0, 3600] (seconds), written without "
     "quotes"},
    {"not_a_number.yaml", 2, 11, "duration is 'five', not a number"},
    {"key_without_value.yaml", 2, 1, "duration has no value"},
    {"timeline_not_a_list.yaml", 3, 11, "timeline is a map; expected a list of events"},
    {"event_not_a_map.yaml", 4, 5, "timeline[0] is '5'; expected an event map"},
    {"resolution_one_number.yaml", 3, 13,
     "resolution has 1 item; expected a list of 2 whole numbers"},
    {"player_position_two_numbers.yaml", 4, 13,
     "player.position has 2 items; expected a list of 3 numbers [x, y, z]"},
    {"empty_button_list.yaml", 4, 19, "hold is an empty list"},
    // missing required keys
    {"missing_level.yaml", 1, 1, "the required key 'level' is missing; expected level: PATH"},
    {"missing_duration.yaml", 1, 1, "the required key 'duration' is missing"},
    {"missing_timeline.yaml", 1, 1, "the required key 'timeline' is missing"},
    {"event_without_at.yaml", 4, 5, "timeline[0] has no 'at'"},
    {"event_sets_nothing.yaml", 4, 5, "timeline[0] sets nothing"},
    // out-of-range and non-finite numbers
    {"duration_zero.yaml", 2, 11, "duration 0 is out of range; expected a number in (0, 3600]"},
    {"duration_nan.yaml", 2, 11, "duration is .nan, not a finite number"},
    {"distance_inf.yaml", 3, 24, "camera.tpc_distance is .inf, not a finite number"},
    {"huge_number.yaml", 2, 11, "duration 1e999 is too large or too small"},
    {"frame_rate_fraction.yaml", 2, 13,
     "frame_rate 59.94 is not a whole number; expected a whole number in [1, 1000]"},
    {"frame_rate_zero.yaml", 2, 13, "frame_rate 0 is out of range"},
    {"stick_out_of_range.yaml", 4, 29,
     "timeline[0].left_stick[1] 1.5 is out of range; expected a number in [-1, 1]"},
    {"trigger_out_of_range.yaml", 4, 28,
     "timeline[0].right_trigger 2 is out of range; expected a number in [0, 1]"},
    {"tpc_angle_out_of_range.yaml", 4, 14,
     "camera.tpc_angle 95 is out of range; expected a number in [-89, 89]"},
    {"look_dir_zero.yaml", 3, 23, "camera.ic_look_dir is the zero vector"},
    // names
    {"unknown_mode.yaml", 4, 19,
     "unknown timeline[0].mode 'top_down'; expected one of first_person | third_person | "
     "isometric"},
    {"unknown_avoidance.yaml", 4, 14,
     "unknown camera.avoidance 'spehre' (did you mean 'sphere'?); expected one of none | ray | "
     "sphere | ray+sphere"},
    {"unknown_up_axis.yaml", 2, 16, "unknown level_up_axis 'x'; expected one of y | z"},
    {"level_ground_height.yaml", 2, 15,
     "level_ground '-5.02' is not true or false; expected true or false, without quotes"},
    {"unknown_button.yaml", 4, 24,
     "unknown button 'z' in press; expected a button name or a list of them, each one of a, b, x, "
     "y,"},
    // duplicate keys (yaml-cpp itself accepts them)
    {"duplicate_top_key.yaml", 4, 1,
     "duplicate key 'duration' in the top level (first given on line 2)"},
    {"duplicate_event_key.yaml", 4, 13,
     "duplicate key 'at' in timeline[0] (first given on line 4)"},
    // anchors, aliases, tags, documents, nesting
    {"anchor.yaml", 3, 9, "an anchor (&start); expected plain values"},
    {"alias_bomb.yaml", 1, 4, "an anchor (&a); expected plain values"},
    {"alias_only.yaml", 4, 20, "invalid YAML: the referenced anchor is not defined"},
    {"tag.yaml", 2, 11, "a tag (tag:yaml.org,2002:float); expected an untagged value"},
    {"two_documents.yaml", 4, 1, "a second YAML document; expected one document per script"},
    {"deep_nesting.yaml", 3, 43, "lists and maps nested more than 32 deep"},
    {"deep_block_nesting.yaml", 4, 63, "lists and maps nested more than 32 deep"},
    // the timeline
    {"out_of_order.yaml", 5, 10,
     "the event at 1 s comes after the event at 2 s on line 4; expected events in time order"},
    {"after_duration.yaml", 4, 10,
     "the event at 5.5 s is after the end of the script (duration 5 s); expected a time in [0, 5]"},
    {"negative_at.yaml", 4, 10, "the event at -1 s is before the start of the script"},
    {"same_control_same_time.yaml", 5, 25,
     "left_stick sets the same control as line 4 on the same frame 60"},
    {"same_control_same_frame.yaml", 5, 25,
     "release: b sets the same control as line 4 on the same frame 31"},
    {"same_button_in_one_event.yaml", 4, 29,
     "press: a sets the same control as line 4 on the same frame 60"},
    {"press_while_held.yaml", 5, 20,
     "press: y on frame 120 while the button is still down from line 4"},
    {"press_on_next_frame.yaml", 5, 23,
     "press: y on frame 61 while the button is still down from line 4"},
    {"for_zero.yaml", 4, 27, "timeline[0].for 0 is out of range; expected a number in (0, 3600]"},
    {"for_no_frame.yaml", 4, 30, "for: 0.001 s covers no frame at 60 Hz"},
    {"for_without_hold.yaml", 4, 28, "timeline[0].for is given but the event holds nothing"},
    // screenshots
    {"screenshot_with_slash.yaml", 4, 25,
     "the screenshot name 'shots/a' contains '/'; expected a plain file name"},
    {"screenshot_with_dotdot.yaml", 4, 25, "the screenshot name 'a..b' contains '..'"},
    {"screenshot_empty.yaml", 4, 25, "timeline[0].screenshot is empty"},
    {"screenshot_png.yaml", 4, 25, "the screenshot name 'end.png' ends in .png"},
    {"screenshot_duplicate.yaml", 5, 25, "duplicate screenshot name 'view' (first on line 4)"},
    // the level file
    {"level_missing.yaml", 2, 8, "the level file 'no_such_level.glb' does not exist (looked for '"},
    {"level_is_folder.yaml", 1, 8, "the level '.' is a folder, not a file"},
    // not a script at all
    {"invalid_yaml.yaml", 4, 1,
     "invalid YAML: end of sequence flow not found; expected valid YAML syntax"},
    {"empty.yaml", 1, 1, "the script is empty; expected a map with the keys level,"},
    {"only_comments.yaml", 1, 1, "the script is empty"},
    {"top_level_list.yaml", 1, 1, "the top level is a list; expected a map with the keys"},
    {"top_level_scalar.yaml", 1, 1, "the top level is 'just some text'; expected a map"},
};

class BadScriptTable : public ::testing::TestWithParam<BadScript> {};

TEST_P(BadScriptTable, ReportsTheProblemAtItsLineAndColumn) {
  const BadScript& row = GetParam();
  const std::string path = std::string(GAMECAM_BAD_SCRIPTS_DIR) + "/" + row.file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try {
    LoadScript(path);
    FAIL() << row.file << " loaded without an error";
  } catch (const ScriptError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), row.line) << what;
    EXPECT_EQ(e.column(), row.column) << what;
    EXPECT_NE(what.find(row.message), std::string::npos) << what;
    const std::string prefix =
        path + ":" + std::to_string(row.line) + ":" + std::to_string(row.column) + ": error: ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_NE(what.find("; expected "), std::string::npos) << what;
    EXPECT_EQ(what, prefix + e.problem() + "; expected " + e.expected());
  }
}

std::string RowName(const ::testing::TestParamInfo<BadScript>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(BadScripts, BadScriptTable, ::testing::ValuesIn(kBadScripts), RowName);

TEST(BadScripts, EveryFileInTheFolderIsInTheTable) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(GAMECAM_BAD_SCRIPTS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    bool listed = false;
    for (const BadScript& row : kBadScripts) listed = listed || entry.path().filename() == row.file;
    EXPECT_TRUE(listed) << entry.path() << " has no row in kBadScripts";
  }
  EXPECT_EQ(files, std::size(kBadScripts));
  EXPECT_GE(files, 25u);
}

// Inputs that are better made at run time than committed.

ScriptError ErrorOf(const std::string& text) {
  try {
    ScriptOptions options;
    options.checkLevelExists = false;
    ParseScript(text, "made.yaml", options);
  } catch (const ScriptError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text.substr(0, 200);
  return ScriptError("", 0, 0, "", "");
}

TEST(BadScripts, RejectsAFileOverOneMebibyteBeforeParsingIt) {
  testing::TempDir dir;
  std::string text = "level: level.glb\nduration: 5\ntimeline: []\n";
  text += "#" + std::string(kMaxScriptBytes, 'x') + "\n";
  const std::string path = dir.write("big.yaml", text);
  try {
    LoadScript(path);
    FAIL() << "a 1 MiB script loaded";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 1);
    EXPECT_NE(std::string(e.what()).find("over 1 MiB"), std::string::npos) << e.what();
  }
  const ScriptError e = ErrorOf(text);
  EXPECT_NE(std::string(e.what()).find("bytes long; expected at most 1048576 bytes"),
            std::string::npos)
      << e.what();
}

// A timeline of `events` left-stick settings 20 ms apart (more than a frame at 60 Hz), one per
// line from line 4.
std::string TimelineOf(std::size_t events, bool flow) {
  std::string text = "level: level.glb\nduration: 500\ntimeline:";
  text += flow ? " [\n" : "\n";
  for (std::size_t i = 0; i < events; ++i) {
    text += (flow ? "{at: " : "  - {at: ") + std::to_string(i * 0.02) + ", left_stick: [0, " +
            (i % 2 ? "1" : "0.5") + "]}" + (flow ? ",\n" : "\n");
  }
  if (flow) text += "]\n";
  return text;
}

TEST(BadScripts, AcceptsTheDocumentedNumberOfEvents) {
  ScriptOptions options;
  options.checkLevelExists = false;
  for (const bool flow : {false, true}) {
    const std::string text = TimelineOf(kMaxScriptEvents, flow);
    ASSERT_LE(text.size(), kMaxScriptBytes);
    EXPECT_EQ(ParseScript(text, "long.yaml", options).timeline.size(), kMaxScriptEvents);
  }
}

TEST(BadScripts, RefusesOneEventMoreAtThatEvent) {
  for (const bool flow : {false, true}) {
    const ScriptError e = ErrorOf(TimelineOf(kMaxScriptEvents + 1, flow));
    EXPECT_EQ(e.line(), 4 + static_cast<int>(kMaxScriptEvents)) << e.what();
    EXPECT_NE(std::string(e.what()).find("the timeline has more than 20000 events; expected at "
                                         "most 20000 events; split the playthrough"),
              std::string::npos)
        << e.what();
  }
}

TEST(BadScripts, ReportsAScriptFileThatDoesNotExistOrIsAFolder) {
  testing::TempDir dir;
  const std::string missing = (dir.path() / "nope.yaml").string();
  EXPECT_THROW(
      {
        try {
          LoadScript(missing);
        } catch (const ScriptError& e) {
          EXPECT_EQ(std::string(e.what()), missing +
                                               ":1:1: error: the script file does not exist; "
                                               "expected the path of a playthrough script (YAML)");
          throw;
        }
      },
      ScriptError);
  EXPECT_THROW(LoadScript(dir.path().string()), ScriptError);
}

TEST(BadScripts, RejectsAHundredThousandOpenBracketsOfEveryKind) {
  for (const std::string open : {"[", "{", "{a: ", "[{", "- "}) {
    std::string text = open == "- " ? "x:\n" : "x: ";
    for (int i = 0; i < 100000; ++i) text += open;
    const ScriptError e = ErrorOf(text);
    EXPECT_NE(std::string(e.what()).find("nested more than 32 deep"), std::string::npos)
        << open << ": " << e.what();
  }
}

TEST(BadScripts, BracketsInsideQuotesAndCommentsDoNotCountAsNesting) {
  std::string brackets(100, '[');
  ScriptOptions options;
  options.checkLevelExists = false;
  const Script s =
      ParseScript("level: \"" + brackets + "\"  # " + brackets + "\nduration: 1\n" +
                      "timeline: [{at: 0, screenshot: '" + std::string(50, '-') + "'}]\n",
                  "quotes.yaml", options);
  EXPECT_EQ(std::filesystem::path(s.level).filename().string(), brackets);
}

TEST(BadScripts, SurvivesControlBytesAndBrokenEncodings) {
  const struct {
    std::string text;
    bool valid;
  } cases[] = {
      {std::string("level: a\0b\nduration: 1\ntimeline: []\n", 35), false},
      {"level: \xff\xfe\xfd\nduration: 1\ntimeline: []\n", true},  // bytes, not checked
      {"\xef\xbb\xbflevel: level.glb\nduration: 1\ntimeline: [{at: 0, screenshot: \xc3\xa9}]\n",
       false},
      {"level: level.glb\nduration: 1\ntimeline: [{at: 0, press: \"a\\x00\"}]\n", false},
      {std::string(1, '\0'), false},
      {std::string("l\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0evel: level.glb\nduration: 5\n", 44), false},
      {"\t", false},
      {"level: level.glb\n\tduration: 1\n", false},
  };
  ScriptOptions options;
  options.checkLevelExists = false;
  for (const auto& c : cases) {
    try {
      ParseScript(c.text, "made.yaml", options);
      EXPECT_TRUE(c.valid) << c.text;
    } catch (const ScriptError& e) {
      EXPECT_FALSE(c.valid) << e.what();
      EXPECT_GE(e.line(), 1);
      EXPECT_GE(e.column(), 1);
      // One printable line even when yaml-cpp's message quotes a NUL (found by fuzz_script).
      const std::string what = e.what();  // up to the first NUL, if any were left
      EXPECT_NE(what.find("; expected "), std::string::npos) << what;
      for (char ch : what) EXPECT_GE(static_cast<unsigned char>(ch), 0x20) << what;
    }
  }
}

TEST(BadScripts, RejectsAMergeKey) {
  const ScriptError e = ErrorOf("base: &b {yaw: 0}\nplayer:\n  <<: *b\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 7);
}

}  // namespace
}  // namespace gamecam::game
