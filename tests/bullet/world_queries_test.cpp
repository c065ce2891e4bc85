// The world queries against real Bullet worlds of boxes, triangle meshes (placed with a
// rotation), planes and compounds: each query's answer worked by hand, and the collision
// filter's group and mask honoured from both sides.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <gamecam/bullet/world_queries.h>

#include "bullet_world.h"

namespace gamecam::bullet {
namespace {

using test::BulletWorld;
using V = Eigen::Vector3f;

constexpr int kGlass = 64;  // a group of objects the camera may be told to ignore

// A big triangle in the plane x = -5 (covering |y|, |z| < 20), as a triangle mesh.
void addMeshWallAtMinus5(BulletWorld& w) {
  w.addTriangles({{-5, -20, -20}, {-5, 40, -20}, {-5, -20, 40}});
}

TEST(RayCast, HitsABoxFaceAtItsDistance) {
  BulletWorld w;
  w.addBox({-6, -5, -5}, {-5, 5, 5});  // near face x = -5
  const auto t = rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 10.0f);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 5.0f, 1e-3f);
  EXPECT_FALSE(rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 4.9f)) << "the box is past maxT";
  EXPECT_FALSE(rayCast(w.world, {0, 0, 0}, {1, 0, 0}, 10.0f)) << "the other way";
  EXPECT_FALSE(rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 0.0f)) << "maxT 0: nothing to test";
  EXPECT_FALSE(rayCast(w.world, {NAN, 0, 0}, {-1, 0, 0}, 10.0f));
}

TEST(RayCast, IsExactOnATriangleMeshAndAtMaxT) {
  BulletWorld w;
  addMeshWallAtMinus5(w);
  // along (-3, 0, 4) / 5 from (0, 1, 0): x = -5 after t = 5 / 0.6
  const V dir = V(-3, 0, 4).normalized();
  const auto t = rayCast(w.world, {0, 1, 0}, dir, 20.0f);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 5.0f / 0.6f, 1e-5f);
  EXPECT_TRUE(rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 5.0f)) << "t == maxT is a hit";
  EXPECT_FALSE(rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 4.999f));
}

TEST(RayCast, HonoursThePlacementOfAMesh) {
  BulletWorld w;
  // The wall's triangle in its own frame lies in z = 0; turned 90 deg about +Y ((x, y, z) ->
  // (z, y, -x)) and moved to x = -5, it is the plane x = -5 again, z in [-40, 20].
  btTransform at = btTransform::getIdentity();
  at.setRotation(btQuaternion(btVector3(0, 1, 0), static_cast<btScalar>(M_PI / 2)));
  at.setOrigin(btVector3(-5, 0, 0));
  w.addTriangles({{-20, -20, 0}, {-20, 40, 0}, {40, -20, 0}}, at);
  const auto t = rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 10.0f);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 5.0f, 1e-5f);
}

TEST(RayCast, HonoursTheFilterGroupAndMask) {
  BulletWorld w;
  w.addBox({-6, -5, -5}, {-5, 5, 5});
  w.addBox({-2.5f, -5, -5}, {-2, 5, 5}, kGlass, btBroadphaseProxy::AllFilter);  // near face -2
  EXPECT_NEAR(*rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 10.0f), 2.0f, 1e-3f);
  QueryFilter ignoreGlass;
  ignoreGlass.mask = btBroadphaseProxy::AllFilter ^ kGlass;
  EXPECT_NEAR(*rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 10.0f, ignoreGlass), 5.0f, 1e-3f);
  // The object's side: the static box's mask leaves out StaticFilter queries.
  QueryFilter asStatic;
  asStatic.group = btBroadphaseProxy::StaticFilter;
  asStatic.mask = btBroadphaseProxy::StaticFilter;
  EXPECT_FALSE(rayCast(w.world, {0, 0, 0}, {-1, 0, 0}, 10.0f, asStatic));
}

