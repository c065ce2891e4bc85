// The thesis's hard situations (fig. 4.1 a-g and the same-height object) x every avoidance
// strategy, played headless through play() on the real scripts and levels: each run's metrics
// are checked against the expected outcome, so a regression in avoidance fails CI. The game's
// half of the "smart" strategy, the Bullet sphere sweep, is pinned first against a known wall.
//
// Expected outcomes, as measured here (and where they agree with the thesis, ch. 4.3-4.5):
// `none` is occluded or penetrates in every situation; `ray` never stays occluded but passes
// through geometry at the ledge, under the roof, in the corner and at the crate (figs. 4.3 a-c),
// fully resolves the backwards wall and the low angle (4.3 d, e), cannot help the isometric
// camera behind the roof and penetrates the same-height lintel; `sphere` avoids penetration
// where its penalty wins but gets stuck at the ledge and in the corner (4.5 c) and loses
// against the servo inside big solids; `ray+sphere` bumps under the roof and sticks in the
// corner; `smart` meets every goal of issue 6 everywhere, without a cut (its largest jerk is
// bounded, and in the tour no larger than ray's).
#include <cstdio>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/bullet/camera_queries.h>

#include "avoidance.h"
#include "box_scene.h"
#include "demo_game.h"
#include "play_options.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

// --- the game's sphere sweep against a wall whose near face is the plane x = -5 ---

render::SceneData wallScene() {
  render::SceneData s;
  test::addBox(s, {-6, -10, -10}, {-5, 10, 10});
  return s;
}

TEST(SphereSweep, FirstTouchesAWallWhenTheCentreIsOneRadiusOff) {
  const render::SceneData scene = wallScene();
  const CollisionWorld world(scene);
  // along -X: the centre stops at x = -5 + 0.3, 4.7 m from the start
  const std::optional<float> straight =
      bullet::sphereSweep(world.bulletWorld(), {0, 0, 0}, {-8, 0, 0}, 0.3f);
  ASSERT_TRUE(straight);
  EXPECT_NEAR(*straight, 4.7f, 1e-3f);
  // obliquely to (-8, 0, 6), 10 m long: x reaches -4.7 after 4.7/8 of the path, 5.875 m
  const std::optional<float> oblique =
      bullet::sphereSweep(world.bulletWorld(), {0, 0, 0}, {-8, 0, 6}, 0.3f);
  ASSERT_TRUE(oblique);
  EXPECT_NEAR(*oblique, 5.875f, 1e-3f);
}

TEST(SphereSweep, ReportsNothingWhenItStaysClearOrHasNothingToTest) {
  const render::SceneData scene = wallScene();
  const CollisionWorld world(scene);
  EXPECT_FALSE(bullet::sphereSweep(world.bulletWorld(), {0, 0, 0}, {-4.6f, 0, 0},
                                   0.3f));  // stops 0.1 m short
  EXPECT_FALSE(
      bullet::sphereSweep(world.bulletWorld(), {0, 0, 0}, {8, 0, 0}, 0.3f));  // away from it
  EXPECT_FALSE(bullet::sphereSweep(world.bulletWorld(), {0, 0, 0}, {0, 0, 0}, 0.3f));  // from == to
  EXPECT_FALSE(bullet::sphereSweep(world.bulletWorld(), {0, 0, 0}, {-8, 0, 0}, 0.0f));  // no radius
  EXPECT_FALSE(bullet::sphereSweep(world.bulletWorld(), {0, 0, 0},
                                   {std::numeric_limits<float>::quiet_NaN(), 0, 0}, 0.3f));
}

TEST(SphereSweep, GivesZeroForASphereAlreadyTouchingAtTheStart) {
  const render::SceneData scene = wallScene();
  const CollisionWorld world(scene);
  // the centre 0.2 m off the wall with radius 0.3, moving along it and towards it
  const std::optional<float> along =
      bullet::sphereSweep(world.bulletWorld(), {-4.8f, 0, 0}, {-4.8f, 0, 5}, 0.3f);
  ASSERT_TRUE(along);
  EXPECT_NEAR(*along, 0.0f, 1e-3f);
  const std::optional<float> into =
      bullet::sphereSweep(world.bulletWorld(), {-4.8f, 0, 0}, {-8, 0, 0}, 0.3f);
  ASSERT_TRUE(into);
  EXPECT_NEAR(*into, 0.0f, 1e-3f);
}

