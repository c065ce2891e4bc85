// Tests of PlayerController's movement against real Bullet triangle-mesh worlds.
#include <cmath>

#include <gtest/gtest.h>

#include <gamecam/game/player_controller.h>

#include "box_world.h"
#include "simulate.h"

namespace gamecam::game::test {
namespace {

constexpr float kCm = 0.01f;
constexpr float kRadius = 0.35f;

// A 40 m x 40 m floor at y = 0 in 2 m tiles.
void addFloor(BoxWorld& level) { level.addFloor(-20, -20, 20, 20, 0, 2); }

// A wall whose near face is the plane x = 5, 20 m long, 3 m high.
void addWallAtX5(BoxWorld& level) { level.addBox({5, 0, -10}, {6, 3, 10}); }

class PlayerControllerAtRate : public ::testing::TestWithParam<float> {};

TEST_P(PlayerControllerAtRate, StopsAtAWallAndNeverPassesIt) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  addWallAtX5(level);
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  float maxX = -1e9f;
  simulate(player, 3, hz, walking(0, 1),
           [&](const PlayerController& p) { maxX = std::fmax(maxX, p.feetPosition().x()); });
  EXPECT_GE(5 - maxX, kRadius - kCm) << "the capsule reached into the wall";
  EXPECT_LE(5 - player.feetPosition().x(), kRadius + 2 * kCm) << "it stopped short of the wall";
  EXPECT_NEAR(player.feetPosition().z(), 0, 1e-4f);
  EXPECT_TRUE(player.onGround());
}

TEST_P(PlayerControllerAtRate, SlidesAlongAWallWhenWalkingDiagonallyIntoIt) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  addWallAtX5(level);
  PlayerController player(level.world(), PlayerSettings{}, {3, 0, 0}, 45);
  float maxX = -1e9f;
  simulate(player, 2, hz, walking(0, 1),
           [&](const PlayerController& p) { maxX = std::fmax(maxX, p.feetPosition().x()); });
  EXPECT_GE(5 - maxX, kRadius - kCm);
  // Along the wall the walk keeps its tangential part, 5 m/s * sin 45 deg, for all 2 s.
  EXPECT_NEAR(player.feetPosition().z(), 2 * 5 * std::sqrt(0.5f), 10 * kCm);
  EXPECT_TRUE(player.onGround());
}

TEST_P(PlayerControllerAtRate, SlidesAlongAWallAndCarriesOnPastItsEnd) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addBox({5, 0, -10}, {6, 3, 0});  // ends at z = 0
  PlayerController player(level.world(), PlayerSettings{}, {3, 0, -8}, 45);
  float maxXAlongWall = -1e9f;
  simulate(player, 3, hz, walking(0, 1), [&](const PlayerController& p) {
    if (p.feetPosition().z() < -kRadius)
      maxXAlongWall = std::fmax(maxXAlongWall, p.feetPosition().x());
  });
  EXPECT_GE(5 - maxXAlongWall, kRadius - kCm);
  EXPECT_GT(player.feetPosition().x(), 6) << "it kept sliding after the wall ended";
  EXPECT_GT(player.feetPosition().z(), 2);
}

TEST_P(PlayerControllerAtRate, StopsInAConcaveCornerWithoutPassingEitherWall) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  addWallAtX5(level);
  level.addBox({-10, 0, 4}, {5, 3, 5});  // a second wall, near face z = 4
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 30);
  float maxX = -1e9f, maxZ = -1e9f;
  simulate(player, 4, hz, walking(0, 1), [&](const PlayerController& p) {
    maxX = std::fmax(maxX, p.feetPosition().x());
    maxZ = std::fmax(maxZ, p.feetPosition().z());
  });
  EXPECT_GE(5 - maxX, kRadius - kCm);
  EXPECT_GE(4 - maxZ, kRadius - kCm);
  EXPECT_LE(5 - player.feetPosition().x(), kRadius + 2 * kCm) << "it did not reach the corner";
  EXPECT_LE(4 - player.feetPosition().z(), kRadius + 2 * kCm) << "it did not reach the corner";
}