TEST(SegmentBlocked, TellsWhetherTheOpenSegmentMeetsAnything) {
  BulletWorld w;
  addMeshWallAtMinus5(w);
  w.addBox({2, -1, -1}, {3, 1, 1}, kGlass, btBroadphaseProxy::AllFilter);
  EXPECT_TRUE(segmentBlocked(w.world, {0, 0, 0}, {-6, 0, 0}));
  EXPECT_FALSE(segmentBlocked(w.world, {0, 0, 0}, {-4.9f, 0, 0}));
  EXPECT_TRUE(segmentBlocked(w.world, {0, 0, 0}, {4, 0, 0}));
  QueryFilter ignoreGlass;
  ignoreGlass.mask = btBroadphaseProxy::AllFilter ^ kGlass;
  EXPECT_FALSE(segmentBlocked(w.world, {0, 0, 0}, {4, 0, 0}, ignoreGlass));
  EXPECT_FALSE(segmentBlocked(w.world, {1, 1, 1}, {1, 1, 1}));
}

// Two mesh walls meeting at a corner, faces x = 1 and z = 1, one triangle each. A sphere of
// radius 0.3 at (0.8, 0, 0.8): nearest points (1, 0, 0.8) and (0.8, 0, 1), 0.2 m away each;
// C_avg (0.9, 0, 0.9).
TEST(SphereContacts, GiveEachTrianglesNearestPointAndTheirMean) {
  BulletWorld w;
  w.addTriangles({{1, -20, -20}, {1, 40, -20}, {1, -20, 40}});
  w.addTriangles({{-20, -20, 1}, {40, -20, 1}, {-20, 40, 1}});
  const SphereContacts c = sphereContacts(w.world, {0.8f, 0, 0.8f}, 0.3f);
  ASSERT_EQ(c.count, 2);
  EXPECT_NEAR((c.contacts[0].point - V(1, 0, 0.8f)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((c.contacts[1].point - V(0.8f, 0, 1)).norm(), 0.0f, 1e-6f);
  EXPECT_EQ(c.contacts[0].object, 0);
  EXPECT_EQ(c.contacts[1].object, 1);
  EXPECT_EQ(c.contacts[0].index, 0);
  EXPECT_NEAR(c.minDistance, 0.2f, 1e-6f);
  EXPECT_NEAR((c.avgPoint - V(0.9f, 0, 0.9f)).norm(), 0.0f, 1e-6f);
  // 0.19 m: neither wall within reach
  const SphereContacts none = sphereContacts(w.world, {0.8f, 0, 0.8f}, 0.19f);
  EXPECT_EQ(none.count, 0);
  EXPECT_EQ(none.avgPoint, V(0.8f, 0, 0.8f));
  EXPECT_EQ(sphereContacts(w.world, {0.8f, 0, 0.8f}, 0.0f).count, 0);
}

TEST(SphereContacts, FindABoxsNearestSurfacePoint) {
  BulletWorld w;
  w.addBox({-6, -5, -5}, {-5, 5, 5});
  const SphereContacts c = sphereContacts(w.world, {-4.7f, 1, 2}, 0.5f);
  ASSERT_EQ(c.count, 1);
  EXPECT_NEAR((c.contacts[0].point - V(-5, 1, 2)).norm(), 0.0f, 1e-3f);
  EXPECT_NEAR(c.contacts[0].distance, 0.3f, 1e-3f);
  EXPECT_EQ(c.contacts[0].part, -1);
  EXPECT_EQ(sphereContacts(w.world, {-4.7f, 1, 2}, 0.29f).count, 0);
}

TEST(SphereContacts, FindEachChildOfACompound) {
  BulletWorld w;
  // two 1 m cubes centred at (2, 0, 1.2) and (1.2, 0, 2): faces x = 1.5 and z = 1.5 near the
  // sphere, 0.3 m from its centre
  auto compound = std::make_unique<btCompoundShape>();
  btCollisionShape& cube = w.own(std::make_unique<btBoxShape>(btVector3(0.5f, 0.5f, 0.5f)));
  btTransform a = btTransform::getIdentity(), b = btTransform::getIdentity();
  a.setOrigin(btVector3(2, 0, 1.2f));
  b.setOrigin(btVector3(1.2f, 0, 2));
  compound->addChildShape(a, &cube);
  compound->addChildShape(b, &cube);
  w.add(std::move(compound), btTransform::getIdentity());
  const SphereContacts c = sphereContacts(w.world, {1.2f, 0, 1.2f}, 0.4f);
  ASSERT_EQ(c.count, 2);
  // nearest points (1.5, 0, 1.2) and (1.2, 0, 1.5): mean (1.35, 0, 1.35)
  EXPECT_NEAR((c.avgPoint - V(1.35f, 0, 1.35f)).norm(), 0.0f, 2e-3f);
}

TEST(SphereContacts, FindAStaticPlane) {
  BulletWorld w;
  w.add(std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0), btTransform::getIdentity());
  const SphereContacts c = sphereContacts(w.world, {3, 0.4f, -2}, 0.5f);
  ASSERT_GE(c.count, 1);  // the plane's triangles under the sphere
  EXPECT_NEAR((c.avgPoint - V(3, 0, -2)).norm(), 0.0f, 1e-4f);
  EXPECT_NEAR(c.minDistance, 0.4f, 1e-5f);
}

TEST(SphereContacts, HonourTheFilterGroupAndMask) {
  BulletWorld w;
  w.addBox({-6, -5, -5}, {-5, 5, 5}, kGlass, btBroadphaseProxy::AllFilter);
  w.addTriangles({{1, -20, -20}, {1, 40, -20}, {1, -20, 40}}, btTransform::getIdentity(),
                 btBroadphaseProxy::StaticFilter,
                 btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::CharacterFilter);
  EXPECT_EQ(sphereContacts(w.world, {-4.7f, 0, 0}, 0.5f).count, 1);
  QueryFilter ignoreGlass;
  ignoreGlass.mask = btBroadphaseProxy::AllFilter ^ kGlass;
  EXPECT_EQ(sphereContacts(w.world, {-4.7f, 0, 0}, 0.5f, ignoreGlass).count, 0);
  EXPECT_EQ(sphereContacts(w.world, {0.7f, 0, 0}, 0.5f).count, 1);
  QueryFilter asCharacter;  // the mesh's mask leaves characters out
  asCharacter.group = btBroadphaseProxy::CharacterFilter;
  EXPECT_EQ(sphereContacts(w.world, {0.7f, 0, 0}, 0.5f, asCharacter).count, 0);
}

// From x = 0 to x = -10 with radius 0.5: 20 sub-steps of 0.5 m; the wall x = -5 is first
// within reach at sub-step 9 (x = -4.5, exactly 0.5 m off).
TEST(FirstContactAlong, FindsTheFirstSubstepWithinReach) {
  BulletWorld w;
  addMeshWallAtMinus5(w);
  const SphereContactAlong a = firstContactAlong(w.world, {0, 0, 0}, {-10, 0, 0}, 0.5f);
  ASSERT_TRUE(a.found);
  EXPECT_EQ(a.substepCount, 20);
  EXPECT_EQ(a.substepIndex, 9);
  EXPECT_NEAR((a.substepPosition - V(-4.5f, 0, 0)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((a.contacts.avgPoint - V(-5, 0, 0)).norm(), 0.0f, 1e-6f);
  const SphereContactAlong away = firstContactAlong(w.world, {0, 0, 0}, {4, 0, 0}, 0.5f);
  EXPECT_FALSE(away.found);
  EXPECT_EQ(away.substepCount, 8);
}

TEST(SphereSweep, StopsARadiusShortOfAFace) {
  BulletWorld w;
  w.addBox({-6, -5, -5}, {-5, 5, 5});
  const auto d = sphereSweep(w.world, {0, 0, 0}, {-8, 0, 0}, 0.3f);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 4.7f, 1e-3f);
  EXPECT_FALSE(sphereSweep(w.world, {0, 0, 0}, {-4.6f, 0, 0}, 0.3f)) << "stops 0.1 m short";
  EXPECT_FALSE(sphereSweep(w.world, {0, 0, 0}, {8, 0, 0}, 0.3f)) << "away";
  EXPECT_FALSE(sphereSweep(w.world, {0, 0, 0}, {0, 0, 0}, 0.3f)) << "from == to";
  // touching at the start, moving along the face: 0
  EXPECT_EQ(sphereSweep(w.world, {-4.8f, 0, 0}, {-4.8f, 0, 3}, 0.3f), 0.0f);
}

TEST(SphereSweep, OnATriangleMeshAndWithTheFilter) {
  BulletWorld w;
  addMeshWallAtMinus5(w);
  w.addBox({-2.5f, -5, -5}, {-2, 5, 5}, kGlass, btBroadphaseProxy::AllFilter);
  EXPECT_NEAR(*sphereSweep(w.world, {0, 0, 0}, {-8, 0, 0}, 0.3f), 1.7f, 1e-3f);
  QueryFilter ignoreGlass;
  ignoreGlass.mask = btBroadphaseProxy::AllFilter ^ kGlass;
  EXPECT_NEAR(*sphereSweep(w.world, {0, 0, 0}, {-8, 0, 0}, 0.3f, ignoreGlass), 4.7f, 1e-3f);
  // a start touching only the glass: not touching once the glass is ignored
  EXPECT_EQ(sphereSweep(w.world, {-1.8f, 0, 0}, {-1.8f, 0, 3}, 0.3f), 0.0f);
  EXPECT_FALSE(sphereSweep(w.world, {-1.8f, 0, 0}, {-1.8f, 0, 3}, 0.3f, ignoreGlass));
}

TEST(SphereSweep, IsExactOnAPlacedMeshAtAnEdge) {
  // one triangle above y = 1 in its mesh's plane x = 0, the mesh turned half a turn about y
  // and moved by (-5, 0, 0): in the world the plane x = -5; the sweep along -x at y = 0 meets
  // the edge y = 1 where (x + 5)^2 + 1 = 1.25^2, x = -4.25
  BulletWorld w;
  btTransform at = btTransform::getIdentity();
  at.setOrigin(btVector3(-5, 0, 0));
  at.setRotation(btQuaternion(btVector3(0, 1, 0), btScalar(M_PI)));  // half a turn: x = 0 stays
  w.addTriangles({{0, 1, -3}, {0, 1, 3}, {0, 4, 0}}, at);            // half a turn keeps x = 0
  const auto d = sphereSweep(w.world, {0, 0, 0}, {-8, 0, 0}, 1.25f);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 4.25f, 1e-5f);
  const auto hit = sphereSweepHit(w.world, {0, 0, 0}, {-8, 0, 0}, 1.25f);
  ASSERT_TRUE(hit);
  // from the edge point (-5, 1, 0) to the centre (-4.25, 0, 0): (0.75, -1) / 1.25
  EXPECT_NEAR((hit->normal - V(0.6f, -0.8f, 0)).norm(), 0.0f, 1e-5f);
}

TEST(SphereSweep, MeetsAStaticPlaneAndAScaledMesh) {
  BulletWorld w;
  // the floor y = 0, as a plane; a sphere of 0.5 falling from y = 3 touches at y = 0.5
  w.add(std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0), btTransform::getIdentity());
  EXPECT_NEAR(*sphereSweep(w.world, {0, 3, 0}, {0, -3, 0}, 0.5f), 2.5f, 1e-5f);
  // a unit wall x = -1 (y, z in [-1, 1]) scaled by 5: the wall x = -5, y, z in [-5, 5]
  auto mesh = std::make_unique<btTriangleMesh>();  // outlives the world's shapes
  BulletWorld m;
  mesh->addTriangle(btVector3(-1, -1, -1), btVector3(-1, 1, -1), btVector3(-1, 1, 1));
  mesh->addTriangle(btVector3(-1, -1, -1), btVector3(-1, 1, 1), btVector3(-1, -1, 1));
  auto unit = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  auto scaled = std::make_unique<btScaledBvhTriangleMeshShape>(unit.get(), btVector3(5, 5, 5));
  m.own(std::move(unit));
  m.add(std::move(scaled), btTransform::getIdentity());
  EXPECT_NEAR(*sphereSweep(m.world, {0, 2, 0}, {-8, 2, 0}, 0.3f), 4.7f, 1e-5f);
  EXPECT_FALSE(sphereSweep(m.world, {0, 6, 0}, {-8, 6, 0}, 0.3f)) << "above the scaled wall";
}

