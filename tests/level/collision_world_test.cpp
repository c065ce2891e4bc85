// CollisionWorld queries against hand-built walls and the generated levels, in a real Bullet
// world.
#include <btBulletCollisionCommon.h>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include <gamecam/game/collision_world.h>
#include <gamecam/game/level_loader.h>
#include <gamecam/levelgen/levels.h>

#include "test_paths.h"

namespace gamecam::game {
namespace {

using V = Eigen::Vector3f;
using Vd = Eigen::Vector3d;

render::SceneData Build(const std::function<void(LevelBuilder&, int)>& add) {
  LevelBuilder b("test", "test geometry");
  const int material = b.material("grey", Vd(0.5, 0.5, 0.5));
  add(b, material);
  return b.toSceneData();
}

/// A closed box wall: x in [5, 6], y in [0, 4], z in [-5, 5].
render::SceneData Wall() {
  return Build([](LevelBuilder& b, int m) { b.box(Vd(5, 0, -5), Vd(6, 4, 5), m); });
}

/// Two walls meeting in a corner along the y axis: one triangle in the plane x = 0 (facing
/// +x) and one in the plane z = 0 (facing +z), each big enough that a small sphere near the
/// corner sees only its interior.
render::SceneData Corner() {
  render::SceneData scene;
  render::MeshData mesh;
  mesh.name = "corner";
  mesh.positions = {V(0, -10, 0), V(0, 10, 0), V(0, 0, 20),   // x = 0 plane
                    V(0, -10, 0), V(20, 0, 0), V(0, 10, 0)};  // z = 0 plane
  mesh.normals = {V(1, 0, 0), V(1, 0, 0), V(1, 0, 0), V(0, 0, 1), V(0, 0, 1), V(0, 0, 1)};
  mesh.indices = {0, 1, 2, 3, 4, 5};
  scene.meshes.push_back(mesh);
  scene.materials.push_back(render::Material{});
  return scene;
}

TEST(CollisionWorld, RayCastFindsAKnownWallToATenthOfAMillimetre) {
  const CollisionWorld world(Wall());
  const auto straight = world.rayCast(V(0, 1.5f, 0.3f), V(1, 0, 0), 10);
  ASSERT_TRUE(straight);
  EXPECT_NEAR(*straight, 5.0f, 1e-4f);
  const V slanted = V(1, 0.1f, 0.2f).normalized();
  const auto oblique = world.rayCast(V(0, 1.5f, 0.3f), slanted, 10);
  ASSERT_TRUE(oblique);
  EXPECT_NEAR(*oblique, 5.0f / slanted.x(), 1e-4f);
  // From inside the wall the back of the far face is hit too (both sides count).
  const auto inside = world.rayCast(V(5.25f, 1, 0), V(1, 0, 0), 10);
  ASSERT_TRUE(inside);
  EXPECT_NEAR(*inside, 0.75f, 1e-4f);
}

TEST(CollisionWorld, RayCastMissesBeyondMaxTAndTreatsZeroMaxTAsNothingToTest) {
  const CollisionWorld world(Wall());
  EXPECT_FALSE(world.rayCast(V(0, 1.5f, 0), V(1, 0, 0), 4.99f));
  EXPECT_TRUE(world.rayCast(V(0, 1.5f, 0), V(1, 0, 0), 5.0f + 1e-4f));
  EXPECT_FALSE(world.rayCast(V(0, 1.5f, 0), V(1, 0, 0), 0));
  EXPECT_FALSE(world.rayCast(V(0, 1.5f, 0), V(-1, 0, 0), 100));  // pointing away
  EXPECT_FALSE(world.rayCast(V(0, 5, 0), V(1, 0, 0), 100));      // over the wall
  EXPECT_FALSE(world.rayCast(V(0, NAN, 0), V(1, 0, 0), 10));
}

TEST(CollisionWorld, AveragesTheNearestPointsOfTwoCornerWalls) {
  const CollisionWorld world(Corner());
  // Centre 0.3 m from the x = 0 wall and 0.4 m from the z = 0 wall, radius 0.5:
  // nearest points (0, 2, 0.4) and (0.3, 2, 0); C_avg = their mean = (0.15, 2, 0.2).
  const SphereContacts contacts = world.sphereContacts(V(0.3f, 2, 0.4f), 0.5f);
  ASSERT_EQ(contacts.count, 2);
  EXPECT_TRUE(contacts.triangles[0].point.isApprox(V(0, 2, 0.4f), 1e-6f));
  EXPECT_TRUE(contacts.triangles[1].point.isApprox(V(0.3f, 2, 0), 1e-6f));
  EXPECT_NEAR(contacts.avgPoint.x(), 0.15f, 1e-6f);
  EXPECT_NEAR(contacts.avgPoint.y(), 2.0f, 1e-6f);
  EXPECT_NEAR(contacts.avgPoint.z(), 0.2f, 1e-6f);
  EXPECT_NEAR(contacts.minDistance, 0.3f, 1e-6f);
  EXPECT_NEAR(contacts.triangles[1].distance, 0.4f, 1e-6f);
  // Radius 0.35 reaches only the nearer wall.
  const SphereContacts one = world.sphereContacts(V(0.3f, 2, 0.4f), 0.35f);
  ASSERT_EQ(one.count, 1);
  EXPECT_TRUE(one.avgPoint.isApprox(V(0, 2, 0.4f), 1e-6f));
  // Radius 0.25 reaches neither: C_avg is the centre, the report says "no contact".
  const SphereContacts none = world.sphereContacts(V(0.3f, 2, 0.4f), 0.25f);
  EXPECT_FALSE(none);
  EXPECT_EQ(none.avgPoint, V(0.3f, 2, 0.4f));
}

TEST(CollisionWorld, SphereContactsCountsATouchingTriangle) {
  const CollisionWorld world(Corner());
  EXPECT_EQ(world.sphereContacts(V(0.5f, 2, 3), 0.5f).count, 1);  // exactly touching x = 0
  EXPECT_EQ(world.sphereContacts(V(0.5f, 2, 3), 0.49f).count, 0);
}

TEST(CollisionWorld, FirstContactAlongCatchesAFastMoveThroughAThinWall) {
  const CollisionWorld world(
      Build([](LevelBuilder& b, int m) { b.box(Vd(5, 0, -5), Vd(5.05, 4, 5), m); }));
  const V from(0.2f, 2, 0), to(10, 2, 0);
  // Neither end touches the 5 cm wall: without sub-steps the move would go unnoticed.
  EXPECT_FALSE(world.sphereContacts(from, 0.5f));
  EXPECT_FALSE(world.sphereContacts(to, 0.5f));
  const SphereContactAlong along = world.firstContactAlong(from, to, 0.5f);
  ASSERT_TRUE(along);
  // 9.8 m in ceil(9.8 / 0.5) = 20 steps of 0.49 m: the 9th, x = 4.61, is the first within
  // 0.5 m of the wall's near face.
  EXPECT_EQ(along.substepCount, 20);
  EXPECT_EQ(along.substepIndex, 9);
  EXPECT_NEAR(along.substepPosition.x(), 4.61f, 1e-5f);
  EXPECT_NEAR(along.contacts.minDistance, 0.39f, 1e-5f);
  EXPECT_GE(along.contacts.avgPoint.x(), 5.0f - 1e-6f);
  EXPECT_LE(along.contacts.avgPoint.x(), 5.05f + 1e-6f);
}

TEST(CollisionWorld, FirstContactAlongTestsTheEndWhenTheMoveIsShort) {
  const CollisionWorld world(Wall());
  const SphereContactAlong still = world.firstContactAlong(V(4.7f, 2, 0), V(4.7f, 2, 0), 0.5f);
  ASSERT_TRUE(still);
  EXPECT_EQ(still.substepCount, 1);
  EXPECT_EQ(still.substepPosition, V(4.7f, 2, 0));
  EXPECT_FALSE(world.firstContactAlong(V(0, 2, 0), V(3, 2, 0), 0.5f));
}

TEST(CollisionWorld, SegmentBlockedSeesTheWallBetweenTwoPoints) {
  const CollisionWorld world(Wall());
  EXPECT_TRUE(world.segmentBlocked(V(0, 1.5f, 0), V(10, 1.5f, 0)));
  EXPECT_TRUE(world.segmentBlocked(V(10, 1.5f, 0), V(0, 1.5f, 0)));
  EXPECT_FALSE(world.segmentBlocked(V(0, 1.5f, 0), V(4.9f, 1.5f, 0)));
  EXPECT_FALSE(world.segmentBlocked(V(0, 5, 0), V(10, 5, 0)));  // over it
  EXPECT_FALSE(world.segmentBlocked(V(0, 1, 0), V(0, 1, 0)));
}

TEST(CollisionWorld, PenetrationDepthOutsideTouchingAndDeepInsideABox) {
  const CollisionWorld world(Wall());
  EXPECT_EQ(world.penetrationDepth(V(3, 2, 0), 0.5f), 0.0f);              // free
  EXPECT_NEAR(world.penetrationDepth(V(4.7f, 2, 0), 0.5f), 0.2f, 1e-5f);  // 0.3 m off the face
  EXPECT_EQ(world.penetrationDepth(V(4.5f, 2, 0), 0.5f), 0.0f);           // exactly touching
  EXPECT_NEAR(world.penetrationDepth(V(5.4f, 2, 0), 0.5f), 0.9f, 1e-5f);  // inside, 0.4 m deep
  EXPECT_NEAR(world.penetrationDepth(V(5.5f, 2, 0), 0.1f), 0.6f, 1e-5f);  // inside, no face near
  EXPECT_NEAR(world.penetrationDepth(V(5.5f, 2, 0.5f), 0.1f), 0.6f, 1e-5f);
  EXPECT_NEAR(world.penetrationDepth(V(6.2f, 3.9f, 0), 0.5f), 0.3f, 1e-5f);  // off the far face
}

TEST(CollisionWorld, InsideTestCountsOverlappingAndTouchingSolids) {
  const CollisionWorld world(Build([](LevelBuilder& b, int m) {
    b.box(Vd(0, 0, 0), Vd(2, 2, 2), m);
    b.box(Vd(1, 1, 1), Vd(3, 3, 3), m);  // overlaps the first
    b.box(Vd(3, 0, 0), Vd(4, 3, 3), m);  // touches the second along x = 3
  }));
  EXPECT_TRUE(world.isInside(V(0.5f, 0.5f, 0.5f)));
  EXPECT_TRUE(world.isInside(V(1.5f, 1.5f, 1.5f)));  // in both
  EXPECT_TRUE(world.isInside(V(2.5f, 2.5f, 2.5f)));
  EXPECT_TRUE(world.isInside(V(3.5f, 1.5f, 1.5f)));
  EXPECT_FALSE(world.isInside(V(2.5f, 0.5f, 0.5f)));  // the notch between them
  EXPECT_FALSE(world.isInside(V(-1, 1, 1)));
  EXPECT_FALSE(world.isInside(V(10, 10, 10)));
}

TEST(CollisionWorld, InsideTestKnowsTheTourSolids) {
  const CollisionWorld world(LoadLevel(std::string(kAssetsDir) + "/levels/tour.obj"));
  EXPECT_TRUE(world.isInside(V(0, -2, 0)));          // ground slab
  EXPECT_TRUE(world.isInside(V(-20, 2.5f, -25)));    // a colonnade pillar
  EXPECT_TRUE(world.isInside(V(5, 3.5f, -22)));      // tunnel roof
  EXPECT_TRUE(world.isInside(V(-16.2f, 2.9f, 24)));  // top stair step
  EXPECT_TRUE(world.isInside(V(12, 1.5f, 24)));      // east terrace
  EXPECT_TRUE(world.isInside(V(-6.5f, 0.5f, -10)));  // high wall, near the ground seam
  EXPECT_FALSE(world.isInside(V(5, 1.5f, -22)));     // in the tunnel
  EXPECT_FALSE(world.isInside(V(0, 1.5f, 24)));      // under the bridge
  EXPECT_FALSE(world.isInside(V(0, 3.5f, 24)));      // on the bridge
  EXPECT_FALSE(world.isInside(V(-23, 1.5f, -22)));   // spawn
  EXPECT_NEAR(world.penetrationDepth(V(0, -2, 0), 0.3f), 2.3f, 1e-5f);
}

TEST(CollisionWorld, GivesBitIdenticalAnswersForTheSameQueries) {
  const render::SceneData tour = LoadLevel(std::string(kAssetsDir) + "/levels/tour.obj");
  const CollisionWorld a(tour), b(tour);
  for (int i = 0; i < 200; ++i) {
    const V p(-28.0f + 0.28f * i, 0.2f + 0.03f * i, -28.0f + 0.27f * i);
    const V d = V(std::cos(0.1f * i), -0.3f, std::sin(0.1f * i)).normalized();
    EXPECT_EQ(a.rayCast(p, d, 20), b.rayCast(p, d, 20));
    EXPECT_EQ(a.rayCast(p, d, 20), a.rayCast(p, d, 20));
    const SphereContacts ca = a.sphereContacts(p, 0.6f), cb = b.sphereContacts(p, 0.6f);
    EXPECT_EQ(ca.count, cb.count);
    EXPECT_EQ(ca.avgPoint, cb.avgPoint);
    EXPECT_EQ(a.penetrationDepth(p, 0.6f), b.penetrationDepth(p, 0.6f));
  }
}

TEST(CollisionWorld, ExposesABulletWorldACapsuleCanSweepAgainst) {
  CollisionWorld world(Wall());
  btCapsuleShape capsule(0.35f, 1.1f);  // radius 0.35 m, 1.8 m tall in all
  btTransform from, to;
  from.setIdentity();
  to.setIdentity();
  from.setOrigin(btVector3(0, 1, 0));
  to.setOrigin(btVector3(10, 1, 0));
  btCollisionWorld::ClosestConvexResultCallback hit(from.getOrigin(), to.getOrigin());
  world.bulletWorld().convexSweepTest(&capsule, from, to, hit);
  ASSERT_TRUE(hit.hasHit());
  EXPECT_NEAR(hit.m_closestHitFraction * 10, 5.0f - 0.35f, 0.05f);
  EXPECT_NEAR(hit.m_hitNormalWorld.x(), -1.0f, 1e-3f);
}

TEST(CollisionWorld, RejectsSceneDataWithBadIndicesOrVertices) {
  render::SceneData bad = Corner();
  bad.meshes[0].indices[2] = 99;
  EXPECT_THROW(CollisionWorld{bad}, LevelError);
  render::SceneData nan = Corner();
  nan.meshes[0].positions[1].y() = NAN;
  EXPECT_THROW(CollisionWorld{nan}, LevelError);
}

TEST(CollisionWorld, SplitsLargeMeshesIntoSeveralBulletShapes) {
  // More triangles than one shape takes: queries still see all of them.
  const LevelBuilder dense = BuildDenseTour(CollisionWorld::kMaxTrianglesPerShape + 200000);
  const render::SceneData scene = dense.toSceneData();
  const CollisionWorld world(scene);
  EXPECT_EQ(world.triangleCount(), scene.triangleCount());
  EXPECT_GT(world.triangleCount(), CollisionWorld::kMaxTrianglesPerShape);
  EXPECT_GE(world.bulletWorld().getNumCollisionObjects(), 2);
  const CollisionWorld coarse(BuildLevel("tour").toSceneData());
  for (const V& p : {V(-23, 1.5f, -22), V(29.9f, 1, 29.9f), V(-29.9f, 0.1f, -29.9f)}) {
    const auto dense_t = world.rayCast(p, V(0, -1, 0), 10);
    const auto coarse_t = coarse.rayCast(p, V(0, -1, 0), 10);
    ASSERT_TRUE(dense_t && coarse_t);
    EXPECT_NEAR(*dense_t, *coarse_t, 1e-4f);
  }
}

}  // namespace
}  // namespace gamecam::game