// A third-person camera at angle 0, distance 8, player at the origin: both sweeps run from the
// origin along -X to (-8, 0, 0) and touch the wall 4.7 m (radius 0.3) and 4.8 m (0.2) out.
TEST(CameraGlue, ReportsBothSweepsAndTheCameraPullsIn) {
  const render::SceneData scene = wallScene();
  const CollisionWorld world(scene);
  bullet::CameraQueries glue(world.bulletWorld());
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);  // near-plane sphere 0.138 m
  camera.setTpcAngle(0.0f);
  camera.setTpcDistance(8.0f);
  camera.setAvoidance(Avoidance::LineOfSight);
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  const bullet::QueryReport r = glue.answer(camera);
  EXPECT_EQ(r.sweepsTested, 3);  // desired, current, look-ahead (a player at rest: no path)
  EXPECT_NEAR(r.desiredSweepContact, 4.7f, 1e-3f);
  EXPECT_NEAR(r.aheadSweepContact, 4.7f, 1e-3f);  // at rest: the desired line itself
  EXPECT_NEAR(r.currentSweepContact, 4.8f, 1e-3f);
  EXPECT_EQ(r.rayHit, -1.0f);  // no ray cast
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_NEAR(camera.lineOfSightLimit(), 4.7f, 1e-3f);
  EXPECT_NEAR(camera.desiredPose().position.x(), -4.7f, 1e-3f);
  // it started inside the wall (the first update placed it at (-8, 0, 0)); clamped out at
  // once, its near-plane sphere at most touching the face: x >= -5 + 0.138
  EXPECT_GE(camera.pose().position.x(), -5.0f + 0.138f - 1e-3f);
}

TEST(CameraGlue, ReportsClearSweepsAsTheirLength) {
  render::SceneData scene;
  test::addBox(scene, {50, -1, -1}, {51, 1, 1});  // far away
  const CollisionWorld world(scene);
  bullet::CameraQueries glue(world.bulletWorld());
  GameCamera camera;
  camera.setAvoidance(Avoidance::LineOfSight);
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  const bullet::QueryReport r = glue.answer(camera);
  EXPECT_EQ(r.sweepsTested, 3);
  EXPECT_EQ(r.desiredSweepContact, -1.0f);
  EXPECT_EQ(r.currentSweepContact, -1.0f);
  const CameraPose before = camera.desiredPose();
  camera.update(1.0f / 60, {0, 0, 0}, {1, 0, 0}, PadInput{});
  EXPECT_EQ(camera.lineOfSightLimit(), std::numeric_limits<float>::infinity());
  EXPECT_NEAR((camera.desiredPose().position - before.position).norm(), 0.0f, 1e-5f);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 0u);
}

// A player at the origin facing +X, the wall's face at x = -5 behind it. The smart camera
// publishes its line-of-sight sweeps (desired, current), its own motion and view probes; the
// glue answers each from the Bullet world.
TEST(CameraGlue, AnswersTheSmartCamerasViewProbesWithTheirFreeDistanceAndHiddenTargets) {
  const render::SceneData scene = wallScene();
  const CollisionWorld world(scene);
  bullet::CameraQueries glue(world.bulletWorld());
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  camera.setTpcAngle(0.0f);
  camera.setTpcDistance(8.0f);
  camera.setAvoidance(cameraAvoidance("smart"));
  camera.update(1.0f / 60, {0, 1.2f, 0}, {1, 0, 0}, PadInput{});  // placed at (-8, 1.2, 0)
  camera.update(1.0f / 60, {0, 1.2f, 0}, {1, 0, 0}, PadInput{});  // the search starts
  ASSERT_GE(camera.viewProbeCount(), 1);
  // the user's own viewpoint first: from the focus straight back along -X, 8 m
  const ViewProbe& user = camera.viewProbe(0);
  EXPECT_NEAR((user.from - Eigen::Vector3f(0, 1.2f, 0)).norm(), 0.0f, 1e-5f);
  EXPECT_NEAR((user.to - Eigen::Vector3f(-8, 1.2f, 0)).norm(), 0.0f, 1e-4f);
  EXPECT_EQ(user.targetCount, 7);
  const bullet::QueryReport r = glue.answer(camera);
  EXPECT_EQ(r.probesTested, camera.viewProbeCount());
  EXPECT_EQ(r.probeRays, 7 * camera.viewProbeCount());
  // that probe stops 0.3 m short of the wall (4.7 m out), whence every target is in sight
  ViewProbe toward = user;  // the glue's own answer, recomputed for the check
  const std::optional<float> stop =
      bullet::sphereSweep(world.bulletWorld(), toward.from, toward.to, toward.radius);
  ASSERT_TRUE(stop);
  EXPECT_NEAR(*stop, 4.7f, 1e-3f);
  const Eigen::Vector3f eye = toward.from + Eigen::Vector3f(-1, 0, 0) * *stop;
  for (int k = 0; k < toward.targetCount; ++k) {
    EXPECT_FALSE(world.segmentBlocked(eye, toward.targets[k])) << "target " << k;
  }
  // and its own motion, swept with a sphere 6 cm over the near-plane sphere's
  const SphereSweep motion = camera.sphereSweep(SweepKind::Motion);
  EXPECT_FLOAT_EQ(motion.radius, 0.2f);
}

