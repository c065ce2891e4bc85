// The servo unit's forces (thesis 3.5.1, errata fixed) and the angle helpers
// behind the yaw tie-break.
#include "servo.h"

#include <cmath>

#include <gtest/gtest.h>

#include "angles.h"

namespace gamecam {
namespace {

TEST(ServoUnit, PositionForceIsStiffnessTimesTheError) {
  const Eigen::Vector3d f = detail::positionForce(36.0, {1.0, 2.0, 3.0}, {0.5, 2.0, 5.0});
  EXPECT_DOUBLE_EQ(f.x(), 18.0);
  EXPECT_DOUBLE_EQ(f.y(), 0.0);
  EXPECT_DOUBLE_EQ(f.z(), -72.0);
}

TEST(ServoUnit, PitchForceIsStiffnessTimesTheError) {
  EXPECT_DOUBLE_EQ(detail::pitchForce(36.0, -30.0, 10.0), -1440.0);
}

TEST(ServoUnit, YawForceKeepsTheSignOfALargeLag) {
  // 240 degrees behind a spin: a wrapped error would be -120 and reverse the camera.
  EXPECT_DOUBLE_EQ(detail::yawForce(36.0, 240.0, 0.0), 36.0 * 240.0);
  EXPECT_DOUBLE_EQ(detail::yawForce(36.0, -240.0, 0.0), -36.0 * 240.0);
  // Whole turns are dropped, the sign kept.
  EXPECT_DOUBLE_EQ(detail::yawForce(1.0, 370.0, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(detail::yawForce(1.0, -725.0, 0.0), -5.0);
  EXPECT_DOUBLE_EQ(detail::yawForce(2.0, 10.0, 5.0), 10.0);
}

TEST(ServoUnit, FrictionOfACriticallyDampedSpring) {
  EXPECT_DOUBLE_EQ(detail::frictionFor(36.0, 1.0), 12.0);
  EXPECT_DOUBLE_EQ(detail::frictionFor(100.0, 0.5), 10.0);
}

TEST(Angles, WrapsDifferencesToTheHalfOpenCircle) {
  EXPECT_DOUBLE_EQ(detail::wrap180(190.0), -170.0);
  EXPECT_DOUBLE_EQ(detail::wrap180(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(detail::wrap180(180.0), -180.0);
  EXPECT_DOUBLE_EQ(detail::wrap180(720.0 + 45.0), 45.0);
  EXPECT_DOUBLE_EQ(detail::nearestEquivalent(-179.0, 179.0), 181.0);
  EXPECT_DOUBLE_EQ(detail::nearestEquivalent(10.0, 725.0), 730.0);
  EXPECT_DOUBLE_EQ(detail::dropWholeTurns(-370.0), -10.0);
}

// One turn out it takes no fmod, with fmod's result to the bit.
TEST(Angles, WrapsOneTurnOutAsFmodDoes) {
  const auto byFmod = [](double deg) {
    if (deg >= -180.0 && deg < 180.0) return deg;
    double a = std::fmod(deg + 180.0, 360.0);
    if (a < 0.0) a += 360.0;
    return a - 180.0;
  };
  for (double deg = -900.0; deg <= 900.0; deg += 0.37) {
    for (const double d : {deg, deg + 1e-13, std::nextafter(deg, 0.0), 180.0 + deg * 1e-14}) {
      EXPECT_EQ(std::signbit(detail::wrap180(d)), std::signbit(byFmod(d))) << d;
      EXPECT_EQ(detail::wrap180(d), byFmod(d)) << d;
    }
  }
  for (const double d : {180.0, 540.0, -180.0, -540.0, std::nextafter(540.0, 0.0), 1e9}) {
    EXPECT_EQ(detail::wrap180(d), byFmod(d)) << d;
  }
}

}  // namespace
}  // namespace gamecam