TEST(SphereSweepHit, GivesTheNormalFacingTheSphere) {
  BulletWorld w;
  w.addBox({-6, -5, -5}, {-5, 5, 5});
  const auto hit = sphereSweepHit(w.world, {0, 0, 0}, {-8, 0, 0}, 0.16f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 4.84f, 1e-3f);
  EXPECT_NEAR((hit->normal - V(1, 0, 0)).norm(), 0.0f, 1e-3f);
  const auto start = sphereSweepHit(w.world, {-4.9f, 0, 0}, {-4.9f, 0, 3}, 0.16f);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->distance, 0.0f);
  EXPECT_NEAR((start->normal - V(1, 0, 0)).norm(), 0.0f, 1e-3f);
  EXPECT_FALSE(sphereSweepHit(w.world, {0, 0, 0}, {3, 0, 0}, 0.16f));
}

// A block (top y = 0) beside a wall (its face x = -5): a sphere of 0.16 at (-4.85, 0.005, 0) is
// 0.01 m into the wall's face and 0.155 m into the block's top, both from the front. Its way out
// is along the ways out of each weighted by the depth: (0.01, 0.155, 0) normalized =
// (0.064398, 0.997924, 0), up out of the block; the mean point of the two contacts,
// (-4.925, 0.0025, 0), gave (0.998891, 0.033296, 0), along the top, and the camera sank on into
// the block (66 frames up to 0.31 m deep on a generated level).
TEST(SphereSweepHit, LeavesAlongTheContactItIsDeepestIn) {
  BulletWorld w;
  w.addBox({-6, -5, -5}, {-5, 5, 5});
  w.addBox({-5, -5, -5}, {5, 0, 5});
  const auto start = sphereSweepHit(w.world, {-4.85f, 0.005f, 0}, {-4.85f, -3, 0}, 0.16f);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->distance, 0.0f);
  EXPECT_NEAR((start->normal - V(0.064398f, 0.997924f, 0)).norm(), 0.0f, 1e-4f);
}