TEST(SphereSweepHit, GivesTheContactNormalFacingTheSphere) {
  const render::SceneData scene = wallScene();
  const CollisionWorld world(scene);
  // towards the face x = -5 from x = 0: the centre stops at x = -4.84 (radius 0.16), normal +X
  const std::optional<bullet::SweepHit> hit =
      bullet::sphereSweepHit(world.bulletWorld(), {0, 0, 0}, {-8, 0, 0}, 0.16f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 4.84f, 1e-3f);
  EXPECT_NEAR((hit->normal - Eigen::Vector3f(1, 0, 0)).norm(), 0.0f, 1e-3f);
  // starting 0.1 m off the face: touching at once, away from the nearest point (+X)
  const std::optional<bullet::SweepHit> start =
      bullet::sphereSweepHit(world.bulletWorld(), {-4.9f, 0, 0}, {-4.9f, 0, 3}, 0.16f);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->distance, 0.0f);
  EXPECT_NEAR((start->normal - Eigen::Vector3f(1, 0, 0)).norm(), 0.0f, 1e-3f);
  EXPECT_FALSE(bullet::sphereSweepHit(world.bulletWorld(), {0, 0, 0}, {3, 0, 0}, 0.16f))
      << "away from the wall";
}

// --- situation x strategy ---

/// Bounds on a run's summary; unset bounds are not checked.
struct Outcome {
  double occludedAtLeast = -1, occludedAtMost = std::numeric_limits<double>::infinity();
  int penetratingAtLeast = -1, penetratingAtMost = std::numeric_limits<int>::max();
  double maxPenetrationAtLeast = -1, maxPenetrationAtMost = std::numeric_limits<double>::infinity();
  double stuckAtLeast = -1, stuckAtMost = std::numeric_limits<double>::infinity();
  double reversalsAtLeast = -1, reversalsAtMost = std::numeric_limits<double>::infinity();

  Outcome& occludedFor(double atLeastS) {
    occludedAtLeast = atLeastS;
    return *this;
  }
  Outcome& neverOccludedLongerThan(double s) {
    occludedAtMost = s;
    return *this;
  }
  Outcome& penetratesIn(int atLeastFrames) {
    penetratingAtLeast = atLeastFrames;
    return *this;
  }
  Outcome& penetratesDeeperThan(double m) {
    maxPenetrationAtLeast = m;
    return *this;
  }
  Outcome& neverPenetratesDeeperThan(double m) {
    maxPenetrationAtMost = m;
    return *this;
  }
  Outcome& neverPenetrates() {
    penetratingAtMost = 0;
    return *this;
  }
  Outcome& stuckFor(double atLeastS) {
    stuckAtLeast = atLeastS;
    return *this;
  }
  Outcome& neverStuck() {
    stuckAtMost = 0.0;
    return *this;
  }
  Outcome& bumps(double atLeastPerS) {
    reversalsAtLeast = atLeastPerS;
    return *this;
  }
  Outcome& reversesAtMost(double perS) {
    reversalsAtMost = perS;
    return *this;
  }
};

/// Issue 6's goal for the new strategy, in every situation.
Outcome meetsEveryGoal() {
  return Outcome{}.neverOccludedLongerThan(0.25).neverPenetrates().neverStuck().reversesAtMost(1.0);
}

