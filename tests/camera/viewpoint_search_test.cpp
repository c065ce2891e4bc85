// The viewpoint search with numbers worked by hand, driven directly with a hand-made Frame and
// SearchContext and a test "world" that answers its probes by their direction: the candidate
// table and the probes it publishes, the judgement of a shot, the cost terms (each pinned where
// the choice between two candidates flips), the swing and its lead probe, the way over the top,
// the lock to the user's viewpoint, the return delay, the paths out of and into first person,
// the probes from the predicted focus, and the keep-out.
//
// The scene: the focus F = (0, 1.2, 0) (feet at the origin, the default subject), the user's
// viewpoint at heading 180 and elevation 30 deg, 8 m away: F + 8 (-cos 30, sin 30, 0) =
// (-6.9282, 5.2, 0). Default settings unless a test says otherwise; 64 updates a second (exact in
// binary). At 8 m every candidate frames the subject well within 0.68 picture heights.
#include "viewpoint_search.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "shot_model.h"

namespace gamecam::detail {
namespace {

constexpr double kDt = 1.0 / 64.0;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
const Eigen::Vector3d kFocus(0, 1.2, 0);

// The unit vector at world heading `h` and elevation `e`, degrees.
Eigen::Vector3d along(double h, double e) {
  return {std::cos(e * kDeg) * std::cos(h * kDeg), std::sin(e * kDeg),
          std::cos(e * kDeg) * std::sin(h * kDeg)};
}

// A probe's direction relative to the user's viewpoint: heading and elevation offsets, degrees.
struct Offset {
  double yaw;
  double elevation;
};
Offset offsetOf(const ViewProbe& p) {
  const Eigen::Vector3d d = (p.to - p.from).cast<double>().normalized();
  double yaw = std::atan2(d.z(), d.x()) / kDeg - 180.0;
  while (yaw < -180.0) yaw += 360.0;
  while (yaw >= 180.0) yaw -= 360.0;
  return {yaw, std::asin(d.y()) / kDeg - 30.0};
}
bool isUsers(const Offset& o) { return std::abs(o.yaw) < 1.0 && std::abs(o.elevation) < 1.0; }

struct Answer {
  double contact;         // m from the probe's start; >= its length: clear; < 0: not answered
  std::uint32_t blocked;  // bit i: sight target i blocked
};
double length(const ViewProbe& p) { return (p.to - p.from).cast<double>().norm(); }
Answer clear(const ViewProbe& p) { return {length(p), 0u}; }

// The search, its frame, context and settings, and the world that answers its probes.
struct Scene {
  ViewpointSearchSettings settings;
  Frame frame;
  SearchContext context;
  ViewpointSearch search;
  std::function<Answer(const ViewProbe&)> world = clear;
  Pose routine;

