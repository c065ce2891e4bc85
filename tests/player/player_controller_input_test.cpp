// Tests of how PlayerController reads its input: turning, looking, jumping, bad values, settings.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <gamecam/game/player_controller.h>

#include "box_world.h"
#include "simulate.h"

namespace gamecam::game::test {
namespace {

class PlayerControllerInput : public ::testing::Test {
 protected:
  PlayerControllerInput() { level.addFloor(-50, -50, 50, 50, 0, 5); }
  BoxWorld level;
  PlayerSettings settings;
};

TEST_F(PlayerControllerInput, TurningAtFullStickForOneSecondChangesYawByTheTurnRate) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 10);
  PlayerInput right;
  right.turn = 1;
  simulate(player, 1, 60, right);
  EXPECT_NEAR(player.yawDeg(), 10 + settings.turnRate, 1e-3f);
  PlayerInput left;
  left.turn = -0.5f;
  simulate(player, 1, 60, left);
  EXPECT_NEAR(player.yawDeg(), 10 + settings.turnRate / 2, 1e-3f);
}

TEST_F(PlayerControllerInput, YawAccumulatesPastAFullTurn) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  PlayerInput right;
  right.turn = 1;
  simulate(player, 5, 60, right);
  EXPECT_NEAR(player.yawDeg(), 5 * settings.turnRate, 1e-2f);
}

TEST_F(PlayerControllerInput, WalkingForwardAfterTurningNinetyDegreesMovesAlongPlusZ) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  PlayerInput right;
  right.turn = 1;
  simulate(player, 90 / settings.turnRate, 60, right);
  ASSERT_NEAR(player.yawDeg(), 90, 1e-3f);
  const Eigen::Vector3f start = player.feetPosition();
  simulate(player, 1, 60, walking(0, 1));
  const Eigen::Vector3f moved = player.feetPosition() - start;
  EXPECT_NEAR(moved.z(), settings.walkSpeed, 1e-3f);
  EXPECT_NEAR(moved.x(), 0, 1e-3f);
  EXPECT_NEAR(moved.y(), 0, 1e-4f);
}

TEST_F(PlayerControllerInput, OrientationIsTheUnitLookVectorOfYawAndPitch) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 90);
  EXPECT_TRUE(player.orientation().isApprox(Eigen::Vector3f(0, 0, 1), 1e-6f));
  PlayerInput up;
  up.look = 1;
  simulate(player, 30 / settings.lookRate, 60, up);
  ASSERT_NEAR(player.pitchDeg(), 30, 1e-3f);
  const float c = std::cos(30 * 3.14159265f / 180), s = std::sin(30 * 3.14159265f / 180);
  EXPECT_TRUE(player.orientation().isApprox(Eigen::Vector3f(0, s, c), 1e-4f));
  EXPECT_NEAR(player.orientation().norm(), 1, 1e-6f);
}

TEST_F(PlayerControllerInput, PitchStopsAtItsLimitBothWays) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  PlayerInput up;
  up.look = 1;
  simulate(player, 3, 60, up);
  EXPECT_FLOAT_EQ(player.pitchDeg(), settings.maxPitchDeg);
  PlayerInput down;
  down.look = -1;
  simulate(player, 3, 60, down);
  EXPECT_FLOAT_EQ(player.pitchDeg(), -settings.maxPitchDeg);
}

TEST_F(PlayerControllerInput, FocusPointIsFocusHeightAboveTheFeet) {
  PlayerController player(level.world(), settings, {2, 0, 3}, 0);
  EXPECT_EQ(player.focusPoint(),
            player.feetPosition() + Eigen::Vector3f(0, settings.focusHeight, 0));
}

TEST_F(PlayerControllerInput, HoldingJumpJumpsOnceAndPressingAgainJumpsAgain) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  PlayerInput hold;
  hold.jump = true;
  int takeOffs = 0;
  bool wasOnGround = player.onGround();
  auto count = [&](const PlayerController& p) {
    takeOffs += (wasOnGround && !p.onGround()) ? 1 : 0;
    wasOnGround = p.onGround();
  };
  simulate(player, 3, 60, hold, count);
  EXPECT_EQ(takeOffs, 1);
  simulate(player, 0.1f, 60, PlayerInput{}, count);
  simulate(player, 0.1f, 60, hold, count);
  EXPECT_EQ(takeOffs, 2);
}