struct Case {
  const char* situation;  ///< scripts/situations/<situation>.yaml
  const char* strategy;
  Outcome expected;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.situation << " with " << c.strategy; }

std::string caseName(const testing::TestParamInfo<Case>& info) {
  std::string name = std::string(info.param.situation) + "_" + info.param.strategy;
  for (char& c : name) {
    if (c == '+') c = '_';
  }
  return name;
}

Summary playHeadless(const std::string& script, const std::string& strategy) {
  PlayOptions o;
  o.script = script;
  o.render = false;
  o.quiet = true;
  o.avoidance = strategy;
  const fs::path out = fs::temp_directory_path() / "gamecam_situations" /
                       (fs::path(script).stem().string() + "_" + strategy);
  fs::remove_all(out);
  o.outDir = out.string();
  return play(o).summary;
}

/// The smart strategy's bound on the camera's largest jerk in a situation, m/s^3: its pull-in
/// is smooth (before it, a one-frame cut gave 0.6-1.5 million).
constexpr double kSmartMaxJerk = 40000.0;

class SituationOutcome : public testing::TestWithParam<Case> {};

TEST_P(SituationOutcome, MatchesTheExpectedOutcome) {
  const Case& c = GetParam();
  const Summary s = playHeadless(
      std::string(GAMECAM_SOURCE_DIR) + "/scripts/situations/" + c.situation + ".yaml", c.strategy);
  const Outcome& e = c.expected;
  ASSERT_GT(s.frames, 0);
  EXPECT_GE(s.longestOccluded, e.occludedAtLeast) << "should stay occluded";
  EXPECT_LE(s.longestOccluded, e.occludedAtMost) << "longest occluded stretch, s";
  EXPECT_GE(s.penetratingFrames, e.penetratingAtLeast) << "should penetrate";
  EXPECT_LE(s.penetratingFrames, e.penetratingAtMost) << "frames deeper than 1 cm";
  EXPECT_GE(s.maxPenetration, e.maxPenetrationAtLeast) << "should penetrate deeper";
  EXPECT_LE(s.maxPenetration, e.maxPenetrationAtMost) << "maximum penetration, m";
  EXPECT_GE(s.stuckTime, e.stuckAtLeast) << "should get stuck";
  EXPECT_LE(s.stuckTime, e.stuckAtMost) << "stuck time, s";
  EXPECT_GE(s.distanceReversalsPerSecond, e.reversalsAtLeast) << "should bump";
  EXPECT_LE(s.distanceReversalsPerSecond, e.reversalsAtMost) << "distance reversals per s";
  if (std::string(c.strategy) == "smart") {
    EXPECT_LE(s.maxJerk, kSmartMaxJerk) << "maximum jerk, m/s^3: a cut?";
  }
}

