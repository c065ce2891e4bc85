// The avoidance strategies a game selects: the camera publishes the queries of the selected
// ones only, so a game that answers whatever is published runs exactly those.
#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

using test::headingVector;

GameCamera started(Avoidance strategies) {
  GameCamera camera;
  camera.setAvoidance(strategies);
  camera.update(1.0f / 60, {0, 1, 0}, headingVector(0), PadInput{});
  return camera;
}

TEST(AvoidanceSelection, DefaultsToTheThesisRayAndSphere) {
  const GameCamera camera = started(GameCamera().avoidance());
  EXPECT_EQ(camera.avoidance(), Avoidance::Thesis);
  EXPECT_NEAR(camera.intersectionRay().maxT, 8.0f, 1e-4f);
  EXPECT_FLOAT_EQ(camera.boundingSphere().radius, 0.3f);
  EXPECT_FLOAT_EQ(camera.sphereSweep(SweepKind::Desired).radius, 0.0f);
}

TEST(AvoidanceSelection, PublishesOnlyTheSelectedStrategiesQueries) {
  const GameCamera none = started(Avoidance::None);
  EXPECT_FLOAT_EQ(none.intersectionRay().maxT, 0.0f);
  EXPECT_FLOAT_EQ(none.boundingSphere().radius, 0.0f);
  for (SweepKind k : {SweepKind::Desired, SweepKind::Current, SweepKind::Ahead, SweepKind::Path})
    EXPECT_FLOAT_EQ(none.sphereSweep(k).radius, 0.0f);

  const GameCamera sweeps = started(Avoidance::LineOfSight);
  EXPECT_FLOAT_EQ(sweeps.intersectionRay().maxT, 0.0f);
  EXPECT_FLOAT_EQ(sweeps.boundingSphere().radius, 0.0f);
  EXPECT_FLOAT_EQ(sweeps.sphereSweep(SweepKind::Desired).radius, 0.3f);
  EXPECT_FLOAT_EQ(sweeps.sphereSweep(SweepKind::Current).radius, 0.2f);

  const GameCamera ray = started(Avoidance::Ray);
  EXPECT_GT(ray.intersectionRay().maxT, 0.0f);
  EXPECT_FLOAT_EQ(ray.boundingSphere().radius, 0.0f);
}

TEST(AvoidanceSelection, IgnoresAReportForAStrategyItDoesNotRun) {
  GameCamera camera = started(Avoidance::Sphere);
  camera.setRayCastParameter(4.0f);  // its ray has nothing to test: maxT 0
  camera.update(1.0f / 60, {0, 1, 0}, headingVector(0), PadInput{});
  EXPECT_EQ(camera.diagnostics().ignoredReports, 1u);
  EXPECT_NEAR(camera.desiredPose().position.x(), -6.928f, 1e-3f);  // not pulled in
}

TEST(AvoidanceSelection, RejectsAndCountsUnknownStrategies) {
  GameCamera camera;
  camera.setAvoidance(static_cast<Avoidance>(1u << 20));
  EXPECT_EQ(camera.avoidance(), Avoidance::Thesis);
  EXPECT_EQ(camera.diagnostics().rejectedInputs, 1u);
}

TEST(AvoidanceSelection, CombinesWithTheOrOperator) {
  EXPECT_TRUE(includes(Avoidance::Ray | Avoidance::Sphere, Avoidance::Thesis));
  EXPECT_TRUE(includes(Avoidance::Thesis, Avoidance::Sphere));
  EXPECT_FALSE(includes(Avoidance::Ray, Avoidance::Sphere));
  EXPECT_TRUE(includes(Avoidance::Ray, Avoidance::None));
}

}  // namespace
}  // namespace gamecam