TEST_P(PlayerControllerAtRate, WalksOffALedgeFallsAndLandsOnTheLowerFloor) {
  const float hz = GetParam();
  BoxWorld level;
  level.addBox({-10, -1, -10}, {2, 0, 10});  // upper floor, top y = 0, ends at x = 2
  level.addFloor(-10, -10, 20, 10, -2, 2);   // lower floor at y = -2
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  bool fell = false;
  float minY = 1e9f;
  simulate(player, 3, hz, walking(0, 1), [&](const PlayerController& p) {
    fell = fell || !p.onGround();
    minY = std::fmin(minY, p.feetPosition().y());
  });
  EXPECT_TRUE(fell);
  EXPECT_TRUE(player.onGround());
  EXPECT_NEAR(player.feetPosition().y(), -2, 2 * kCm);
  EXPECT_GE(minY, -2 - kCm) << "it sank into the lower floor";
  EXPECT_GT(player.feetPosition().x(), 10) << "it kept walking after landing";
}

TEST_P(PlayerControllerAtRate, JumpApexIsTheBallisticHeight) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  const PlayerSettings settings;
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  const float startY = player.feetPosition().y();
  PlayerInput jump;
  jump.jump = true;
  float apex = startY;
  bool leftGround = false;
  simulate(player, 2, hz, jump, [&](const PlayerController& p) {
    apex = std::fmax(apex, p.feetPosition().y());
    leftGround = leftGround || !p.onGround();
  });
  const float ballistic = settings.jumpSpeed * settings.jumpSpeed / (2 * settings.gravity);
  EXPECT_TRUE(leftGround);
  EXPECT_NEAR(apex - startY, ballistic, 0.05f * ballistic);
  EXPECT_TRUE(player.onGround()) << "it did not land within 2 s";
  EXPECT_NEAR(player.feetPosition().y(), startY, 2e-3f);
}

TEST_P(PlayerControllerAtRate, StepsUpAQuarterMetreStep) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addBox({3, 0, -5}, {10, 0.25f, 5});
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  simulate(player, 2, hz, walking(0, 1));
  EXPECT_GT(player.feetPosition().x(), 8);
  EXPECT_NEAR(player.feetPosition().y(), 0.25f, 2 * kCm);
  EXPECT_TRUE(player.onGround());
}

TEST_P(PlayerControllerAtRate, StepsUpAQuarterMetreStepAtATenthOfFullStick) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addBox({1, 0, -5}, {10, 0.25f, 5});
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  simulate(player, 4, hz, walking(0, 0.1f));
  EXPECT_GT(player.feetPosition().x(), 1.5f);
  EXPECT_NEAR(player.feetPosition().y(), 0.25f, 2 * kCm);
}

TEST_P(PlayerControllerAtRate, IsBlockedByASixtyCentimetreStep) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addBox({3, 0, -5}, {10, 0.6f, 5});
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  float maxX = -1e9f, maxY = -1e9f;
  simulate(player, 2, hz, walking(0, 1), [&](const PlayerController& p) {
    maxX = std::fmax(maxX, p.feetPosition().x());
    maxY = std::fmax(maxY, p.feetPosition().y());
  });
  EXPECT_GE(3 - maxX, kRadius - kCm);
  EXPECT_LT(maxY, 2 * kCm);
  EXPECT_TRUE(player.onGround());
}

TEST_P(PlayerControllerAtRate, WalksUpAThirtyDegreeRamp) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  const float rise = 3 * std::tan(30 * 3.14159265f / 180);
  level.addRamp(2, -5, 5, 5, 0, rise);
  level.addBox({5, 0, -5}, {18, rise, 5});
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  simulate(player, 2.5f, hz, walking(0, 1));
  EXPECT_GT(player.feetPosition().x(), 6);
  EXPECT_NEAR(player.feetPosition().y(), rise, 2 * kCm);
  EXPECT_TRUE(player.onGround());
}

TEST_P(PlayerControllerAtRate, DoesNotWalkUpASixtyDegreeSlope) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  const float rise = 3 * std::tan(60 * 3.14159265f / 180);
  level.addRamp(2, -5, 5, 5, 0, rise);
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  float maxY = -1e9f;
  simulate(player, 3, hz, walking(0, 1),
           [&](const PlayerController& p) { maxY = std::fmax(maxY, p.feetPosition().y()); });
  EXPECT_LT(maxY, 0.1f) << "it climbed the steep slope";
  EXPECT_LT(player.feetPosition().x(), 2.1f);
}