const Case kCases[] = {
    // a: off a 6 m brink
    {"a_ledge", "none", Outcome{}.occludedFor(2.0).penetratesIn(100)},
    {"a_ledge", "ray",
     Outcome{}.neverOccludedLongerThan(1.0).penetratesIn(10).penetratesDeeperThan(0.2)},
    {"a_ledge", "sphere", Outcome{}.occludedFor(2.0).stuckFor(2.0).neverPenetratesDeeperThan(0.05)},
    {"a_ledge", "ray+sphere",
     Outcome{}.neverOccludedLongerThan(1.0).neverPenetratesDeeperThan(0.2)},
    {"a_ledge", "smart", meetsEveryGoal()},
    // b: under a roof
    {"b_under_object", "none", Outcome{}.occludedFor(2.0)},
    {"b_under_object", "ray", Outcome{}.neverOccludedLongerThan(1.0).penetratesIn(10)},
    {"b_under_object", "sphere", Outcome{}.occludedFor(2.0).neverPenetrates()},
    {"b_under_object", "ray+sphere", Outcome{}.occludedFor(2.0).bumps(3.0)},
    {"b_under_object", "smart", meetsEveryGoal()},
    // c: under a block on stilts and out past its corner
    {"c_corner", "none", Outcome{}.occludedFor(1.5).penetratesIn(50).penetratesDeeperThan(1.0)},
    {"c_corner", "ray", Outcome{}.neverOccludedLongerThan(1.0).penetratesIn(10)},
    {"c_corner", "sphere", Outcome{}.stuckFor(1.0)},
    {"c_corner", "ray+sphere", Outcome{}.stuckFor(1.0)},
    {"c_corner", "smart", meetsEveryGoal()},
    // d: backing up to a crate
    {"d_backwards_object", "none", Outcome{}.occludedFor(2.0)},
    {"d_backwards_object", "ray", Outcome{}.neverOccludedLongerThan(1.0).penetratesIn(10)},
    {"d_backwards_object", "sphere", Outcome{}.occludedFor(2.0).neverPenetrates()},
    {"d_backwards_object", "ray+sphere",
     Outcome{}.neverOccludedLongerThan(1.0).neverPenetratesDeeperThan(0.1)},
    {"d_backwards_object", "smart", meetsEveryGoal()},
    // e: backing up to a big wall
    {"e_backwards_wall", "none", Outcome{}.penetratesIn(100).penetratesDeeperThan(3.0)},
    {"e_backwards_wall", "ray", Outcome{}.neverOccludedLongerThan(0.0).neverPenetrates()},
    {"e_backwards_wall", "sphere", Outcome{}.penetratesIn(100).penetratesDeeperThan(3.0)},
    {"e_backwards_wall", "ray+sphere", Outcome{}.neverOccludedLongerThan(0.0).neverPenetrates()},
    {"e_backwards_wall", "smart", meetsEveryGoal()},
    // f: lowering the angle below the floor
    {"f_angle_floor", "none", Outcome{}.penetratesIn(100).penetratesDeeperThan(3.0)},
    {"f_angle_floor", "ray", Outcome{}.neverOccludedLongerThan(0.0).neverPenetrates()},
    {"f_angle_floor", "sphere", Outcome{}.penetratesIn(100).penetratesDeeperThan(3.0)},
    {"f_angle_floor", "ray+sphere", Outcome{}.neverOccludedLongerThan(0.0).neverPenetrates()},
    {"f_angle_floor", "smart", meetsEveryGoal()},
    // g: third person -> isometric under a roof
    {"g_mode_switch", "none", Outcome{}.occludedFor(2.0).penetratesIn(1)},
    {"g_mode_switch", "ray", Outcome{}.occludedFor(2.0)},
    {"g_mode_switch", "sphere", Outcome{}.occludedFor(2.0)},
    {"g_mode_switch", "ray+sphere", Outcome{}.occludedFor(2.0)},
    {"g_mode_switch", "smart", meetsEveryGoal()},
    // h: a lintel 5 cm above the camera
    {"h_same_height", "none", Outcome{}.neverOccludedLongerThan(0.0).penetratesIn(50)},
    {"h_same_height", "ray", Outcome{}.neverOccludedLongerThan(0.0).penetratesIn(50)},
    {"h_same_height", "sphere", Outcome{}.neverPenetrates()},
    {"h_same_height", "ray+sphere", Outcome{}.neverPenetrates()},
    {"h_same_height", "smart", meetsEveryGoal()},
};

INSTANTIATE_TEST_SUITE_P(Situations, SituationOutcome, testing::ValuesIn(kCases), caseName);

// Issue 13's goals for a scripted playthrough, under the default strategy, along the whole tour.
TEST(TourOutcome, SmartMeetsTheShotGoalsAndBeatsRayOnBadShots) {
  const std::string tour = std::string(GAMECAM_SOURCE_DIR) + "/scripts/tour.yaml";
  const Summary ray = playHeadless(tour, "ray");
  const Summary smart = playHeadless(tour, "smart");
  EXPECT_LE(smart.badShotFraction, 0.01);
  EXPECT_LE(smart.longestBadShot, 0.25);
  EXPECT_LT(smart.badShotFraction, ray.badShotFraction);
  EXPECT_EQ(smart.insideFrames, 0);
  EXPECT_EQ(smart.cuts, 0);
  EXPECT_LE(smart.maxJerk, ray.maxJerk);  // ray's own maximum is a mode switch's
  EXPECT_EQ(smart.penetratingFrames, 0);
  EXPECT_EQ(smart.stuckTime, 0.0);
  EXPECT_LE(smart.distanceReversalsPerSecond, 1.0);
  EXPECT_EQ(smart.nonFiniteValues, 0);
}

}  // namespace
}  // namespace gamecam::game