// A wall 1 m thick as a closed mesh, its faces z = 0 (facing +z) and z = -1 (facing -z), one
// triangle each. A sphere of 0.16 whose centre came inside, 0.1 m from the back face, touches
// only that face, from behind: the way out is through it, -z (it was turned into the wall, +z,
// against a way out towards -z). Deeper inside, 0.5 m from each face, nothing touches and a
// sweep towards +z meets the front face from behind: clear (it was stopped 0.34 m on, held
// inside). From outside, at z = 1 towards -3, the front face stops it 0.84 m on with the normal
// +z, and touching it from outside at z = 0.1 gives 0 and +z, as before.
TEST(SphereSweepHit, LetsACentreInsideAClosedMeshLeave) {
  BulletWorld w;
  w.addTriangles({{-20, -20, 0}, {20, -20, 0}, {-20, 20, 0}});
  w.addTriangles({{-20, -20, -1}, {-20, 20, -1}, {20, -20, -1}});
  const SphereContacts inside = sphereContacts(w.world, {0, 0, -0.9f}, 0.16f);
  ASSERT_EQ(inside.count, 1);
  EXPECT_TRUE(inside.contacts[0].behind);
  const auto out = sphereSweepHit(w.world, {0, 0, -0.9f}, {0, 0, 2}, 0.16f);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->distance, 0.0f);
  EXPECT_NEAR((out->normal - V(0, 0, -1)).norm(), 0.0f, 1e-6f);
  EXPECT_FALSE(sphereSweepHit(w.world, {0, 0, -0.5f}, {0, 0, 2}, 0.16f));
  const auto outside = sphereSweepHit(w.world, {0, 0, 1}, {0, 0, -3}, 0.16f);
  ASSERT_TRUE(outside);
  EXPECT_NEAR(outside->distance, 0.84f, 1e-5f);
  EXPECT_NEAR((outside->normal - V(0, 0, 1)).norm(), 0.0f, 1e-6f);
  const SphereContacts touching = sphereContacts(w.world, {0, 0, 0.1f}, 0.16f);
  ASSERT_EQ(touching.count, 1);
  EXPECT_FALSE(touching.contacts[0].behind);
  const auto start = sphereSweepHit(w.world, {0, 0, 0.1f}, {0, 0, -3}, 0.16f);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->distance, 0.0f);
  EXPECT_NEAR((start->normal - V(0, 0, 1)).norm(), 0.0f, 1e-6f);
}

