// Helpers shared by the camera tests: a player moving through time, the camera
// driven frame by frame, and closeness checks in the units of the model.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <gamecam/game_camera.h>

namespace gamecam::test {

constexpr float kPi = 3.14159265358979f;

/// The unit horizontal look vector of a heading in degrees.
inline Eigen::Vector3f headingVector(float yawDeg) {
  const float h = yawDeg * kPi / 180.0f;
  return {std::cos(h), 0.0f, std::sin(h)};
}

inline void expectNear(const Eigen::Vector3f& actual, const Eigen::Vector3f& expected,
                       float tolerance) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
  EXPECT_NEAR(actual.z(), expected.z(), tolerance);
}

inline void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                       double tolerance) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
  EXPECT_NEAR(actual.z(), expected.z(), tolerance);
}

/// Updates the camera `frames` times with a still player.
inline void hold(GameCamera& camera, int frames, float dt, const Eigen::Vector3f& player,
                 const Eigen::Vector3f& orientation, const PadInput& pad = PadInput{}) {
  for (int i = 0; i < frames; ++i) camera.update(dt, player, orientation, pad);
}

}  // namespace gamecam::test