TEST_P(PlayerControllerAtRate, SlidesDownASixtyDegreeSlopeItLandsOn) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addRamp(0, -5, 3, 5, 0, 3 * std::tan(60 * 3.14159265f / 180));
  PlayerController player(level.world(), PlayerSettings{}, {1.5f, 3.5f, 0}, 0);
  bool landedOnSlope = false;
  simulate(player, 3, hz, PlayerInput{}, [&](const PlayerController& p) {
    landedOnSlope = landedOnSlope || (p.onGround() && p.feetPosition().y() > 0.1f);
  });
  EXPECT_FALSE(landedOnSlope) << "it stood on the steep slope";
  EXPECT_TRUE(player.onGround());
  EXPECT_NEAR(player.feetPosition().y(), 0, 2 * kCm);
  EXPECT_LT(player.feetPosition().x(), 0) << "it did not slide down to the slope's foot";
}

TEST_P(PlayerControllerAtRate, ClimbsAndDescendsStairsStayingOnThem) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addStairs(2, 0, 6, 0.2f, 0.3f, 4);  // up to 1.2 m at x = 3.8
  level.addBox({3.8f, 0, -2}, {12, 1.2f, 2});
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  simulate(player, 1.5f, hz, walking(0, 1));
  EXPECT_NEAR(player.feetPosition().y(), 1.2f, 2 * kCm) << "it did not climb to the landing";
  EXPECT_TRUE(player.onGround());
  // Walk back down: the feet follow each step down, never rising and never airborne long.
  float previousY = player.feetPosition().y();
  bool rose = false;
  int airborneFrames = 0;
  simulate(player, 1.5f, hz, walking(0, -1), [&](const PlayerController& p) {
    rose = rose || p.feetPosition().y() > previousY + 1e-3f;
    previousY = p.feetPosition().y();
    airborneFrames += p.onGround() ? 0 : 1;
  });
  EXPECT_FALSE(rose);
  EXPECT_EQ(airborneFrames, 0);
  EXPECT_NEAR(player.feetPosition().y(), 0, 2 * kCm);
}

TEST_P(PlayerControllerAtRate, StandsStillWithinAMillimetreForTenSeconds) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  PlayerController player(level.world(), PlayerSettings{}, {1, 0, 1}, 0);
  const Eigen::Vector3f start = player.feetPosition();
  float maxDrift = 0;
  simulate(player, 10, hz, PlayerInput{}, [&](const PlayerController& p) {
    maxDrift = std::fmax(maxDrift, (p.feetPosition() - start).norm());
  });
  EXPECT_LT(maxDrift, 1e-3f);
  EXPECT_TRUE(player.onGround());
}

TEST_P(PlayerControllerAtRate, StandsStillOnAWalkableRamp) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addRamp(-5, -5, 5, 5, 0, 10 * std::tan(30 * 3.14159265f / 180));
  PlayerController player(level.world(), PlayerSettings{}, {0, 3, 0}, 0);
  simulate(player, 0.5f, hz, PlayerInput{});  // settle onto the ramp
  const Eigen::Vector3f start = player.feetPosition();
  simulate(player, 5, hz, PlayerInput{});
  EXPECT_LT((player.feetPosition() - start).norm(), 1e-3f);
  EXPECT_TRUE(player.onGround());
}

TEST_P(PlayerControllerAtRate, DoesNotJumpThroughALowCeiling) {
  const float hz = GetParam();
  BoxWorld level;
  addFloor(level);
  level.addBox({-5, 2.2f, -5}, {5, 2.5f, 5});  // ceiling 2.2 m up: 0.4 m above the head
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  PlayerInput jump;
  jump.jump = true;
  float maxY = -1e9f;
  simulate(player, 2, hz, jump,
           [&](const PlayerController& p) { maxY = std::fmax(maxY, p.feetPosition().y()); });
  EXPECT_LE(maxY + 1.8f, 2.2f + 1e-3f);
  EXPECT_GT(maxY, 0.3f);
  EXPECT_TRUE(player.onGround());
  EXPECT_NEAR(player.feetPosition().y(), 0, 2 * kCm);
}

INSTANTIATE_TEST_SUITE_P(FrameRates, PlayerControllerAtRate,
                         ::testing::Values(30.0f, 60.0f, 144.0f),
                         [](const ::testing::TestParamInfo<float>& info) {
                           return std::to_string(static_cast<int>(info.param)) + "Hz";
                         });