// A static plane's own triangles face down (Bullet's winding), yet it is solid below y = 0:
// it counts from either side. Touching it from 0.1 m above gives 0 and +Y; from 1 m above
// towards -3 it stops the sphere 0.84 m down, normal +Y. A mesh wall x = 1 wound to face +x
// (solid towards -x), mirrored by the scale (-1, 1, 1): the wall x = -1, facing -x, solid
// towards +x. From x = -3 towards 0 it stops the sphere 1.84 m on, normal -X; from x = 0
// (the solid side) towards -3 nothing counts.
TEST(SphereSweepHit, CountsAStaticPlaneAndAMirroredMeshFromTheirSolidSide) {
  BulletWorld w;
  w.add(std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0), btTransform::getIdentity());
  const auto touching = sphereSweepHit(w.world, {0, 0.1f, 0}, {3, 0.1f, 0}, 0.16f);
  ASSERT_TRUE(touching);
  EXPECT_EQ(touching->distance, 0.0f);
  EXPECT_NEAR((touching->normal - V(0, 1, 0)).norm(), 0.0f, 1e-6f);
  const auto falling = sphereSweepHit(w.world, {0, 1, 0}, {0, -3, 0}, 0.16f);
  ASSERT_TRUE(falling);
  EXPECT_NEAR(falling->distance, 0.84f, 1e-5f);
  EXPECT_NEAR((falling->normal - V(0, 1, 0)).norm(), 0.0f, 1e-5f);
  auto mesh = std::make_unique<btTriangleMesh>();  // outlives the world's shapes
  BulletWorld m;
  mesh->addTriangle(btVector3(1, -20, -20), btVector3(1, 40, -20), btVector3(1, -20, 40));
  auto unit = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
  auto mirrored = std::make_unique<btScaledBvhTriangleMeshShape>(unit.get(), btVector3(-1, 1, 1));
  m.own(std::move(unit));
  m.add(std::move(mirrored), btTransform::getIdentity());
  const auto wall = sphereSweepHit(m.world, {-3, 0, 0}, {0, 0, 0}, 0.16f);
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->distance, 1.84f, 1e-5f);
  EXPECT_NEAR((wall->normal - V(-1, 0, 0)).norm(), 0.0f, 1e-5f);
  EXPECT_FALSE(sphereSweepHit(m.world, {0, 0, 0}, {-3, 0, 0}, 0.16f)) << "from the solid side";
}

}  // namespace
}  // namespace gamecam::bullet
