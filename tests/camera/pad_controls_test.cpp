// The camera's pad controls (appendix A.2.5): rates per second, not per frame,
// so 30 Hz and 144 Hz give the same angle and zoom; clamps at the limits.
#include "pad_controls.h"

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

using test::headingVector;

struct RateCase {
  int hz;
};

class PadControlRates : public ::testing::TestWithParam<int> {};

// Right stick y = +1 for 1 s lowers the angle by 78 deg: 30 -> -48.
TEST_P(PadControlRates, TpcAngleMoves78DegreesPerSecondOfFullStick) {
  const int hz = GetParam();
  GameCamera camera;
  camera.setTpcAngle(30.0f);
  PadInput pad;
  camera.update(1.0f / hz, {0, 0, 0}, headingVector(0), PadInput{});  // first update
  pad.rightStick = {0.0f, 1.0f};
  test::hold(camera, hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_NEAR(camera.tpcAngle(), -48.0f, 1e-3f);
  pad.rightStick = {0.0f, -0.5f};  // half stick up for 1 s raises it by 39
  test::hold(camera, hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_NEAR(camera.tpcAngle(), -9.0f, 1e-3f);
}

TEST_P(PadControlRates, TpcAngleClampsAtPlusMinus85) {
  const int hz = GetParam();
  GameCamera camera;
  PadInput pad;
  pad.rightStick = {0.0f, -1.0f};
  test::hold(camera, 2 * hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_FLOAT_EQ(camera.tpcAngle(), 85.0f);
  pad.rightStick = {0.0f, 1.0f};
  test::hold(camera, 3 * hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_FLOAT_EQ(camera.tpcAngle(), -85.0f);
}

// D-pad down for 1 s zooms out 25 m: 8 -> 33; up for 0.5 s zooms in 12.5 m.
TEST_P(PadControlRates, DpadZoomsTheThirdPersonDistanceAt25MetresPerSecond) {
  const int hz = GetParam();
  GameCamera camera;
  camera.setTpcDistance(8.0f);
  camera.update(1.0f / hz, {0, 0, 0}, headingVector(0), PadInput{});
  PadInput pad;
  pad.dpadDown = true;
  test::hold(camera, hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_NEAR(camera.tpcDistance(), 33.0f, 1e-3f);
  pad.dpadDown = false;
  pad.dpadUp = true;
  test::hold(camera, hz / 2, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_NEAR(camera.tpcDistance(), 33.0f - 25.0f * (hz / 2) / hz, 1e-3f);
}

TEST_P(PadControlRates, ZoomClampsToTheConfiguredRange) {
  const int hz = GetParam();
  GameCamera camera;
  PadInput pad;
  pad.dpadUp = true;
  test::hold(camera, hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_FLOAT_EQ(camera.tpcDistance(), camera.settings().tpcDistanceMin);
  pad.dpadUp = false;
  pad.dpadDown = true;
  test::hold(camera, 5 * hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_FLOAT_EQ(camera.tpcDistance(), camera.settings().tpcDistanceMax);
}

TEST_P(PadControlRates, DpadZoomsTheIsometricDistanceToo) {
  const int hz = GetParam();
  GameCamera camera;
  camera.setMode(CamMode::Isometric);
  camera.setIcDistance(60.0f);
  camera.update(1.0f / hz, {0, 0, 0}, headingVector(0), PadInput{});
  PadInput pad;
  pad.dpadDown = true;
  test::hold(camera, hz, 1.0f / hz, {0, 0, 0}, headingVector(0), pad);
  EXPECT_NEAR(camera.icDistance(), 85.0f, 1e-3f);
  EXPECT_FLOAT_EQ(camera.tpcDistance(), 8.0f);  // only the active mode's control moves
}

INSTANTIATE_TEST_SUITE_P(At30And144Hz, PadControlRates, ::testing::Values(30, 144));

TEST(PadControls, FirstPersonHasNoControlsOfItsOwn) {
  GameCamera camera;
  camera.setMode(CamMode::FirstPerson);
  PadInput pad;
  pad.rightStick = {0.0f, 1.0f};
  pad.dpadDown = true;
  test::hold(camera, 60, 1.0f / 60, {0, 0, 0}, headingVector(0), pad);
  EXPECT_FLOAT_EQ(camera.tpcAngle(), 30.0f);
  EXPECT_FLOAT_EQ(camera.tpcDistance(), 8.0f);
  EXPECT_FLOAT_EQ(camera.icDistance(), 60.0f);
}

TEST(PadControls, BothDpadDirectionsCancel) {
  EXPECT_DOUBLE_EQ(detail::updatedZoom(8.0, true, true, 25.0, 0.5, 1.0, 100.0), 8.0);
  EXPECT_DOUBLE_EQ(detail::updatedZoom(8.0, false, true, 25.0, 0.5, 1.0, 100.0), 20.5);
  EXPECT_DOUBLE_EQ(detail::updatedTpcAngle(30.0, 0.5, 78.0, 0.1, -85.0, 85.0), 26.1);
}

}  // namespace
}  // namespace gamecam
