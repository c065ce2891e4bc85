// CollisionWorld's ground plane (a script's level_ground): the solid half-space under a single
// model, met by every ground-truth query, by the camera's queries through gamecam::bullet on
// bulletWorld() and by the player, who walks off the model onto it, in a real Bullet world.
#include <btBulletCollisionCommon.h>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include <gamecam/bullet/world_queries.h>
#include <gamecam/game/collision_world.h>
#include <gamecam/game/player_controller.h>
#include <gamecam/levelgen/level_builder.h>

namespace gamecam::game {
namespace {

using V = Eigen::Vector3f;
using Vd = Eigen::Vector3d;

/// A 10 m block standing on y = 0, x and z in [-5, 5]: the corpus's scaled FBX cube.
render::SceneData Block() {
  LevelBuilder b("block", "a model without ground");
  const int m = b.material("grey", Vd(0.5, 0.5, 0.5));
  b.box(Vd(-5, 0, -5), Vd(5, 10, 5), m);
  return b.toSceneData();
}

constexpr float kGround = -0.02f;  // 2 cm under the block, as groundHeightUnder puts it

TEST(GroundPlane, IsAbsentUnlessAskedFor) {
  const CollisionWorld bare(Block());
  EXPECT_FALSE(bare.groundHeight());
  EXPECT_FALSE(bare.rayCast(V(20, 5, 0), V(0, -1, 0), 100)) << "nothing below beside the block";
  EXPECT_FALSE(bare.isInside(V(20, -3, 0)));
  const CollisionWorld grounded(Block(), kGround);
  ASSERT_TRUE(grounded.groundHeight());
  EXPECT_EQ(*grounded.groundHeight(), kGround);
  EXPECT_EQ(grounded.triangleCount(), bare.triangleCount()) << "the plane is no triangle";
  EXPECT_EQ(grounded.boundsMin(), bare.boundsMin());
  EXPECT_EQ(grounded.bulletWorld().getNumCollisionObjects(),
            bare.bulletWorld().getNumCollisionObjects() + 1);
}

TEST(GroundPlane, RaysAndSegmentsHitItFromEitherSideAnywhere) {
  const CollisionWorld world(Block(), kGround);
  for (const float x : {20.0f, -300.0f, 5000.0f}) {  // unbounded sideways
    const auto down = world.rayCast(V(x, 5, 0), V(0, -1, 0), 100);
    ASSERT_TRUE(down) << x;
    EXPECT_NEAR(*down, 5.02f, 1e-5f);
  }
  const V slanted = V(1, -1, 0.5f).normalized();
  const auto oblique = world.rayCast(V(20, 3, 0), slanted, 100);
  ASSERT_TRUE(oblique);
  EXPECT_NEAR(*oblique, 3.02f / -slanted.y(), 1e-4f);
  const auto up = world.rayCast(V(20, -1, 0), V(0, 1, 0), 100);  // from below: the surface
  ASSERT_TRUE(up);
  EXPECT_NEAR(*up, 0.98f, 1e-5f);
  EXPECT_FALSE(world.rayCast(V(20, 5, 0), V(0, -1, 0), 5.0f)) << "beyond maxT";
  EXPECT_FALSE(world.rayCast(V(20, 5, 0), V(1, 0, 0), 100)) << "parallel to it";
  // The block still comes first where it is nearer.
  const auto block = world.rayCast(V(0, 20, 0), V(0, -1, 0), 100);
  ASSERT_TRUE(block);
  EXPECT_NEAR(*block, 10.0f, 1e-5f);
  EXPECT_TRUE(world.segmentBlocked(V(20, 2, 0), V(30, -2, 0)));
  EXPECT_FALSE(world.segmentBlocked(V(20, 2, 0), V(30, 0.5f, 0)));
}

TEST(GroundPlane, ContactsPenetrationAndInsideTreatItAsASolidBelow) {
  const CollisionWorld world(Block(), kGround);
  const SphereContacts touching = world.sphereContacts(V(20, 0.28f, 3), 0.5f);
  ASSERT_EQ(touching.count, 1);
  EXPECT_EQ(touching.triangles[0].meshIndex, kGroundMesh);
  EXPECT_NEAR(touching.triangles[0].distance, 0.30f, 1e-5f);
  EXPECT_TRUE(touching.avgPoint.isApprox(V(20, kGround, 3)));
  EXPECT_EQ(world.sphereContacts(V(20, 1, 3), 0.5f).count, 0);
  // Beside the block's foot both the block and the ground touch.
  const SphereContacts corner = world.sphereContacts(V(5.2f, 0.2f, 0), 0.5f);
  EXPECT_GE(corner.count, 2);
  EXPECT_EQ(corner.triangles.back().meshIndex, kGroundMesh) << "sorted: the ground last";

  EXPECT_EQ(world.penetrationDepth(V(20, 1, 0), 0.5f), 0.0f);
  EXPECT_NEAR(world.penetrationDepth(V(20, 0.28f, 0), 0.5f), 0.2f, 1e-5f);
  EXPECT_TRUE(world.isInside(V(20, -0.5f, 0)));
  EXPECT_TRUE(world.isInside(V(-900, -0.5f, 40)));
  EXPECT_FALSE(world.isInside(V(20, 0, 0)));
  EXPECT_NEAR(world.penetrationDepth(V(20, -0.5f, 0), 0.1f), 0.1f + 0.48f, 1e-5f);
  EXPECT_TRUE(world.isInside(V(0, 5, 0))) << "the block on the ground is still a solid";
  EXPECT_NEAR(world.distanceToSurface(V(20, 3, 0)), 3.02f, 1e-5f);
  EXPECT_NEAR(world.distanceToSurface(V(6, 3, 0)), 1.0f, 1e-5f) << "the block's side is nearer";
  EXPECT_NEAR(CollisionWorld(render::SceneData{}, 1.0f).distanceToSurface(V(0, 4, 0)), 3.0f, 1e-6f)
      << "a world of only ground";
}

TEST(GroundPlane, TheCamerasBulletQueriesMeetIt) {
  const CollisionWorld world(Block(), kGround);
  const btCollisionWorld& bullet = world.bulletWorld();
  const auto down = bullet::rayCast(bullet, V(30, 4, 0), V(0, -1, 0), 100);
  ASSERT_TRUE(down);
  EXPECT_NEAR(*down, 4.02f, 1e-4f);
  EXPECT_TRUE(bullet::segmentBlocked(bullet, V(30, 1, 0), V(40, -1, 0)));
  // Bullet hands the plane over as two triangles round the query, meeting under the centre.
  const bullet::SphereContacts contacts = bullet::sphereContacts(bullet, V(30, 0.2f, 0), 0.3f);
  EXPECT_GE(contacts.count, 1);
  EXPECT_TRUE(contacts.avgPoint.isApprox(V(30, kGround, 0), 1e-4f));
  const auto sweep = bullet::sphereSweep(bullet, V(30, 3, 0), V(30, -3, 0), 0.2f);
  ASSERT_TRUE(sweep);
  EXPECT_NEAR(*sweep, 3.0f + 0.02f - 0.2f, 0.01f);
}

TEST(GroundPlane, ThePlayerWalksOffTheBlockAndStandsOnIt) {
  for (const bool ground : {false, true}) {
    CollisionWorld world(Block(), ground ? std::optional<float>(kGround) : std::nullopt);
    PlayerController player(world.bulletWorld(), PlayerSettings{}, V(3, 10.05f, 0), 0.0f);
    PlayerInput walk;
    walk.move = Eigen::Vector2f(0, 1);  // along +x, off the block's edge at x = 5
    for (int i = 0; i < 4 * 60; ++i) player.update(1.0f / 60, walk);
    if (ground) {
      EXPECT_TRUE(player.onGround());
      EXPECT_NEAR(player.feetPosition().y(), kGround, 0.02f);
      EXPECT_GT(player.feetPosition().x(), 6.0f) << "walked on beside the block";
    } else {
      EXPECT_LT(player.feetPosition().y(), -5.0f) << "without the ground it falls";
    }
  }
}

}  // namespace
}  // namespace gamecam::game