TEST(PlayerController, DoesNotTunnelThroughAThinWallEvenWithLongSteps) {
  BoxWorld level;
  addFloor(level);
  level.addBox({5, 0, -10}, {5.02f, 3, 10});  // 2 cm thick
  PlayerSettings settings;
  settings.fixedStep = 1.0f / 30;  // 30 Hz steps ...
  settings.walkSpeed = 30;         // ... of 1 m each
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  float maxX = -1e9f;
  simulate(player, 2, 30, walking(0, 1),
           [&](const PlayerController& p) { maxX = std::fmax(maxX, p.feetPosition().x()); });
  EXPECT_GE(5 - maxX, kRadius - kCm);
  EXPECT_LE(5 - player.feetPosition().x(), kRadius + 2 * kCm);
}

TEST(PlayerController, WalksThroughTriggersAndObjectsOutsideItsMask) {
  BoxWorld level;
  addFloor(level);
  btBoxShape box(btVector3(0.5f, 1.5f, 5));
  btCollisionObject trigger, ghost;
  for (btCollisionObject* object : {&trigger, &ghost}) object->setCollisionShape(&box);
  trigger.getWorldTransform().setOrigin(btVector3(3, 1.5f, 0));
  trigger.setCollisionFlags(trigger.getCollisionFlags() |
                            btCollisionObject::CF_NO_CONTACT_RESPONSE);
  ghost.getWorldTransform().setOrigin(btVector3(6, 1.5f, 0));
  level.world().addCollisionObject(&trigger);
  level.world().addCollisionObject(&ghost, /*group*/ 64, /*mask*/ -1);
  PlayerSettings settings;
  settings.collisionMask = ~64;
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  simulate(player, 2, 60, walking(0, 1));
  EXPECT_NEAR(player.feetPosition().x(), 10, 1e-3f);
  level.world().removeCollisionObject(&ghost);
  level.world().removeCollisionObject(&trigger);
}

TEST(PlayerController, SettlesOnTheFloorItStartsOn) {
  BoxWorld level;
  addFloor(level);
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  EXPECT_TRUE(player.onGround());
  EXPECT_GE(player.feetPosition().y(), 0);
  EXPECT_LT(player.feetPosition().y(), kCm);
}

TEST(PlayerController, FallsWhenStartedInTheAir) {
  BoxWorld level;
  addFloor(level);
  PlayerController player(level.world(), PlayerSettings{}, {0, 3, 0}, 0);
  EXPECT_FALSE(player.onGround());
  simulate(player, 0.2f, 60, PlayerInput{});
  EXPECT_LT(player.velocity().y(), -1);
  simulate(player, 2, 60, PlayerInput{});
  EXPECT_TRUE(player.onGround());
  EXPECT_NEAR(player.feetPosition().y(), 0, kCm);
}

TEST(PlayerController, WalksAtWalkSpeedAndStrafesAtStrafeSpeed) {
  BoxWorld level;
  addFloor(level);
  const PlayerSettings settings;
  PlayerController player(level.world(), settings, {0, 0, 0}, 0);
  simulate(player, 1, 60, walking(0, 1));
  EXPECT_NEAR(player.feetPosition().x(), settings.walkSpeed, 1e-3f);
  EXPECT_NEAR(player.velocity().x(), settings.walkSpeed, 1e-3f);
  // Strafing right at yaw 0 moves along +Z, the right vector (-sin h, 0, cos h).
  simulate(player, 1, 60, walking(1, 0));
  EXPECT_NEAR(player.feetPosition().x(), settings.walkSpeed, 1e-3f);
  EXPECT_NEAR(player.feetPosition().z(), settings.strafeSpeed, 1e-3f);
}

TEST(PlayerController, TeleportMovesStopsAndSettles) {
  BoxWorld level;
  addFloor(level);
  level.addBox({5, 0, -1}, {7, 1, 1});
  PlayerController player(level.world(), PlayerSettings{}, {0, 0, 0}, 0);
  simulate(player, 0.5f, 60, walking(0, 1));
  player.teleport({6, 1, 0}, 90);
  EXPECT_EQ(player.velocity(), Eigen::Vector3f::Zero());
  EXPECT_FLOAT_EQ(player.yawDeg(), 90);
  EXPECT_TRUE(player.onGround());
  EXPECT_NEAR(player.feetPosition().y(), 1, kCm);
  EXPECT_FLOAT_EQ(player.feetPosition().x(), 6);
}

}  // namespace
}  // namespace gamecam::game::test