TEST_F(PlayerControllerInput, PressingJumpInTheAirDoesNothing) {
  PlayerController player(level.world(), settings, {0, 5, 0}, 0);
  ASSERT_FALSE(player.onGround());
  PlayerInput jump;
  jump.jump = true;
  player.update(1.0f / 60, jump);
  EXPECT_LT(player.velocity().y(), 0);
  // Still held on landing: no jump, since it did not become true on the ground.
  simulate(player, 2, 60, jump);
  EXPECT_TRUE(player.onGround());
  EXPECT_NEAR(player.feetPosition().y(), 0, 0.01f);
}

TEST_F(PlayerControllerInput, DiagonalStickIsLimitedToFullSpeed) {
  settings.strafeSpeed = settings.walkSpeed;
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  simulate(player, 1, 60, walking(1, 1));
  EXPECT_NEAR(player.velocity().norm(), settings.walkSpeed, 1e-3f);
}

TEST_F(PlayerControllerInput, OutOfRangeSticksAreClampedToFullDeflection) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  PlayerInput input = walking(0, 7);
  input.turn = 0;
  simulate(player, 1, 60, input);
  EXPECT_NEAR(player.feetPosition().x(), settings.walkSpeed, 1e-3f);
}

TEST_F(PlayerControllerInput, NonFiniteInputsAreIgnored) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  PlayerController player(level.world(), settings, {0, 0, 0}, 20);
  PlayerController reference(level.world(), settings, {0, 0, 0}, 20);
  PlayerInput bad;
  bad.move = Eigen::Vector2f(kNaN, 1);  // the finite axis still walks
  bad.turn = kNaN;
  bad.look = -kInf;
  PlayerInput good = walking(0, 1);
  for (int i = 0; i < 60; ++i) {
    player.update(1.0f / 60, bad);
    reference.update(1.0f / 60, good);
  }
  EXPECT_EQ(player.feetPosition(), reference.feetPosition());
  EXPECT_EQ(player.yawDeg(), reference.yawDeg());
  EXPECT_EQ(player.pitchDeg(), 0);
  // A non-finite or non-positive time step changes nothing.
  const Eigen::Vector3f before = player.feetPosition();
  player.update(kNaN, good);
  player.update(kInf, good);
  player.update(-1, good);
  player.update(0, good);
  EXPECT_EQ(player.feetPosition(), before);
  EXPECT_TRUE(player.feetPosition().allFinite());
  // A non-finite teleport is ignored.
  player.teleport({kNaN, 0, 0}, 0);
  player.teleport({0, 0, 0}, kInf);
  EXPECT_EQ(player.feetPosition(), before);
}

TEST_F(PlayerControllerInput, ALongFrameIsClampedToMaxFrameTime) {
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  player.update(10, walking(0, 1));
  EXPECT_NEAR(player.feetPosition().x(), settings.walkSpeed * settings.maxFrameTime, 1e-3f);
}

TEST_F(PlayerControllerInput, InvalidSettingsAreRejectedNamingTheField) {
  auto messageFor = [&](const PlayerSettings& bad) -> std::string {
    try {
      PlayerController player(level.world(), bad, {0, 0, 0}, 0);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  PlayerSettings s;
  s.radius = -1;
  EXPECT_NE(messageFor(s).find("PlayerSettings.radius"), std::string::npos) << messageFor(s);
  s = PlayerSettings{};
  s.height = 0.5f;
  EXPECT_NE(messageFor(s).find("PlayerSettings.height"), std::string::npos) << messageFor(s);
  s = PlayerSettings{};
  s.gravity = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(messageFor(s).find("PlayerSettings.gravity"), std::string::npos) << messageFor(s);
  s = PlayerSettings{};
  s.maxSlopeDeg = 90;
  EXPECT_NE(messageFor(s).find("PlayerSettings.maxSlopeDeg"), std::string::npos) << messageFor(s);
  s = PlayerSettings{};
  s.fixedStep = 0;
  EXPECT_NE(messageFor(s).find("PlayerSettings.fixedStep"), std::string::npos) << messageFor(s);
  EXPECT_THROW(
      PlayerController(level.world(), settings, {std::numeric_limits<float>::quiet_NaN(), 0, 0}, 0),
      std::invalid_argument);
}

}  // namespace
}  // namespace gamecam::game::test
