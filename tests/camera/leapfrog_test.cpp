// Leap-frog with velocity friction (eqs. 3.22-3.30 with the errata fixed):
// v(i+1/2) = v(i-1/2) exp(-c h) + F h, x(i+1) = x(i) + v(i+1/2) h.
#include "leapfrog.h"

#include <cmath>

#include <gtest/gtest.h>

#include "servo.h"

namespace gamecam {
namespace {

// k = 36, c = 12, h = 1/240: exp(-0.05) = 0.951229424500714.
// Step 1 from rest at x = 0 toward 1: F = 36, v = 36/240 = 0.15, x = 0.15/240 = 0.000625.
// Step 2: F = 36 * 0.999375 = 35.9775,
//         v = 0.15 * 0.951229424500714 + 35.9775/240 = 0.292590663675107,
//         x = 0.000625 + v/240 = 0.001844127765313.
TEST(LeapfrogStep, MatchesTwoStepsWorkedByHand) {
  double x = 0.0, v = 0.0;
  const double h = 1.0 / 240.0, decay = std::exp(-12.0 * h);
  EXPECT_NEAR(decay, 0.951229424500714, 1e-15);
  detail::leapfrogStep(x, v, detail::pitchForce(36.0, 1.0, x), decay, h, h);
  EXPECT_NEAR(v, 0.15, 1e-15);
  EXPECT_NEAR(x, 0.000625, 1e-15);
  detail::leapfrogStep(x, v, detail::pitchForce(36.0, 1.0, x), decay, h, h);
  EXPECT_NEAR(v, 0.292590663675107, 1e-14);
  EXPECT_NEAR(x, 0.001844127765313, 1e-14);
}

// The exact impulse: g = (1 - exp(-0.05)) / 12 = 0.004064214624940 s instead of h = 1/240.
// Step 1: v = 36 g = 0.146311726497858, x = v / 240 = 0.000609632193741.
TEST(LeapfrogStep, ExactImpulseMatchesAStepWorkedByHand) {
  const double h = 1.0 / 240.0;
  const double g = detail::forceImpulse(12.0, h, true);
  EXPECT_NEAR(g, 0.004064214624940, 1e-15);
  EXPECT_DOUBLE_EQ(detail::forceImpulse(12.0, h, false), h);
  EXPECT_DOUBLE_EQ(detail::forceImpulse(0.0, h, true), h);
  double x = 0.0, v = 0.0;
  detail::leapfrogStep(x, v, detail::pitchForce(36.0, 1.0, x), std::exp(-12.0 * h), g, h);
  EXPECT_NEAR(v, 0.146311726497858, 1e-14);
  EXPECT_NEAR(x, 0.000609632193741, 1e-14);
}

// Tracking a target moving at V = 5 m/s with k = 36, c = 12: the exact impulse lags
// V c / k = 1.6667 m for any step; the literal F h lags V (1 - exp(-c h)) / (k h).
TEST(LeapfrogStep, ExactImpulseMakesTheSteadyLagIndependentOfTheStep) {
  for (double h : {1.0 / 240.0, 1.0 / 288.0, 1.0 / 100.0}) {
    for (bool exact : {true, false}) {
      double x = 0.0, v = 5.0;
      const double decay = std::exp(-12.0 * h), g = detail::forceImpulse(12.0, h, exact);
      double t = 0.0;
      for (int i = 0; i < static_cast<int>(10.0 / h); ++i, t += h) {
        detail::leapfrogStep(x, v, 36.0 * (5.0 * t - x), decay, g, h);
      }
      const double lag = 5.0 * t - x;
      const double expected = exact ? 5.0 * 12.0 / 36.0 : 5.0 * (1.0 - decay) / (36.0 * h);
      EXPECT_NEAR(lag, expected, 1e-6) << h << (exact ? " exact" : " literal");
    }
  }
}

TEST(LeapfrogStep, FrictionAloneDecaysTheVelocityExponentially) {
  Eigen::Vector3d x(0, 0, 0), v(2, 0, -4);
  const double h = 0.01, decay = std::exp(-5.0 * h);
  for (int i = 0; i < 100; ++i)
    detail::leapfrogStep(x, v, Eigen::Vector3d::Zero().eval(), decay, h, h);
  EXPECT_NEAR(v.x(), 2.0 * std::exp(-5.0), 1e-12);
  EXPECT_NEAR(v.z(), -4.0 * std::exp(-5.0), 1e-12);
}

TEST(LeapfrogStep, AnUndampedSpringKeepsItsEnergyBounded) {
  // Symplectic: with c = 0 the amplitude neither grows nor decays over 100 periods.
  double x = 1.0, v = 0.0, maxAbs = 0.0;
  const double h = 1.0 / 240.0;
  for (int i = 0; i < 240 * 105; ++i) {
    detail::leapfrogStep(x, v, -36.0 * x, 1.0, h, h);
    if (i > 240 * 100) maxAbs = std::max(maxAbs, std::abs(x));
  }
  EXPECT_NEAR(maxAbs, 1.0, 0.01);
}

TEST(Substeps, SplitsTheFrameIntoEqualStepsNoLongerThanTheMaximum) {
  const double hMax = 1.0 / 240.0;
  EXPECT_EQ(detail::substepCount(1.0 / 240.0, hMax), 1);
  EXPECT_EQ(detail::substepCount(1.0 / 60.0, hMax), 4);
  EXPECT_EQ(detail::substepCount(1.0 / 30.0, hMax), 8);
  EXPECT_EQ(detail::substepCount(1.0 / 144.0, hMax), 2);
  EXPECT_EQ(detail::substepCount(0.25, hMax), 60);
  EXPECT_EQ(detail::substepCount(1e-6, hMax), 1);
}

}  // namespace
}  // namespace gamecam
