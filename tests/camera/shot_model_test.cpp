// The camera's shot model with numbers worked by hand: the subject's capsule at the focus, the
// sight targets a view probe asks about, the subject's height in the picture, the open-space
// shot and the inside test. The default subject: radius 0.35 m, 1.8 m tall, focus 1.2 m above
// the feet; the default lens: tan 25 deg = 0.4663077, near plane 0.1 m.
#include "shot_model.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "angles.h"

namespace gamecam::detail {
namespace {

// Feet at the origin: focus (0, 1.2, 0), crown (0, 1.8, 0).
Subject standing() { return subjectAt(Eigen::Vector3d(0, 1.2, 0), SubjectSettings{}); }

void expectNear(const Eigen::Vector3f& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

// Focus (1, 2, 3), focus height 1.2: feet (1, 0.8, 3).
TEST(SubjectAt, PlacesTheCapsulesFeetFocusHeightBelowTheFocus) {
  const Subject s = subjectAt(Eigen::Vector3d(1, 2, 3), SubjectSettings{});
  EXPECT_EQ(s.focus, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(s.feet.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.feet.y(), 0.8, 1e-6);  // 2 - 1.2f
  EXPECT_NEAR(s.feet.z(), 3.0, 1e-12);
  EXPECT_NEAR(s.radius, 0.35, 1e-7);
  EXPECT_NEAR(s.height, 1.8, 1e-6);
}

// A capsule is never shorter than its two hemispheres: radius 1, height 1.5 -> 2.
TEST(SubjectAt, KeepsTheHeightAtLeastTwoRadii) {
  SubjectSettings settings;
  settings.radius = 1.0f;
  settings.height = 1.5f;
  settings.focusHeight = 1.0f;
  EXPECT_DOUBLE_EQ(subjectAt(Eigen::Vector3d(0, 1, 0), settings).height, 2.0);
}

// Seen from (-8, 0.9, 0), level with mid height: mid = (0, 0.9, 0), up x (mid - eye) =
// (0, 1, 0) x (8, 0, 0) = (0, 0, -8), so the silhouette edges lie 0.9 x 0.35 = 0.315 m along
// -Z and +Z. On the axis: feet 0, lower hemisphere's centre 0.35, mid 0.9, upper centre
// 1.8 - 0.35 = 1.45, crown 1.8.
TEST(SightTargets, AreTheFeetAxisCrownAndSilhouetteEdges) {
  Eigen::Vector3f t[kSightTargets];
  sightTargets(standing(), Eigen::Vector3d(-8, 0.9, 0), t);
  expectNear(t[0], {0, 0, 0}, 1e-6);
  expectNear(t[1], {0, 0.35, 0}, 1e-6);
  expectNear(t[2], {0, 0.9, 0}, 1e-6);
  expectNear(t[3], {0, 1.45, 0}, 1e-6);
  expectNear(t[4], {0, 1.8, 0}, 1e-6);
  expectNear(t[5], {0, 0.9, -0.315}, 1e-6);
  expectNear(t[6], {0, 0.9, 0.315}, 1e-6);
}

// From straight above, up x (mid - eye) = 0: the edges lie along X instead.
TEST(SightTargets, TakeTheXAxisAcrossFromStraightAbove) {
  Eigen::Vector3f t[kSightTargets];
  sightTargets(standing(), Eigen::Vector3d(0, 10, 0), t);
  expectNear(t[5], {0.315, 0.9, 0}, 1e-6);
  expectNear(t[6], {-0.315, 0.9, 0}, 1e-6);
}

// Level with the focus at 8 m: forward f = +X, up u = +Y; crown - eye = (8, 0.6, 0), feet - eye
// = (8, -1.2, 0), both 8 m deep: (0.6 + 1.2) / 8 = 0.225 of the tangent plane, over the picture's
// 2 tan 25 = 0.9326154: 0.2412570 picture heights.
// The end spheres (radius 0.35) have their centres 0.85 m below and 0.25 m above the focus; a
// centre y up and w deep spans the tan-heights (y w +- r sqrt(y^2 + w^2 - r^2)) / (w^2 - r^2).
// Level at 8 m: y -0.85 and 0.25, w 8: the lower sphere -0.1504927 .. -0.0624149, the upper
// -0.0125034 .. 0.0751233, so (0.0751233 + 0.1504927) / 0.9326154 = 0.2419174 (feet to crown
// alone: 0.2412570).
TEST(ScreenHeightFrom, IsTheOutlinesExtentOverThePictureHeight) {
  const Lens lens;
  EXPECT_NEAR(screenHeightFrom(standing(), Eigen::Vector3d(-8, 1.2, 0), lens), 0.2419174, 1e-6);
  // at 1 m: -1.4731839 .. 0.6716098, 2.1447937 / 0.9326154 = 2.299762 (feet to crown: 1.930)
  EXPECT_NEAR(screenHeightFrom(standing(), Eigen::Vector3d(-1, 1.2, 0), lens), 2.299762, 1e-6);
  // the heading does not matter: from +Z at 8 m
  EXPECT_NEAR(screenHeightFrom(standing(), Eigen::Vector3d(0, 1.2, 8), lens), 0.2419174, 1e-6);
}

// 30 deg above the focus at 8 m: eye (-8 cos 30, 1.2 + 4, 0); f = (cos 30, -sin 30, 0), u =
// (sin 30, cos 30, 0). The lower centre 8.425 m deep and 0.736122 m down spans -0.1292621 ..
// -0.0457869, the upper 7.875 m deep and 0.216506 m up -0.016958 .. 0.0720525:
// (0.0720525 + 0.1292621) / 0.9326154 = 0.2158603.
TEST(ScreenHeightFrom, ProjectsTheEndSpheresAtTheirOwnDepths) {
  const double c30 = std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(screenHeightFrom(standing(), Eigen::Vector3d(-8 * c30, 5.2, 0), Lens{}), 0.2158603,
              1e-6);
}

// From straight above the feet and crown lie on the line of sight (0 picture heights between
// them) but the head does not vanish: at (0, 10, 0) the upper centre lies 8.55 m deep and spans
// +-0.35 / sqrt(8.55^2 - 0.35^2) = +-0.0409700, so 0.0819400 / 0.9326154 = 0.0878605.
TEST(ScreenHeightFrom, CountsTheHeadFromStraightAbove) {
  EXPECT_NEAR(screenHeightFrom(standing(), Eigen::Vector3d(0, 10, 0), Lens{}), 0.0878605, 1e-6);
}

// At 0.6 m (the spheres 0.25 m in front of the eye, beyond the 0.1 m near plane):
// -3.5912782 .. 1.438749, 5.0300272 / 0.9326154 = 5.393464; at 0.4 m the spheres reach within
// 0.05 m of the eye, inside the near plane: `behind`.
TEST(ScreenHeightFrom, GivesBehindForACloserEyeAndCapsAtIt) {
  const Lens lens;
  EXPECT_NEAR(screenHeightFrom(standing(), Eigen::Vector3d(-0.6, 1.2, 0), lens), 5.393464, 1e-5);
  EXPECT_DOUBLE_EQ(screenHeightFrom(standing(), Eigen::Vector3d(-0.6, 1.2, 0), lens, 5.0), 5.0);
  EXPECT_DOUBLE_EQ(screenHeightFrom(standing(), Eigen::Vector3d(-0.4, 1.2, 0), lens), 9.99);
  EXPECT_DOUBLE_EQ(screenHeightFrom(standing(), Eigen::Vector3d(-0.4, 1.2, 0), lens, 50.0), 50.0)
      << "within the near plane, not just tall";
  EXPECT_DOUBLE_EQ(screenHeightFrom(standing(), Eigen::Vector3d(0, 1.2, 0), lens), 9.99)
      << "at the focus: no direction";
  // a 0.01 m near plane lets the 0.4 m eye see them: -17.203278 .. 5.6181258, 22.821404 /
  // 0.9326154 = 24.47033, below a `behind` of 50
  EXPECT_NEAR(
      screenHeightFrom(standing(), Eigen::Vector3d(-0.4, 1.2, 0), Lens{0.4663077, 0.01}, 50.0),
      24.47033, 1e-4);
}

// The third-person shot in open space: the eye at `distance` and `angle` on the -X side.
TEST(OpenShotHeight, IsTheScreenHeightOfTheThirdPersonShot) {
  EXPECT_NEAR(openShotHeight(standing(), 8.0, 30.0, Lens{}), 0.2158603, 1e-6);  // as above
  EXPECT_NEAR(openShotHeight(standing(), 8.0, 0.0, Lens{}), 0.2419174, 1e-6);
  // a 60 deg lens (tan 30 = 0.5773503): 0.225616 / 1.1547005 = 0.1953891
  EXPECT_NEAR(openShotHeight(standing(), 8.0, 0.0, Lens{0.5773503, 0.1}), 0.1953891, 1e-6);
}

// The axis runs from y 0.35 to 1.45 (the hemispheres' centres). (0.4, 1, 0) is 0.4 m from it:
// inside 0.35 + 0.138 = 0.488, outside 0.35. (0, 2, 0) is 0.55 m above the upper centre: outside
// 0.488, inside 0.35 + 0.25 = 0.6.
TEST(InsideSubject, TestsTheCapsuleGrownByTheNearSphere) {
  const Subject s = standing();
  EXPECT_TRUE(insideSubject(s, Eigen::Vector3d(0.4, 1.0, 0), 0.138));
  EXPECT_FALSE(insideSubject(s, Eigen::Vector3d(0.4, 1.0, 0), 0.0));
  EXPECT_FALSE(insideSubject(s, Eigen::Vector3d(0, 2.0, 0), 0.138));
  EXPECT_TRUE(insideSubject(s, Eigen::Vector3d(0, 2.0, 0), 0.25));
  // below the feet: (0, -0.1, 0.3) is hypot(0.45, 0.3) = 0.541 from the lower centre
  EXPECT_FALSE(insideSubject(s, Eigen::Vector3d(0, -0.1, 0.3), 0.138));
  EXPECT_TRUE(insideSubject(s, Eigen::Vector3d(0, -0.1, 0.3), 0.2));
  // the capsule stands where the subject does: at feet (5, 0, 5), (5.4, 1, 5) is inside
  const Subject there = subjectAt(Eigen::Vector3d(5, 1.2, 5), SubjectSettings{});
  EXPECT_TRUE(insideSubject(there, Eigen::Vector3d(5.4, 1.0, 5), 0.138));
  EXPECT_FALSE(insideSubject(there, Eigen::Vector3d(0.4, 1.0, 0), 0.138));
}

// The end spheres' centres 0.25 m and 0.85 m from the focus, K = 2 tan 25 deg x 0.68 = 0.63418:
// with T(z) = (z (d - z) + 0.35 (d + z)) / ((d - z)^2 - 0.35^2), T(0.85) + T(0.25) = K at
// d = 3.93729 m (0.456989 + 0.177189; one sphere's width, 0.7 (d + 0.85) / ((d - 0.85)^2 -
// 0.1225) = 0.3562, is less; the capsule's grown reach, 0.85 + 0.35 + 0.238 m, is nearer).
TEST(SurelyFramedFrom, IsWhereTheBoundOnTheExtentMeetsTheLimit) {
  EXPECT_NEAR(surelyFramedFrom(standing(), Lens{}, 0.68, 0.238), 3.93729, 1e-4);
}

// From there on, in any direction and far from the origin, the two tests it stands for agree:
// outside the grown capsule, framed within the limit.
TEST(SurelyFramedFrom, ProvesEveryEyeBeyondItOutsideAndFramed) {
  unsigned seed = 1;
  const auto random = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / 16777216.0;
  };
  for (const double limit : {0.2, 0.68, 1.5, 9.0}) {
    for (const double far : {0.0, 1e3, 1e5}) {
      const Subject s = subjectAt(Eigen::Vector3d(far, 1.2 + far, -far), SubjectSettings{});
      const double from = surelyFramedFrom(s, Lens{}, limit, 0.238);
      ASSERT_TRUE(std::isfinite(from));
      for (int i = 0; i < 2000; ++i) {
        const double heading = 2.0 * kPi * random(), elevation = kPi * (random() - 0.5);
        const Eigen::Vector3d u(std::cos(elevation) * std::cos(heading), std::sin(elevation),
                                std::cos(elevation) * std::sin(heading));
        const double d = i % 4 == 0 ? from : from * (1.0 + 3.0 * random());
        const Eigen::Vector3d eye = s.focus + u * d;
        EXPECT_FALSE(insideSubject(s, eye, 0.238)) << d;
        EXPECT_LE(screenHeightFrom(s, eye, Lens{}), limit) << d;
      }
    }
  }
}

// The memo gives surelyFramedFrom()'s values to the bit while the subject moves, its proportions
// and the limit change and change back.
TEST(SurelyFramed, GivesSurelyFramedFromsValues) {
  SurelyFramed memo;
  const double limits[] = {0.68, 0.68, 0.9, 0.68, 0.0, 0.68};
  for (int i = 0; i < 6; ++i) {
    SubjectSettings settings;
    settings.height = i == 3 ? 2.4f : 1.8f;
    const Subject s = subjectAt(Eigen::Vector3d(0.37 * i, 1.2 + 0.11 * i, -5.0 * i), settings);
    EXPECT_EQ(memo.from(s, Lens{}, limits[i], 0.238), surelyFramedFrom(s, Lens{}, limits[i], 0.238))
        << i;
  }
}

// No limit to frame within proves nothing.
TEST(SurelyFramedFrom, IsInfiniteForNoLimit) {
  EXPECT_EQ(surelyFramedFrom(standing(), Lens{}, 0.0, 0.238),
            std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace gamecam::detail