  explicit Scene(double distance = 8.0) {
    frame.dt = kDt;
    frame.mode = CamMode::ThirdPerson;
    frame.player = frame.previousPlayer = kFocus;
    context.baseHeadingDeg = 180.0;
    context.baseElevationDeg = 30.0;
    context.userDistance = distance;
    context.subject = subjectAt(kFocus, SubjectSettings{});
    context.camera = kFocus + along(180, 30) * distance;  // at the user's viewpoint
    routine = Pose{context.camera, 0.0, -30.0};
  }
  // One update: the world answers the last published probes, the search steers, then publishes.
  Pose step() {
    for (int i = 0; i < search.probeCount(); ++i) {
      const Answer a = world(search.probe(i));
      if (a.contact >= 0.0) search.report(i, a.contact, a.blocked);
    }
    const Pose pose = search.steer(frame, context, routine, settings);
    search.publish(true, frame, context, settings);
    return pose;
  }
  void steps(int n) {
    for (int i = 0; i < n; ++i) step();
  }
};

void expectNear(const Eigen::Vector3f& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}
void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

// ---- the candidate table ----

// 6 on the user's heading (0, +15, +30, +50, -15, -30), 9 swung at the user's elevation (+-30,
// +-60, +-90, +-135, 180), 7 swung and raised (+-45 by 25; +-90, +-135, 180 by 30), 4 swung and
// lowered by 15 (+-45, +-90): 26, the user's own first, every swing mirrored.
TEST(CandidateOffsets, StartWithTheUsersViewpointAndMirrorEverySwing) {
  EXPECT_EQ(kCandidates, 26);
  EXPECT_EQ(kCandidateOffsets[0].yawDeg, 0.0);
  EXPECT_EQ(kCandidateOffsets[0].elevationDeg, 0.0);
  int onHeading = 0, level = 0, raised = 0, lowered = 0;
  for (int i = 0; i < kCandidates; ++i) {
    const CandidateOffset& c = kCandidateOffsets[i];
    EXPECT_GT(c.yawDeg, -180.0);
    EXPECT_LE(c.yawDeg, 180.0);
    for (int j = 0; j < i; ++j) {
      EXPECT_FALSE(kCandidateOffsets[j].yawDeg == c.yawDeg &&
                   kCandidateOffsets[j].elevationDeg == c.elevationDeg)
          << i << " repeats " << j;
    }
    if (c.yawDeg == 0.0) {
      ++onHeading;
      continue;
    }
    (c.elevationDeg == 0.0 ? level : c.elevationDeg > 0.0 ? raised : lowered)++;
    const double mirror = c.yawDeg == 180.0 ? 180.0 : -c.yawDeg;
    EXPECT_TRUE(std::any_of(kCandidateOffsets, kCandidateOffsets + kCandidates, [&](auto& o) {
      return o.yawDeg == mirror && o.elevationDeg == c.elevationDeg;
    })) << i;
  }
  EXPECT_EQ(onHeading, 6);
  EXPECT_EQ(level, 9);
  EXPECT_EQ(raised, 7);
  EXPECT_EQ(lowered, 4);
}

// ---- the probes ----

// The first update publishes probesPerUpdate = 4 candidates, none known yet: the user's (0),
// then the stalest, in table order (1, 2, 3): elevations 30, 45, 60 and 80 on heading 180, 8 m
// from F. Answered, the next update probes the user's again and the next unknown: 4 (30 - 15 =
// 15 deg), 5 (0 deg) and 6 (heading 210, elevation 30: 8 (cos 30 cos 210, sin 30, cos 30 sin
// 210) = (-6, 4, -3.4641)).
TEST(ViewpointSearch, ProbesTheUsersViewpointAndTheStalestCandidates) {
  Scene scene;
  scene.step();
  ASSERT_EQ(scene.search.probeCount(), 4);
  const double elevations[] = {30, 45, 60, 80};
  for (int i = 0; i < 4; ++i) {
    const ViewProbe& p = scene.search.probe(i);
    expectNear(p.from, kFocus, 1e-6);
    expectNear(p.to, kFocus + 8.0 * along(180, elevations[i]), 1e-5);
    EXPECT_FLOAT_EQ(p.radius, 0.3f);
    ASSERT_EQ(p.targetCount, kSightTargets);
    Eigen::Vector3f targets[kSightTargets];  // the subject seen from the candidate
    sightTargets(scene.context.subject, p.to.cast<double>(), targets);
    for (int k = 0; k < kSightTargets; ++k)
      expectNear(p.targets[k], targets[k].cast<double>(), 1e-6);
  }
  expectNear(scene.search.probe(0).to, {-6.92820, 5.2, 0}, 1e-5);
  scene.step();
  ASSERT_EQ(scene.search.probeCount(), 4);
  expectNear(scene.search.probe(0).to, kFocus + 8.0 * along(180, 30), 1e-5);
  expectNear(scene.search.probe(1).to, kFocus + 8.0 * along(180, 15), 1e-5);
  expectNear(scene.search.probe(2).to, kFocus + 8.0 * along(180, 0), 1e-5);
  expectNear(scene.search.probe(3).to, {-6, 5.2, -3.46410}, 1e-5);
}

// Raised from a base elevation of 60, candidate 3 (+50) would be at 110: it is clamped to
// maxElevation, 85; lowered from 0, candidate 5 (-30) to minElevation, -20. (Clamped, two
// candidates may share a direction: the memory then answers both with one probe.)
TEST(ViewpointSearch, ClampsCandidateElevationsToTheSettings) {
  Scene high;
  high.context.baseElevationDeg = 60.0;
  high.context.camera = kFocus + along(180, 60) * 8.0;
  high.step();
  expectNear(high.search.probe(3).to, kFocus + 8.0 * along(180, 85), 1e-5);
  Scene low;
  low.context.baseElevationDeg = 0.0;
  low.context.camera = kFocus + along(180, 0) * 8.0;
  low.steps(2);  // 0 and 4 - 6 the second update: candidate 5 its third probe
  expectNear(low.search.probe(1).to, kFocus + 8.0 * along(180, -15), 1e-5);
  expectNear(low.search.probe(2).to, kFocus + 8.0 * along(180, -20), 1e-5);
}

// A steep user angle (60 deg) in third person (loweredFromDeg 30): the lowered candidates go down
// from 30 deg, candidate 4 (0, -15) to 15 deg and candidate 5 (0, -30) level, so under a low
// ceiling there are level lines to try; with no bound (isometric keeps its angle) 45 and 30 deg.
TEST(ViewpointSearch, LowersASteepUserAngleFromAtMostTheBound) {
  for (const double bound : {30.0, 90.0}) {
    Scene steep;
    steep.context.baseElevationDeg = 60.0;
    steep.context.loweredFromDeg = bound;
    steep.context.camera = kFocus + along(180, 60) * 8.0;
    steep.steps(2);  // the second update probes 0 and 4 - 6
    const double from = std::min(60.0, bound);
    expectNear(steep.search.probe(1).to, kFocus + 8.0 * along(180, from - 15.0), 1e-5);
    expectNear(steep.search.probe(2).to, kFocus + 8.0 * along(180, from - 30.0), 1e-5);
    expectNear(steep.search.probe(3).to, kFocus + 8.0 * along(210, 60.0), 1e-5);  // not lowered
  }
}

TEST(ViewpointSearch, PublishesNothingWhenDisabledOrInFirstPerson) {
  Scene scene;
  scene.step();
  EXPECT_TRUE(scene.search.status().active);
  scene.search.publish(false, scene.frame, scene.context, scene.settings);
  EXPECT_EQ(scene.search.probeCount(), 0);
  Frame firstPerson = scene.frame;
  firstPerson.mode = CamMode::FirstPerson;
  scene.search.publish(true, firstPerson, scene.context, scene.settings);
  EXPECT_EQ(scene.search.probeCount(), 0);
}

// The player walks +X at 3 m/s: the path probe runs from the focus 0.6 s ahead, 1.8 m, with no
// sight targets. Its answer, a contact at 1.0 m, stops the predicted focus there: the next
// update (the player 3/64 = 0.046875 m on) probes the candidates from 1.0 - 0.046875 - 0.05
// (kPathBackOff) = 0.903125 m ahead of the focus, the subject moved with it.
TEST(ViewpointSearch, ProbesFromWhereTheFocusWillBeShortOfThePathsContact) {
  Scene scene;
  scene.frame.playerVelocity = {3, 0, 0};
  scene.world = [](const ViewProbe& p) { return p.targetCount == 0 ? Answer{1.0, 0u} : clear(p); };
  scene.step();
  ASSERT_EQ(scene.search.probeCount(), 5);
  const ViewProbe& path = scene.search.probe(0);
  expectNear(path.from, kFocus, 1e-6);
  expectNear(path.to, kFocus + Eigen::Vector3d(1.8, 0, 0), 1e-6);
  EXPECT_EQ(path.targetCount, 0);
  expectNear(scene.search.probe(1).from, kFocus, 1e-6);  // no path answer yet: from the focus

  const Eigen::Vector3d moved = kFocus + Eigen::Vector3d(0.046875, 0, 0);
  scene.frame.previousPlayer = scene.frame.player;
  scene.frame.player = moved;
  scene.context.subject = subjectAt(moved, SubjectSettings{});
  scene.step();
  ASSERT_EQ(scene.search.probeCount(), 5);
  expectNear(scene.search.probe(0).from, moved, 1e-6);
  const Eigen::Vector3d predicted = moved + Eigen::Vector3d(0.903125, 0, 0);
  const ViewProbe& user = scene.search.probe(1);
  expectNear(user.from, predicted, 1e-6);
  expectNear(user.to, predicted + 8.0 * along(180, 30), 1e-5);
  expectNear(user.targets[0], predicted - Eigen::Vector3d(0, 1.2, 0), 1e-6);  // the feet
}

// ---- judging a shot (status().goodShot of the user's viewpoint, the only candidate answered) ----

// Answers only probes in the user's direction, with `contact` and `blocked`; then two updates:
// the first publishes, the second takes the answer.
bool userShotGood(double contact, std::uint32_t blocked, double framingLimit = 0.68) {
  Scene scene;
  scene.context.framingLimit = framingLimit;
  scene.world = [&](const ViewProbe& p) {
    return isUsers(offsetOf(p)) ? Answer{contact, blocked} : Answer{-1.0, 0u};
  };
  scene.steps(2);
  EXPECT_TRUE(scene.search.status().userViewpoint);
  return scene.search.status().goodShot;
}

// Of 7 sight targets 5 seen = 0.714 >= minSeenFraction 0.7 is good, 4 = 0.571 is not.
TEST(ViewpointSearch, AGoodShotSeesTheMinimumFractionOfTheSightTargets) {
  EXPECT_TRUE(userShotGood(8.0, 0u));
  EXPECT_TRUE(userShotGood(8.0, 0b0000011u));
  EXPECT_FALSE(userShotGood(8.0, 0b0000111u));
  EXPECT_TRUE(userShotGood(8.0, 0b0000011u | (1u << 9))) << "bits past targetCount do not count";
}

// Pulled in along the 30 deg line the subject's outline covers 0.4236 picture heights at 4 m,
// 0.6674 at 2.5 m (framed within 0.68) and 0.8294 at 2 m (not).
TEST(ViewpointSearch, AGoodShotFramesTheSubjectWithinTheFramingLimit) {
  EXPECT_TRUE(userShotGood(4.0, 0u));
  EXPECT_TRUE(userShotGood(2.5, 0u));
  EXPECT_FALSE(userShotGood(2.0, 0u));
  EXPECT_TRUE(userShotGood(2.0, 0u, 0.83));
}

// With any framing allowed: 0.6 m along the line the eye is at (-0.5196, 1.5, 0), 0.522 m from
// the capsule's axis (its top at y 1.45): inside 0.35 + 0.138 + 0.1 (kInsideMargin) = 0.588; at
// 0.7 m, (-0.6062, 1.55, 0), 0.614 m: outside.
TEST(ViewpointSearch, AGoodShotIsNotInsideTheSubject) {
  EXPECT_FALSE(userShotGood(0.6, 0u, 100.0));
  EXPECT_TRUE(userShotGood(0.7, 0u, 100.0));
}

// The line of sight's desired sweep found the line to the arrived-at planned viewpoint free for
// only 2 m: the shot is bad whatever the probes said.
TEST(ViewpointSearch, AnArrivedAtViewpointWhoseLineIsBlockedNowIsBad) {
  Scene scene;
  scene.steps(2);
  EXPECT_TRUE(scene.search.status().goodShot);
  scene.context.plannedFree = 2.0;
  scene.step();
  EXPECT_FALSE(scene.search.status().goodShot);
}

// ---- the cost ----
//
// With the planned viewpoint at the user's (180, 30), a candidate clear to 8 m and fully seen
// costs yawCost |yaw| / 90 + elevationCost |elevation| / 45 + travelCost (1 - cos angle):
//   candidate 1 (0, +15):  elevationCost / 3 + 0.3 (1 - cos 15) = elevationCost / 3 + 0.010222
//   candidate 6 (+30, 0):  1 x 30 / 90 + 0.3 (1 - (cos^2 30 cos 30 + sin^2 30)) = 0.333333 +
//                          0.3 (1 - 0.899519) = 0.363478 (candidate 7, -30, the same)
//   candidate 2 (0, +30):  2 elevationCost / 3 + 0.3 (1 - cos 30) = 2 elevationCost / 3 + 0.040192
// The test world hides three sight targets (4 of 7 seen: bad, +10) from below the user's
// elevation, so the lowered candidates never compete.

// The world: the user's direction answered by `user`, below it three targets blocked, others clear.
Scene costScene(std::function<Answer(const ViewProbe&)> user, double distance = 8.0) {
  Scene scene(distance);
  scene.world = [user](const ViewProbe& p) {
    const Offset o = offsetOf(p);
    if (isUsers(o)) return user(p);
    if (o.elevation < -1.0) return Answer{length(p), 0b0000111u};
    return clear(p);
  };
  return scene;
}

// Every candidate is answered (26 in 1 + 3 a update: 10 updates) while the user's viewpoint is
// clear; then it is answered `contact` with the test's world, and one update chooses.
ViewpointStatus chosenAfter(Scene& scene, bool& bad, int updates = 12) {
  scene.steps(updates);
  EXPECT_TRUE(scene.search.status().userViewpoint);
  bad = true;
  scene.step();
  return scene.search.status();
}

// The user's viewpoint blocked at 2 m (bad: 10 + its pull-in). elevationCost 1.05: candidate 1
// costs 0.35 + 0.010222 = 0.360222 < 0.363478; at 1.07, 0.356667 + 0.010222 = 0.366889 >
// 0.363478: a swing of 30 deg wins.
TEST(ViewpointSearchCost, WeighsHeadingElevationAndTravelAsWorkedByHand) {
  for (const double elevationCost : {1.05, 1.07}) {
    bool bad = false;
    Scene scene = costScene([&](const ViewProbe& p) { return bad ? Answer{2.0, 0u} : clear(p); });
    scene.settings.elevationCost = static_cast<float>(elevationCost);
    const ViewpointStatus s = chosenAfter(scene, bad);
    EXPECT_FALSE(s.userViewpoint);
    if (elevationCost < 1.06) {
      EXPECT_NEAR(s.yawOffsetDeg, 0.0f, 1e-4f);
      EXPECT_NEAR(s.elevationOffsetDeg, 15.0f, 1e-4f);
    } else {
      EXPECT_NEAR(std::abs(s.yawOffsetDeg), 30.0f, 1e-4f);
      EXPECT_NEAR(s.elevationOffsetDeg, 0.0f, 1e-4f);
    }
  }
}

// Candidate 1's view with one of 7 targets blocked (6/7 seen, still good) costs 0.210222 + 1/7 =
// 0.353079 < 0.363478 and is chosen; with two (5/7) 0.210222 + 2/7 = 0.495937: the 30 deg swing.
TEST(ViewpointSearchCost, CountsTheBlockedFractionOfTheSightTargets) {
  for (const std::uint32_t blocked : {0b1u, 0b11u}) {
    bool bad = false;
    Scene scene = costScene([&](const ViewProbe& p) { return bad ? Answer{2.0, 0u} : clear(p); });
    auto world = scene.world;
    scene.world = [world, blocked](const ViewProbe& p) {
      const Offset o = offsetOf(p);
      if (std::abs(o.yaw) < 1.0 && std::abs(o.elevation - 15.0) < 1.0) {
        return Answer{length(p), blocked};
      }
      return world(p);
    };
    const ViewpointStatus s = chosenAfter(scene, bad);
    EXPECT_FALSE(s.userViewpoint);
    EXPECT_NEAR(std::abs(s.yawOffsetDeg), blocked == 0b1u ? 0.0f : 30.0f, 1e-4f) << blocked;
  }
}

// The user's viewpoint pulled in to f m, still good: its cost pullInCost ((1 - f/8) + 0.2 (1 -
// f/8)) = 1.8 (1 - f/8), less switchMargin 0.15 (it is good), against candidate 1's 0.210222 (the
// default elevationCost 0.6: 0.2 + 0.010222). f = 6.3: 0.3825 - 0.15 = 0.2325 > 0.210222, the
// camera swings up; f = 6.5: 0.3375 - 0.15 = 0.1875 < 0.210222, it stays (crossing at f = 6.399).
TEST(ViewpointSearchCost, PullingInCostsItsDistanceLostBeyondTheSwitchMargin) {
  for (const double free : {6.3, 6.5}) {
    bool bad = false;
    Scene scene = costScene([&](const ViewProbe& p) { return bad ? Answer{free, 0u} : clear(p); });
    const ViewpointStatus s = chosenAfter(scene, bad);
    EXPECT_EQ(s.userViewpoint, free > 6.4) << free;
    EXPECT_TRUE(s.goodShot);
  }
}

// At a user distance of 20 m the pull-in counts below a comfortable 10 m (kComfortable): pulled
// in to 10 m costs only the shortened share, 1.5 x 0.2 x (1 - 10/20) = 0.15, no more than the
// switch margin; to 9 m, 1.5 ((1 - 9/10) + 0.2 (1 - 9/20)) = 0.315. With elevationCost 0
// candidate 1 costs its travel, 0.010222: kept at 10 m (0.15 - 0.15 = 0 < 0.010222), left at 9 m
// (0.165 > 0.010222).
TEST(ViewpointSearchCost, PullingInCostsLittleDownToAComfortableDistance) {
  for (const double free : {9.0, 10.0}) {
    bool bad = false;
    Scene scene = costScene(
        [&](const ViewProbe& p) {
          return bad ? Answer{free, 0u} : clear(p);
        },
        20.0);
    scene.settings.elevationCost = 0.0f;
    const ViewpointStatus s = chosenAfter(scene, bad);
    EXPECT_EQ(s.userViewpoint, free > 9.5) << free;
  }
}

// ---- the planned viewpoint ----

// The player turns 11 deg an update for three updates: the user's candidate keeps finding its
// last answer (11 deg of heading at 30 deg elevation: acos(cos^2 30 cos 11 + sin^2 30) = 9.52 deg,
// within kMatchCos's 10), and the planned viewpoint, locked to it, follows exactly. After the turn,
// along(213, 30) x 8; the camera looks back along it: yaw 33, pitch -30.
TEST(ViewpointSearch, FollowsTheUsersOwnViewpointExactly) {
  Scene scene;
  const Pose first = scene.step();
  expectNear(first.position, {-6.928203, 5.2, 0}, 1e-6);
  EXPECT_NEAR(first.yawDeg, 0.0, 1e-9);
  EXPECT_NEAR(first.pitchDeg, -30.0, 1e-9);
  Pose turned;
  for (int i = 1; i <= 3; ++i) {
    scene.context.baseHeadingDeg = 180.0 + 11.0 * i;
    scene.context.routineYawDeg = 11.0 * i;
    turned = scene.step();
    expectNear(turned.position, kFocus + 8.0 * along(180.0 + 11.0 * i, 30), 1e-9);
    EXPECT_FALSE(scene.search.swinging()) << i;
    EXPECT_TRUE(scene.search.status().userViewpoint) << i;
  }
  expectNear(turned.position, {-5.8104801, 5.2, -3.7733699}, 1e-6);
  EXPECT_NEAR(turned.yawDeg, 33.0, 1e-9);
  EXPECT_NEAR(turned.pitchDeg, -30.0, 1e-9);
  EXPECT_NEAR(scene.search.status().distance, 8.0f, 1e-5f);
}

// The user's 1.75 m from 85 deg, the framing limit 1.02 times that shot (0.514302 picture
// heights: 0.68 stays the limit). From 55 deg the subject covers 0.731650 picture heights at
// 1.75 m (shot model): too big. The lowered candidate (0, -30) stands back to its reach, the
// first estimate 1.75 x 0.731650 / 0.68 x 1.01 = 1.901751 m, where it covers 0.674792: framed.
Scene closeUserScene() {
  Scene scene(1.75);
  scene.context.baseElevationDeg = 85.0;
  scene.context.camera = kFocus + along(180, 85) * 1.75;
  scene.routine = Pose{scene.context.camera, 0.0, -85.0};
  const double open = openShotHeight(scene.context.subject, 1.75, 85.0, scene.context.lens);
  EXPECT_NEAR(open, 0.514302, 1e-6);
  scene.context.framingLimit = std::max(0.68, 1.02 * open);
  return scene;
}

// Nothing in the way: the user's own close shot is kept, at the user's distance.
TEST(ViewpointSearch, KeepsTheUsersCloseShotWhereItIsFree) {
  Scene scene = closeUserScene();
  Pose pose;
  for (int i = 0; i < 100; ++i) pose = scene.step();
  EXPECT_TRUE(scene.search.status().userViewpoint);
  expectNear(pose.position, kFocus + along(180, 85) * 1.75, 1e-5);
}

// The player under a table: every line above 60 deg blocked 0.86 m out (the line of sight's
// desired sweep says so of the planned line too), the lower ones clear. The search swings to
// 55 deg and stands back to 1.901751 m there (above). Before, a candidate's probe reached only
// the user's 1.75 m, from where no clear one framed the subject: the camera stayed under the
// table, 0.86 m from the focus.
TEST(ViewpointSearch, ACloseUserDistanceTooBigFromAnotherBearingStandsBackToItsReach) {
  Scene scene = closeUserScene();
  EXPECT_NEAR(
      screenHeightFrom(scene.context.subject, kFocus + along(180, 55) * 1.75, scene.context.lens),
      0.731650, 1e-6);
  scene.world = [](const ViewProbe& p) {
    const Eigen::Vector3d d = (p.to - p.from).cast<double>().normalized();
    return std::asin(d.y()) > 60.0 * kDeg ? Answer{0.86, 0u} : clear(p);
  };
  Pose pose = scene.routine;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d u = (pose.position.cast<double>() - kFocus).normalized();
    scene.context.plannedFree = std::asin(u.y()) > 60.0 * kDeg ? 0.86 : 1e30;
    pose = scene.step();
  }
  const ViewpointStatus s = scene.search.status();
  EXPECT_FALSE(s.userViewpoint);
  EXPECT_TRUE(s.goodShot);
  EXPECT_NEAR(s.elevationDeg, 55.0f, 1e-4f);
  EXPECT_NEAR(s.distance, 1.901751f, 1e-5f);
  expectNear(pose.position, kFocus + along(180, 55) * 1.901751, 1e-5);
  EXPECT_NEAR(
      screenHeightFrom(scene.context.subject, pose.position.cast<double>(), scene.context.lens),
      0.674792, 1e-5);
}

// In open space, 30 updates settled, then the base heading jumps 12 deg in one update: the user's
// new direction (10.4 deg from its last answer, so without one) is kept, as it is after smaller
// turns, not left for an answered candidate (it was, for 19 updates).
TEST(ViewpointSearch, KeepsTheUsersViewpointThroughAFastTurn) {
  Scene scene;
  scene.steps(30);
  ASSERT_TRUE(scene.search.status().userViewpoint);
  scene.context.baseHeadingDeg = 192.0;
  scene.context.routineYawDeg = 12.0;
  for (int i = 0; i < 20; ++i) {
    const Pose p = scene.step();
    EXPECT_TRUE(scene.search.status().userViewpoint) << i;
    expectNear(p.position, kFocus + 8.0 * along(192.0, 30), 1e-9);
  }
}

// The user's viewpoint blocked at 2 m from the start: the second update knows candidates 0 - 3
// and chooses 1 (0.210222, against 0.440192 for 2 and 0.6 x 50/45 + 0.3 (1 - cos 50) = 0.773831
// for 3). The swing to it starts at rest with swingAcceleration 1000 deg/s^2: 15.625 deg/s after
// 1/64 s, 0.244140625 deg; then 31.25 deg/s, 0.48828125 deg more. The lead probe looks 12 deg
// (kLeadAngle) along the way from the focus: at 30.244140625 + 12 = 42.244140625.
TEST(ViewpointSearch, SwingsToTheChosenViewpointAtABoundedAccelerationLedByAProbe) {
  Scene scene;
  scene.world = [](const ViewProbe& p) {
    return isUsers(offsetOf(p)) ? Answer{2.0, 0u} : clear(p);
  };
  scene.step();
  const Pose first = scene.step();
  const ViewpointStatus s = scene.search.status();
  EXPECT_FALSE(s.userViewpoint);
  EXPECT_NEAR(s.elevationOffsetDeg, 15.0f, 1e-5f);
  EXPECT_NEAR(s.elevationDeg, 45.0f, 1e-5f);
  EXPECT_TRUE(scene.search.swinging());
  expectNear(first.position, kFocus + 8.0 * along(180, 30.244140625), 1e-9);
  EXPECT_NEAR(first.pitchDeg, -30.244140625, 1e-9);
  // the lead probe first, then the target, the user's, and the two stalest (4, 5)
  ASSERT_EQ(scene.search.probeCount(), 5);
  expectNear(scene.search.probe(0).to, kFocus + 8.0 * along(180, 42.244140625), 1e-5);
  EXPECT_EQ(scene.search.probe(0).targetCount, kSightTargets);
  expectNear(scene.search.probe(1).to, kFocus + 8.0 * along(180, 45), 1e-5);
  expectNear(scene.search.probe(2).to, kFocus + 8.0 * along(180, 30), 1e-5);
  const Pose second = scene.step();
  expectNear(second.position, kFocus + 8.0 * along(180, 30.732421875), 1e-9);
  // arrived, it stays there (not locked: an alternative keeps its bearing) and is good
  scene.steps(200);
  EXPECT_FALSE(scene.search.swinging());
  EXPECT_TRUE(scene.search.status().goodShot);
  const Pose there = scene.step();
  expectNear(there.position, kFocus + 8.0 * along(180, 45), 1e-9);
}

// Back from candidate 1 (arrived at 45 deg) once the user's viewpoint is clear again: only after
// it has been good for returnDelay 0.3 s, i.e. on the 20th update (20/64 = 0.3125 s; 19/64 =
// 0.297 s is short of it). Then its cost, 0.3 (1 - cos 15) = 0.010222 of travel, is below
// candidate 1's 0.2 less the margin 0.15.
TEST(ViewpointSearch, ReturnsToTheUsersViewpointOnceItHasStayedGood) {
  bool blocked = true;
  Scene scene;
  scene.world = [&](const ViewProbe& p) {
    return blocked && isUsers(offsetOf(p)) ? Answer{2.0, 0u} : clear(p);
  };
  scene.steps(200);
  ASSERT_FALSE(scene.search.status().userViewpoint);
  ASSERT_FALSE(scene.search.swinging());
  blocked = false;
  scene.steps(19);
  EXPECT_FALSE(scene.search.status().userViewpoint);
  scene.step();
  EXPECT_TRUE(scene.search.status().userViewpoint);
}

// The user's viewpoint blocked, everything on its left (negative yaw) blocked, and a low pillar
// between it and candidate 6 (heading 210): with elevationCost 5 candidate 6 is chosen. Its first
// step, 0.244140625 deg of arc, moves the heading by 30 x 0.244140625 / (30 cos 30) = 0.281910 deg
// (a heading's arc counts at cos elevation). Its lead probe, 12 deg on (heading ~194), meets the
// pillar: the swing waits, and after kDirectPatience 0.15 s (the 10th update: 10/64 = 0.156 s)
// takes the way over the top: up at its heading to maxElevation 85, across, down to candidate 6.
TEST(ViewpointSearch, WaitsAtABlockedWayThenGoesOverTheTop) {
  bool flipped = false;
  Scene scene;
  scene.settings.elevationCost = 5.0f;
  scene.world = [&](const ViewProbe& p) {
    const Offset o = offsetOf(p);
    const bool user = isUsers(o), left = o.yaw < -1.0;
    const bool pillar = o.yaw > 1.0 && o.yaw < 29.0 && o.elevation < 5.0;
    return (flipped && user) || left || pillar ? Answer{2.0, 0u} : clear(p);
  };
  scene.steps(12);
  flipped = true;
  const Pose start = scene.step();
  ASSERT_NEAR(scene.search.status().yawOffsetDeg, 30.0f, 1e-4f);
  const double heading = 180.0 + 30.0 * 0.244140625 / (30.0 * std::cos(30.0 * kDeg));
  expectNear(start.position, kFocus + 8.0 * along(heading, 30.0), 1e-9);
  for (int i = 1; i <= 10; ++i) {
    const Pose waiting = scene.step();
    expectNear(waiting.position, start.position, 1e-12);
  }
  const Pose rising = scene.step();  // from rest again, up at the same heading
  expectNear(rising.position, kFocus + 8.0 * along(heading, 30.244140625), 1e-9);
  double highest = 0.0;
  for (int i = 0; i < 400; ++i) {
    const Pose p = scene.step();
    highest = std::max(highest, std::asin((p.position - kFocus).normalized().y()) / kDeg);
  }
  EXPECT_GT(highest, 84.9);
  EXPECT_FALSE(scene.search.swinging());
  expectNear(scene.step().position, kFocus + 8.0 * along(210, 30), 1e-9);
}

// ---- out of and into first person ----

// The camera starts 0.3 m above the focus (in the head): it leaves on a smootherstep path over
// exitTime 0.2 s towards the user's heading at min(8, kExitReach 4) m, followed exactly, raised to
// kExitElevation 70 deg (seen from above the subject is framed nearer), the planned viewpoint
// swinging down to the user's 30 deg meanwhile: 1000 deg/s^2 x 1/64 s more rate each update,
// 0.244140625 k deg in the k-th (at most 150 deg/s: 2.34375 deg from the 10th).
// After 1/64 s: x = 0.078125 (exitTime is the float 0.2f: to 1e-9), 10x^3 - 15x^4 + 6x^5 =
// 0.0042270, the bearing 69.755859375 deg; the offset (0, 0.3, 0) + (4 along(180, 69.755859) -
// (0, 0.3, 0)) k = (-0.0058506, 0.3145956, 0). The 13th update (0.203 s) ends it at
// F + 4 along(180, 49.638671875) = F + (-2.5904230, 3.0479023, 0) (70 - 0.244140625 x 45 -
// 2.34375 x 4); then the distance blends from 4 to 8 by smootherstep over modeBlendTime 0.8 s:
// 0.5 s on, x = 0.625, 10x^3 - 15x^4 + 6x^5 = 0.7247925: 6.899170 m.
TEST(ViewpointSearch, LeavesFirstPersonOnASmootherstepPathThenBlendsTheDistance) {
  Scene scene;
  scene.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  const Pose first = scene.step();
  EXPECT_TRUE(scene.search.exiting());
  expectNear(first.position, kFocus + Eigen::Vector3d(-0.0058506, 0.3145956, 0), 1e-7);
  expectNear(scene.search.exitEnd(), kFocus + 4.0 * along(180, 69.755859375), 1e-9);
  Body body;  // the keep-out leaves the way out alone
  body.position = first.position;
  Eigen::Vector3d out;
  EXPECT_FALSE(scene.search.keepOut(body, scene.frame, scene.context, 8.0, out));
  scene.steps(11);
  EXPECT_TRUE(scene.search.exiting());
  const Pose end = scene.step();
  EXPECT_FALSE(scene.search.exiting());
  expectNear(end.position, kFocus + Eigen::Vector3d(-2.5904230, 3.0479023, 0), 1e-7);
  scene.steps(31);
  const Pose blending = scene.step();
  // (modeBlendTime is the float 0.8f: x is 0.625 to 1e-8)
  EXPECT_NEAR((blending.position - kFocus).norm(), 4.0 + 4.0 * 0.72479248046875, 1e-6);
  scene.steps(20);  // 53/64 s > 0.8 s
  EXPECT_NEAR((scene.step().position - kFocus).norm(), 8.0, 1e-9);
}

// After first person the way out is taken wherever first person's spring left the camera: here
// 1.4 m behind the focus (a walking player's lag), past the 1 m a start elsewhere needs. Started
// without first person from there, the search blends from the camera's own place instead.
TEST(ViewpointSearch, LeavesFirstPersonFromWhereverTheSpringLeftTheCamera) {
  Scene scene;
  scene.frame.mode = CamMode::FirstPerson;
  scene.routine = Pose{kFocus + Eigen::Vector3d(0, 0.3, 0), 180.0, 0.0};
  scene.step();
  scene.frame.mode = CamMode::ThirdPerson;
  scene.frame.modeChanged = true;
  scene.context.camera = kFocus + Eigen::Vector3d(-1.4, 0.3, 0);
  scene.step();
  EXPECT_TRUE(scene.search.exiting());
  Scene fresh;
  fresh.context.camera = kFocus + Eigen::Vector3d(-1.4, 0.3, 0);
  fresh.step();
  EXPECT_FALSE(fresh.search.exiting());
}

// Something limits the way out's line: the exit ends where the camera is, and the planned
// distance blends on from the camera's own distance.
TEST(ViewpointSearch, AnAbandonedExitBlendsFromTheCamerasDistance) {
  Scene scene;
  scene.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  scene.steps(3);
  ASSERT_TRUE(scene.search.exiting());
  scene.context.camera = kFocus + Eigen::Vector3d(-1.0, 0.8, 0);  // 1.28 m out
  scene.search.abandonExit(scene.context);
  EXPECT_FALSE(scene.search.exiting());
  // the next update's distance: smootherstep(1/64 / 0.8) of the way from 1.2806 to 8
  const double x = (1.0 / 64) / double(0.8f);
  const double k = x * x * x * (10 - 15 * x + 6 * x * x);
  const double from = std::hypot(1.0, 0.8);
  EXPECT_NEAR((scene.step().position - kFocus).norm(), from + (8.0 - from) * k, 1e-9);
}

// The way out's line is blocked too near (the user's own viewpoint: 0.1 m free, and the line of
// sight says so): held after the first update, the way out waits at that update's point,
// (-0.0146429, 0.3071860, 0) from F (first test above), riding with the focus. Update 2 has the
// answers of 0 and of the stalest 1, 2, 3 (raised 15, 30, 50 deg, clear): 1 is the cheapest
// good one (elevation 0.6 x 15/45 = 0.2, travel 0.3 (1 - cos 15) = 0.0102) and becomes the
// target; update 3 judges it good (its line, not yet the planned one, is not the line of
// sight's) and leaves along it: elapsed 1/64 s again, k = 0.0042270 of the way from the waiting
// point to F + 4 along(180, 45).
TEST(ViewpointSearch, AWayOutBlockedTooNearWaitsInTheHeadThenLeavesAlongAGoodLine) {
  Scene scene;
  scene.world = [](const ViewProbe& p) {
    return isUsers(offsetOf(p)) ? Answer{0.1, 0u} : clear(p);
  };
  scene.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  scene.context.plannedFree = 0.1;
  const Pose first = scene.step();
  ASSERT_TRUE(scene.search.exiting());
  EXPECT_TRUE(scene.search.holdExit(scene.settings));
  EXPECT_TRUE(scene.search.holdExit(scene.settings));  // once held, it goes on waiting
  const Pose waiting = scene.step();
  EXPECT_TRUE(scene.search.exiting());
  EXPECT_FALSE(scene.search.exitTurned());
  expectNear(waiting.position, first.position, 1e-12);
  EXPECT_NEAR(scene.search.status().elevationDeg, 45.0f, 1e-4f);  // the new target
  const Pose leaving = scene.step();
  EXPECT_TRUE(scene.search.exitTurned());
  EXPECT_TRUE(scene.search.exiting());
  const Eigen::Vector3d from = first.position - kFocus;
  const double x = (1.0 / 64) / double(0.2f);
  const double k = x * x * x * (10 - 15 * x + 6 * x * x);
  expectNear(leaving.position, kFocus + from + (4.0 * along(180, 45) - from) * k, 1e-9);
  expectNear(scene.search.exitEnd(), kFocus + 4.0 * along(180, 45), 1e-9);
  scene.context.plannedFree = 1e30;  // the new line is clear
  scene.steps(11);
  const Pose end = scene.step();
  EXPECT_FALSE(scene.search.exiting());
  expectNear(end.position, kFocus + 4.0 * along(180, 45), 1e-9);
}

// The camera in the head (0.3 m above F), the line of sight finding the way out's line free for
// 0.1 m: one update, the way out held, then 12 updates of waiting (12/64 s, short of the 0.2 s
// patience).
void waitInTheHead(Scene& scene) {
  scene.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  scene.context.plannedFree = 0.1;
  scene.step();
  ASSERT_TRUE(scene.search.holdExit(scene.settings));
  scene.steps(12);
}

// Every line blocked at 0.1 m: the way out waits exitPatience (0.2 s) in all - 13 updates of
// 1/64 s, the first that reaches 0.2 s - and is then abandoned (no line freer than the blocked
// one by kNotWorse 0.05 m): the spring takes the camera on. Once the path is kExitDistance (1 m)
// out it does not wait: 10 updates in (k = 0.926675), 3.7 m out, holdExit refuses.
TEST(ViewpointSearch, AWayOutWaitsAtMostItsPatienceAndNotOnceItIsOut) {
  Scene scene;
  scene.world = [](const ViewProbe&) { return Answer{0.1, 0u}; };
  waitInTheHead(scene);
  EXPECT_TRUE(scene.search.exiting());
  scene.step();
  EXPECT_FALSE(scene.search.exiting());
  EXPECT_FALSE(scene.search.exitTurned());
  EXPECT_FALSE(scene.search.holdExit(scene.settings));  // nothing to hold

  Scene late;
  late.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  late.steps(10);
  ASSERT_TRUE(late.search.exiting());
  EXPECT_FALSE(late.search.holdExit(late.settings));
  EXPECT_TRUE(late.search.exiting());

  Scene never;  // exitPatience 0: it never waits
  never.settings.exitPatience = 0.0f;
  never.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  never.step();
  EXPECT_FALSE(never.search.holdExit(never.settings));
}

// After the patience the best line there is, when it is freer than the blocked one: here the
// viewpoint raised by 15 deg, 1.5 m free (too near a shot to be good), the others 0.1 m; its
// cost 10 + 0.2 + 1.5 (1 - 1.5/8) (1 + 0.2) + 0.0102 = 11.67 is below the user's own 10 + 1.5
// (1 - 0.1/8) 1.2 = 11.78, so it is the target. The 13th waiting update leaves along it, to
// 1.5 m.
TEST(ViewpointSearch, AfterItsPatienceAWayOutLeavesAlongTheFreestLine) {
  Scene scene;
  scene.world = [](const ViewProbe& p) {
    const Offset o = offsetOf(p);
    return std::abs(o.yaw) < 1.0 && std::abs(o.elevation - 15.0) < 1.0 ? Answer{1.5, 0u}
                                                                       : Answer{0.1, 0u};
  };
  waitInTheHead(scene);
  EXPECT_FALSE(scene.search.exitTurned());
  scene.step();
  EXPECT_TRUE(scene.search.exitTurned());
  EXPECT_TRUE(scene.search.exiting());
  expectNear(scene.search.exitEnd(), kFocus + 1.5 * along(180, 45), 1e-9);
}

// Something limits the way out's line further out than the camera: early on (2 updates: x =
// 2/64 / 0.2 = 0.15625, k = 0.029765) its end comes in from 4 to 2.5 m, the path's point moving
// by 1.5 k = 0.045 m (< 0.05): the way goes on and ends at F + 2.5 along(180, 49.638671875) on
// the 13th update (the planned viewpoint swinging down from 70 deg as in the test above: 51.98 deg
// after 12 updates, 56.67 after 10). Late (10 updates: k = 0.926675) a 2 m end would move it
// by 1.85 m: refused.
TEST(ViewpointSearch, AWayOutLimitedFurtherOutEndsNearerInsteadOfStopping) {
  Scene scene;
  scene.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  scene.steps(2);
  ASSERT_TRUE(scene.search.exiting());
  EXPECT_TRUE(scene.search.shortenExit(scene.context, 2.5));
  scene.steps(10);
  EXPECT_TRUE(scene.search.exiting());
  expectNear(scene.search.exitEnd(), kFocus + 2.5 * along(180, 51.982421875), 1e-9);
  const Pose end = scene.step();
  EXPECT_FALSE(scene.search.exiting());
  expectNear(end.position, kFocus + 2.5 * along(180, 49.638671875), 1e-9);

  Scene late;
  late.context.camera = kFocus + Eigen::Vector3d(0, 0.3, 0);
  late.steps(10);
  ASSERT_TRUE(late.search.exiting());
  EXPECT_FALSE(late.search.shortenExit(late.context, 2.0));
  EXPECT_TRUE(late.search.shortenExit(late.context, 4.5));  // not nearer: nothing to do
  expectNear(late.search.exitEnd(), kFocus + 4.0 * along(180, 56.669921875), 1e-9);
}

// Switched to first person, the camera flies from where it is into the head (the routine's
// position, here F + (0, 0.3, 0)) on a smootherstep path over enterTime 0.8 s; 0.5 s in, k =
// 0.7247925: F + (-6.9282032, 4, 0)(1 - k) + (0, 0.3, 0) k. No probes meanwhile. The flight's
// velocity there (the player still): the way (6.9282032, -3.7, 0) times the slope
// 30 x^2 (1 - x)^2 = 1.6479492 at x = 0.625 over 0.8 s: (14.271659, -7.6217651, 0) m/s.
TEST(ViewpointSearch, EntersFirstPersonOnASmootherstepPath) {
  Scene scene;
  scene.steps(3);
  scene.frame.mode = CamMode::FirstPerson;
  scene.frame.modeChanged = true;
  scene.routine = Pose{kFocus + Eigen::Vector3d(0, 0.3, 0), 15.0, -5.0};
  const Pose first = scene.step();
  EXPECT_TRUE(scene.search.entering());
  EXPECT_EQ(scene.search.probeCount(), 0);
  EXPECT_FALSE(scene.search.status().active);
  EXPECT_DOUBLE_EQ(first.yawDeg, 15.0);
  EXPECT_DOUBLE_EQ(first.pitchDeg, -5.0);
  scene.frame.modeChanged = false;
  scene.steps(30);
  const double k = 0.72479248046875;
  const Eigen::Vector3d from(-6.9282032302755088, 4, 0);
  expectNear(scene.step().position, kFocus + from * (1 - k) + Eigen::Vector3d(0, 0.3, 0) * k,
             1e-6);  // enterTime: the float 0.8f
  expectNear(scene.search.enterVelocity(), Eigen::Vector3d(14.271659, -7.6217651, 0), 1e-5);
  scene.steps(19);
  EXPECT_TRUE(scene.search.entering());
  expectNear(scene.step().position, scene.routine.position, 1e-12);  // 52/64 s: there
  EXPECT_FALSE(scene.search.entering());
}

// ---- the keep-out ----

// Level with the focus the subject's outline is framed within kKeepOutMargin 0.98 x framingLimit
// 0.68 = 0.6664 from 2.954792 m on (screenHeightFrom() there). The keep-out takes the height as
// falling as 1 / r, which errs outwards from close: from 1 m (2.299762 picture heights)
// 2.299762 / 0.6664 = 3.451024 m, from 1.2 m (1.815756) 3.269668 m.
TEST(ViewpointSearchKeepOut, MovesACameraNearerThanAFramedShotOutAlongItsLine) {
  Scene scene;
  scene.step();
  Body body;
  Eigen::Vector3d out;
  const double kept[2][2] = {{1.0, 3.451024}, {1.2, 3.269668}};
  for (const auto& [r, at] : kept) {
    body.position = kFocus + Eigen::Vector3d(-r, 0, 0);
    ASSERT_TRUE(scene.search.keepOut(body, scene.frame, scene.context, 8.0, out)) << r;
    expectNear(out, kFocus + Eigen::Vector3d(-at, 0, 0), 1e-6);
  }
  // never further than the desired position (the line of sight's limit): 2 m
  ASSERT_TRUE(scene.search.keepOut(body, scene.frame, scene.context, 2.0, out));
  expectNear(out, kFocus + Eigen::Vector3d(-2, 0, 0), 1e-12);
  // far enough already
  body.position = kFocus + Eigen::Vector3d(-3, 0, 0);
  EXPECT_FALSE(scene.search.keepOut(body, scene.frame, scene.context, 8.0, out));
  // nearer than the near plane, no height to go by: out of the subject, 0.35 + 0.138 + 0.1 m
  body.position = kFocus + Eigen::Vector3d(-0.05, 0, 0);
  ASSERT_TRUE(scene.search.keepOut(body, scene.frame, scene.context, 8.0, out));
  expectNear(out, kFocus + Eigen::Vector3d(-0.588, 0, 0), 1e-7);  // 0.35f: 1e-8 off
  // at the focus there is no line to move along
  body.position = kFocus;
  EXPECT_FALSE(scene.search.keepOut(body, scene.frame, scene.context, 8.0, out));
}

// From 16 m straight above the focus the outline covers 0.047667 picture heights: as 1 / r it
// is framed from 16 * 0.047667 / (0.98 * 0.68) = 1.144477 m on, but there, the crown 0.54 m
// below the eye, it covers 0.911826 picture heights, over framingLimit 0.68 (from above the head
// nears the eye faster than the focus does). Once more from there: 1.144477 * 0.911826 / 0.68 =
// 1.534653 m, where the outline covers 0.607236: framed. From the side, level, the first
// estimate (2.898223 m, 0.679943 there) is kept: the second (2.898223 * 0.679943 / 0.68) is
// nearer.
TEST(ViewpointSearchKeepOut, FromFurtherOutTheFramedDistanceIsEstimatedOnceMoreFromNearer) {
  Scene scene;
  scene.step();
  const Subject& subject = scene.context.subject;
  const Lens& lens = scene.context.lens;
  const Eigen::Vector3d up(0, 1, 0), side(-1, 0, 0);
  EXPECT_NEAR(screenHeightFrom(subject, kFocus + up * 16.0, lens), 0.047667, 1e-6);
  EXPECT_NEAR(screenHeightFrom(subject, kFocus + up * 1.144477, lens), 0.911826, 1e-6);
  EXPECT_NEAR(scene.search.keptDistance(scene.context, kFocus + up * 16.0), 1.534653, 1e-5);
  EXPECT_LT(screenHeightFrom(subject, kFocus + up * 1.534653, lens), scene.context.framingLimit);
  EXPECT_NEAR(scene.search.keptDistance(scene.context, kFocus + side * 16.0), 2.898223, 1e-5);
  EXPECT_NEAR(screenHeightFrom(subject, kFocus + side * 2.898223, lens), 0.679943, 1e-6);
}

TEST(ViewpointSearchKeepOut, DoesNothingBeforeTheSearchRuns) {
  Scene scene;
  Body body;
  body.position = kFocus + Eigen::Vector3d(-1, 0, 0);
  Eigen::Vector3d out;
  EXPECT_FALSE(scene.search.keepOut(body, scene.frame, scene.context, 8.0, out));
}

// From 1 m out to 2.896243 m, with rescueSpeed 12 m/s and keepOutAcceleration 200 m/s^2 at 64
// Hz. The camera comes in at 6 m/s: that update's 6/64 = 0.09375 m go back at once, plus the
// ramp's 3.125 m/s x 1/64 = 0.048828125 m: x = -1.142578125, the inward velocity gone. Then 6.25,
// 9.375 and 12 m/s: 0.09765625, 0.146484375, 0.1875 m; then 0.1875 a update to -2.51171875 after
// the 9th. From there, 0.38452425 m short (x = 0.38452425 / (3.125 / 64) = 7.875057), it slows
// to arrivingSpeed() = 3.125 (sqrt(2 x + 1/4) - 1/2) = 10.937544 m/s, then 7.812544 and
// 4.687544 m/s (3.125 less each), and the 13th update's step is the 0.018311 m left: there.
TEST(ViewpointSearchKeepOut, MovesOutAtARampedSpeedTakingBackWhatCameInAtOnce) {
  Scene scene;
  scene.step();
  const Eigen::Vector3d out = kFocus + Eigen::Vector3d(-2.896243, 0, 0);
  Body body;
  body.position = kFocus + Eigen::Vector3d(-1, 0, 0);
  body.velocity = {6, 0, 0};
  const double xs[] = {-1.142578125, -1.240234375, -1.38671875, -1.57421875, -1.76171875};
  for (const double x : xs) {
    scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
    EXPECT_NEAR(body.position.x(), x, 1e-12);
    EXPECT_NEAR(body.velocity.norm(), 0.0, 1e-12);
  }
  for (int i = 0; i < 4; ++i) scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  EXPECT_NEAR(body.position.x(), -2.51171875, 1e-12);
  const double slowing[] = {-2.682617878905, -2.80468888281, -2.877931761715};
  for (const double x : slowing) {
    scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
    EXPECT_NEAR(body.position.x(), x, 1e-9);
  }
  scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  expectNear(body.position, out, 1e-12);
}

// A keep-out that ends before the camera is out (the camera left the framed distance some other
// way) leaves no speed behind: after three updates at 3.125, 6.25, 9.375 m/s and an update
// without a keep-out (holdOut), the next way out starts again at 3.125 m/s x 1/64 = 0.048828125
// m; so it does after a reset().
TEST(ViewpointSearchKeepOut, ANewWayOutStartsItsRampFromRest) {
  Scene scene;
  scene.step();
  const Eigen::Vector3d out = kFocus + Eigen::Vector3d(-2.896243, 0, 0);
  Body body;
  body.position = kFocus + Eigen::Vector3d(-1, 0, 0);
  for (int i = 0; i < 3; ++i) scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  EXPECT_NEAR(body.position.x(), -1.0 - 0.048828125 * 6, 1e-12);
  scene.search.holdOut();
  body.position = kFocus + Eigen::Vector3d(-1, 0, 0);
  scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  EXPECT_NEAR(body.position.x(), -1.0 - 0.048828125, 1e-12);
  scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  scene.search.reset();
  scene.step();
  body.position = kFocus + Eigen::Vector3d(-1, 0, 0);
  scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  EXPECT_NEAR(body.position.x(), -1.0 - 0.048828125, 1e-12);
}

// The player walks into the still camera at 3 m/s: relative to it the camera comes in at 3 m/s,
// 3/64 = 0.046875 m taken back plus the ramp's 0.048828125; the camera keeps the player's
// velocity. A camera already moving out keeps its velocity.
TEST(ViewpointSearchKeepOut, ThePlayerWalkingIntoTheCameraCarriesIt) {
  Scene scene;
  scene.step();
  scene.frame.playerVelocity = {-3, 0, 0};
  const Eigen::Vector3d out = kFocus + Eigen::Vector3d(-2.896243, 0, 0);
  Body body;
  body.position = kFocus + Eigen::Vector3d(-1, 0, 0);
  scene.search.moveOut(body, scene.frame, out, 12.0, 200.0);
  EXPECT_NEAR(body.position.x(), -1.0 - 0.046875 - 0.048828125, 1e-12);
  expectNear(body.velocity, {-3, 0, 0}, 1e-12);

  Scene other;
  other.step();
  Body leaving;
  leaving.position = kFocus + Eigen::Vector3d(-1, 0, 0);
  leaving.velocity = {-2, 0, 0};
  other.search.moveOut(leaving, other.frame, out, 12.0, 200.0);
  EXPECT_NEAR(leaving.position.x(), -1.0 - 0.048828125, 1e-12);
  expectNear(leaving.velocity, {-2, 0, 0}, 1e-12);
}

}  // namespace
}  // namespace gamecam::detail
