// Tests of the script loader on valid scripts: every field, defaults, paths, YAML styles.
#include <filesystem>

#include <gtest/gtest.h>

#include <gamecam/game/script.h>

#include "test_scripts.h"

namespace gamecam::game {
namespace {

using testing::TempDir;

/// The example script of interfaces.md §3, with the optional keys this loader adds.
const char* kFullScript = R"(# a full script
level: ../assets/levels/courtyard.glb
level_up_axis: z
level_scale: 0.01
frame_rate: 30
duration: 20.0            # seconds
resolution: [640, 360]
player: {position: [1, 2.5, -3], yaw: 90}
camera:
  mode: isometric
  tpc_angle: 30
  tpc_distance: 8
  ic_distance: 40
  ic_look_dir: [-1, -1, -1]
  fpc_offset: [0, 1.5, 0]
  avoidance: ray
timeline:
  - {at: 0.0, left_stick: [0, 1]}
  - {at: 2.0, right_stick: [0, 0.5], for: 1.0}
  - {at: 3.0, hold: dpad_down, for: 1.5}
  - {at: 4.5, press: y}            # a one-frame press
  - {at: 6.0, screenshot: courtyard_iso}
  - {at: 7.0, mode: first_person}
  - {at: 8.0, avoidance: none}
  - at: 9
    left_trigger: 0.5
    right_trigger: 1
    hold: [a, left_shoulder]
  - {at: 10, release: [a, left_shoulder]}
)";

TEST(ScriptLoader, ReadsEveryFieldOfAFullScript) {
  TempDir dir;
  dir.write("assets/levels/courtyard.glb", "placeholder");
  const std::string path = dir.write("scripts/full.yaml", kFullScript);
  const Script s = LoadScript(path);
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(std::filesystem::path(s.level),
            (dir.path() / "assets/levels/courtyard.glb").lexically_normal());
  EXPECT_EQ(s.levelUpAxis, UpAxis::Z);
  EXPECT_DOUBLE_EQ(s.levelScale, 0.01);
  EXPECT_EQ(s.frameRate, 30);
  EXPECT_DOUBLE_EQ(s.duration, 20.0);
  EXPECT_EQ(s.resolution, Eigen::Vector2i(640, 360));
  EXPECT_EQ(s.player.position, Eigen::Vector3f(1, 2.5f, -3));
  EXPECT_FLOAT_EQ(s.player.yawDeg, 90.0f);
  EXPECT_EQ(s.camera.mode, CameraMode::Isometric);
  EXPECT_FLOAT_EQ(*s.camera.tpcAngle, 30.0f);
  EXPECT_FLOAT_EQ(*s.camera.tpcDistance, 8.0f);
  EXPECT_FLOAT_EQ(*s.camera.icDistance, 40.0f);
  EXPECT_EQ(*s.camera.icLookDir, Eigen::Vector3f(-1, -1, -1));
  EXPECT_EQ(*s.camera.fpcOffset, Eigen::Vector3f(0, 1.5f, 0));
  EXPECT_EQ(*s.camera.avoidance, "ray");

  ASSERT_EQ(s.timeline.size(), 9u);
  EXPECT_EQ(*s.timeline[0].leftStick, Eigen::Vector2f(0, 1));
  EXPECT_EQ(s.timeline[0].line, 18);
  EXPECT_DOUBLE_EQ(s.timeline[1].at, 2.0);
  EXPECT_EQ(*s.timeline[1].rightStick, Eigen::Vector2f(0, 0.5f));
  EXPECT_DOUBLE_EQ(*s.timeline[1].forSeconds, 1.0);
  EXPECT_EQ(s.timeline[2].hold, std::vector<Buttons>{Buttons::DPadDown});
  EXPECT_EQ(s.timeline[3].press, std::vector<Buttons>{Buttons::Y});
  EXPECT_FALSE(s.timeline[3].forSeconds.has_value());
  EXPECT_EQ(*s.timeline[4].screenshot, "courtyard_iso");
  EXPECT_EQ(*s.timeline[5].mode, CameraMode::FirstPerson);
  EXPECT_EQ(*s.timeline[6].avoidance, "none");
  EXPECT_FLOAT_EQ(*s.timeline[7].leftTrigger, 0.5f);
  EXPECT_FLOAT_EQ(*s.timeline[7].rightTrigger, 1.0f);
  EXPECT_EQ(s.timeline[7].hold, (std::vector<Buttons>{Buttons::A, Buttons::LeftShoulder}));
  EXPECT_EQ(s.timeline[7].line, 25);
  EXPECT_EQ(s.timeline[8].release, (std::vector<Buttons>{Buttons::A, Buttons::LeftShoulder}));
  EXPECT_EQ(s.frameCount(), 601);
  EXPECT_DOUBLE_EQ(s.frameTime(15), 0.5);
}

TEST(ScriptLoader, ReadsStrictAssetsAsTrueOrFalseOnly) {
  TempDir dir;
  dir.write("level.obj", "placeholder");
  const auto load = [&](const std::string& value) {
    return LoadScript(dir.write(
        "s.yaml", "level: level.obj\nstrict_assets: " + value + "\nduration: 1\ntimeline: []\n"));
  };
  EXPECT_TRUE(load("true").strictAssets);
  EXPECT_FALSE(load("false").strictAssets);
  EXPECT_FALSE(
      LoadScript(dir.write("d.yaml", "level: level.obj\nduration: 1\ntimeline: []\n")).strictAssets)
      << "lenient by default";
  for (const char* bad : {"yes", "\"true\"", "1", "[true]"}) {
    try {
      load(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ScriptError& e) {
      EXPECT_NE(std::string(e.what()).find("strict_assets"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
    }
  }
}

TEST(ScriptLoader, ReadsLevelGroundAsTrueOrFalseOnly) {
  TempDir dir;
  dir.write("level.obj", "placeholder");
  const auto load = [&](const std::string& value) {
    return LoadScript(dir.write(
        "g.yaml", "level: level.obj\nlevel_ground: " + value + "\nduration: 1\ntimeline: []\n"));
  };
  EXPECT_TRUE(load("true").levelGround);
  EXPECT_FALSE(load("false").levelGround);
  EXPECT_FALSE(
      LoadScript(dir.write("d.yaml", "level: level.obj\nduration: 1\ntimeline: []\n")).levelGround)
      << "no ground plane by default";
  for (const char* bad : {"yes", "\"true\"", "0", "-5.02", "{height: 0}"}) {
    try {
      load(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ScriptError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("g.yaml:2:15: error: level_ground"), std::string::npos) << what;
      EXPECT_NE(what.find("expected true or false"), std::string::npos) << what;
    }
  }
}

TEST(ScriptLoader, GivesDefaultsForEveryOptionalKey) {
  TempDir dir;
  dir.write("level.obj", "placeholder");
  const Script s =
      LoadScript(dir.write("min.yaml", "level: level.obj\nduration: 1\ntimeline: []\n"));
  EXPECT_EQ(s.frameRate, 60);
  EXPECT_EQ(s.resolution, Eigen::Vector2i(1280, 720));
  EXPECT_EQ(s.player.position, Eigen::Vector3f::Zero());
  EXPECT_EQ(s.player.yawDeg, 0.0f);
  EXPECT_EQ(s.levelUpAxis, UpAxis::Y);
  EXPECT_EQ(s.levelScale, 1.0);
  EXPECT_FALSE(s.camera.mode || s.camera.tpcAngle || s.camera.tpcDistance || s.camera.icDistance ||
               s.camera.icLookDir || s.camera.fpcOffset || s.camera.avoidance);
  EXPECT_TRUE(s.timeline.empty());
  EXPECT_EQ(s.frameCount(), 61);
}

TEST(ScriptLoader, ResolvesTheLevelRelativeToTheScriptNotTheWorkingFolder) {
  TempDir dir;
  dir.write("levels/a.glb", "placeholder");
  const std::string path =
      dir.write("deep/er/s.yaml", "level: ../../levels/a.glb\nduration: 1\ntimeline: []\n");
  EXPECT_EQ(std::filesystem::path(LoadScript(path).level),
            (dir.path() / "levels/a.glb").lexically_normal());
}

TEST(ScriptLoader, AcceptsAnAbsoluteLevelPath) {
  TempDir dir;
  const std::string level = dir.write("abs.glb", "placeholder");
  const std::string path = dir.write("s.yaml", "level: " + level + "\nduration: 1\ntimeline: []\n");
  EXPECT_EQ(LoadScript(path).level, level);
}

TEST(ScriptLoader, AcceptsBlockStyleQuotedStringsAndComments) {
  TempDir dir;
  dir.write("my level.glb", "placeholder");
  const std::string path = dir.write("s.yaml", R"(
# comment before everything
"level": 'my level.glb'   # quoted key and value
duration: 5e0
frame_rate: +60
player:
  position:
    - 0
    - 1e-1
    - -.5
timeline:
  - at: 0
    mode: "third_person"
  - at: 1.5
    screenshot: shot-1.v2
)");
  const Script s = LoadScript(path);
  EXPECT_DOUBLE_EQ(s.duration, 5.0);
  EXPECT_EQ(s.frameRate, 60);
  EXPECT_EQ(s.player.position, Eigen::Vector3f(0, 0.1f, -0.5f));
  EXPECT_EQ(*s.timeline[0].mode, CameraMode::ThirdPerson);
  EXPECT_EQ(*s.timeline[1].screenshot, "shot-1.v2");
}

TEST(ScriptLoader, AllowsEventsAtTheSameTimeOnDifferentControls) {
  const Script s = testing::ScriptWithTimeline(
      "  - {at: 1, left_stick: [0, 1]}\n"
      "  - {at: 1, right_stick: [1, 0], press: a}\n"
      "  - {at: 1, screenshot: a}\n"
      "  - {at: 1, screenshot: b}\n");
  EXPECT_EQ(s.timeline.size(), 4u);
}

TEST(ScriptLoader, AllowsAPressOnceTheButtonWasUpForAFrame) {
  // Frames 60 and 62: frame 61 is up in between.
  const Script s = testing::ScriptWithTimeline(
      "  - {at: 1.0, press: y}\n"
      "  - {at: 1.0334, press: y}\n");
  EXPECT_EQ(s.timeline.size(), 2u);
}

TEST(ScriptLoader, AllowsAnEventAtExactlyTheDuration) {
  const Script s = testing::ScriptWithTimeline("  - {at: 10, screenshot: last}\n", 60, 10.0);
  EXPECT_EQ(s.timeline.size(), 1u);
}

TEST(ScriptLoader, ParseScriptCanSkipTheLevelCheck) {
  ScriptOptions options;
  options.checkLevelExists = false;
  const Script s =
      ParseScript("level: nowhere.glb\nduration: 1\ntimeline: []\n", "/some/dir/s.yaml", options);
  EXPECT_EQ(s.level, "/some/dir/nowhere.glb");
  EXPECT_THROW(ParseScript("level: nowhere.glb\nduration: 1\ntimeline: []\n", "/some/dir/s.yaml"),
               ScriptError);
}

TEST(ScriptLoader, LoadsTheScriptsShippedInTheRepository) {
  const std::filesystem::path scripts =
      std::filesystem::path(GAMECAM_BAD_SCRIPTS_DIR) / "../../../scripts";
  int loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(scripts)) {
    if (entry.path().extension() != ".yaml") continue;
    ScriptOptions options;
    options.checkLevelExists = false;  // levels are generated by another part
    EXPECT_NO_THROW(LoadScript(entry.path().string(), options)) << entry.path();
    ++loaded;
  }
  RecordProperty("scripts_loaded", loaded);
}

}  // namespace
}  // namespace gamecam::game
