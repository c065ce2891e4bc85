// Each thesis situation script (scripts/situations/, levels in assets/levels/) played headless
// under its own setting (`none`): its telemetry.csv shows the situation the thesis draws
// happening - the ledge really drops the player, the camera really ends up inside the block,
// the mode really switches - with the geometry of assets/README.md. (situations_test.cpp
// checks what each avoidance strategy then makes of it.)
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "demo_game.h"
#include "play_options.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

/// telemetry.csv as rows of named columns (numbers; `mode` kept as text, `avoidance` and
/// `shot_fault` left out).
struct Telemetry {
  std::vector<std::map<std::string, double>> rows;
  std::vector<std::string> modes;  ///< the mode column, per row

  /// The first row where `pred` holds, or -1.
  int firstWhere(const std::function<bool(const std::map<std::string, double>&)>& pred) const {
    for (size_t i = 0; i < rows.size(); ++i) {
      if (pred(rows[i])) return static_cast<int>(i);
    }
    return -1;
  }
  double at(double t, const std::string& column) const {
    for (const auto& r : rows) {
      if (r.at("time") >= t - 1e-6) return r.at(column);
    }
    return rows.back().at(column);
  }
};

Telemetry playSituation(const std::string& name) {
  PlayOptions o;
  o.script = std::string(GAMECAM_SOURCE_DIR) + "/scripts/situations/" + name + ".yaml";
  o.render = false;
  o.quiet = true;
  const fs::path out = fs::temp_directory_path() / "gamecam_situation_scripts" / name;
  fs::remove_all(out);
  o.outDir = out.string();
  const PlayResult r = play(o);

  Telemetry t;
  std::ifstream in(r.telemetryPath);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, double> row;
    size_t i = 0;
    for (std::string cell; std::getline(ls, cell, ',') && i < header.size(); ++i) {
      if (header[i] == "mode") {
        t.modes.push_back(cell);
      } else if (header[i] != "avoidance" && header[i] != "shot_fault") {
        row[header[i]] = std::stod(cell);
      }
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

using Row = std::map<std::string, double>;

TEST(SituationScript, LedgeDropsThePlayerSixMetresAndTheBrinkHidesHim) {
  const Telemetry t = playSituation("a_ledge");
  ASSERT_FALSE(t.rows.empty());
  EXPECT_NEAR(t.rows.front().at("player_y"), 6.0, 0.05);  // on the upper platform
  const int fall = t.firstWhere([](const Row& r) { return r.at("player_y") < 5.5; });
  ASSERT_GE(fall, 0);
  EXPECT_NEAR(t.rows[fall].at("time"), 3.4, 0.4);  // reached the brink at x = 0
  EXPECT_GT(t.rows[fall].at("player_x"), 0.0);
  EXPECT_NEAR(t.rows.back().at("player_y"), 0.0, 0.05);  // landed on the floor below
  EXPECT_EQ(t.at(5.5, "occluded"), 1.0);                 // the brink is in the sight line
  EXPECT_GT(t.at(5.5, "penetration"), 0.01);             // the camera is inside the platform
}

TEST(SituationScript, UnderTheRoofTheCameraStaysAboveItAndLosesThePlayer) {
  const Telemetry t = playSituation("b_under_object");
  const Row& end = t.rows.back();
  EXPECT_GT(end.at("player_x"), 5.0);  // stopped under the roof (x 0..12) ...
  EXPECT_LT(end.at("player_x"), 7.0);
  EXPECT_GT(end.at("cam_y"), 3.5);  // ... the camera above the roof (top y 3.5)
  EXPECT_EQ(end.at("occluded"), 1.0);
}

TEST(SituationScript, CornerDrivesTheCameraThroughTheBlockOnStilts) {
  const Telemetry t = playSituation("c_corner");
  const int inside = t.firstWhere([](const Row& r) {
    return r.at("cam_x") > 0 && r.at("cam_x") < 10 && r.at("cam_y") > 3 && r.at("cam_y") < 9 &&
           r.at("penetration") > 0.5;
  });
  EXPECT_GE(inside, 0) << "the camera never went through the block (x 0..10, y 3..9)";
  EXPECT_GT(t.rows.back().at("player_x"), 17.0);  // walked out past the far corner
}

TEST(SituationScript, BackingIntoTheCrateTakesTheCameraOverIt) {
  const Telemetry t = playSituation("d_backwards_object");
  const Row& end = t.rows.back();
  EXPECT_NEAR(end.at("player_x"), 0.35, 0.05);  // against the crate's face x = 0
  EXPECT_LT(end.at("cam_x"), 0.0);              // the camera over/behind the crate
  EXPECT_GT(end.at("cam_y"), 3.0);              // above its 3 m top
  EXPECT_EQ(end.at("occluded"), 1.0);
}

TEST(SituationScript, BackingIntoTheWallPutsTheCameraInsideIt) {
  const Telemetry t = playSituation("e_backwards_wall");
  const Row& end = t.rows.back();
  EXPECT_NEAR(end.at("player_x"), 0.35, 0.05);
  EXPECT_LT(end.at("cam_x"), -3.0);  // deep inside the block x -12..0
  EXPECT_GT(end.at("penetration"), 3.0);
}

TEST(SituationScript, LoweringTheAngleTakesTheCameraUnderTheFloorAndBack) {
  const Telemetry t = playSituation("f_angle_floor");
  double lowest = 90, deepest = 0;
  for (const Row& r : t.rows) {
    lowest = std::min(lowest, r.at("tpc_angle"));
    deepest = std::min(deepest, r.at("cam_y"));
  }
  EXPECT_NEAR(lowest, -48.0, 1.0);  // 30 - 78 deg/s for 1 s
  EXPECT_LT(deepest, -3.0);         // inside the 10 m slab
  EXPECT_NEAR(t.rows.back().at("tpc_angle"), 30.0, 1.0);
  EXPECT_GT(t.rows.back().at("cam_y"), 0.0);
}

TEST(SituationScript, ModeSwitchesThroughTheRoofInTheCyclingOrder) {
  const Telemetry t = playSituation("g_mode_switch");
  std::vector<std::string> sequence;
  for (const std::string& m : t.modes) {
    if (sequence.empty() || sequence.back() != m) sequence.push_back(m);
  }
  EXPECT_EQ(sequence, (std::vector<std::string>{"third_person", "isometric", "first_person",
                                                "third_person"}));
  // flying up to the isometric pose the camera passes through the roof (y 7..9)
  const int inRoof = t.firstWhere([](const Row& r) {
    return r.at("cam_y") > 7 && r.at("cam_y") < 9 && std::abs(r.at("cam_x")) < 12 &&
           std::abs(r.at("cam_z")) < 12;
  });
  EXPECT_GE(inRoof, 0);
  EXPECT_GT(t.at(5.5, "occluded"), 0.0);  // the roof hides the player from above
}

TEST(SituationScript, SameHeightLintelGrazesTheCameraWithoutBlockingTheView) {
  const Telemetry t = playSituation("h_same_height");
  double closest = 1e9;
  bool occluded = false;
  for (const Row& r : t.rows) {
    closest = std::min(closest, std::abs(r.at("cam_x")));
    occluded = occluded || r.at("occluded") > 0;
  }
  EXPECT_LT(closest, 0.5);  // the camera passes right under the lintel (x -0.5..0.5)
  EXPECT_FALSE(occluded);   // the sight line passes under it
  EXPECT_NEAR(t.at(4.0, "cam_y"), 5.2, 0.1);  // at the camera's 5.2 m, 5 cm below it
}

}  // namespace
}  // namespace gamecam::game
