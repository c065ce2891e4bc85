// BoxWorld: a Bullet world of boxes, ramps, floors and stairs in one static triangle mesh.
#pragma once

#include <btBulletCollisionCommon.h>
#include <memory>

#include <Eigen/Core>

namespace gamecam::game::test {

/// A btCollisionWorld holding one btBvhTriangleMeshShape built from the shapes added, as a
/// level loader would make it. Add shapes first; world() builds the mesh on first use.
class BoxWorld {
 public:
  BoxWorld();
  ~BoxWorld();
  BoxWorld(const BoxWorld&) = delete;
  BoxWorld& operator=(const BoxWorld&) = delete;

  /// An axis-aligned box from `min` to `max` (m): 12 outward-facing triangles.
  void addBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max);
  /// A horizontal floor at height `y` over [minX, maxX] x [minZ, maxZ], cut into square tiles of
  /// side `tile` (m), so the player walks across many internal edges.
  void addFloor(float minX, float minZ, float maxX, float maxZ, float y, float tile);
  /// A solid wedge over [minX, maxX] x [minZ, maxZ] whose top slopes from `bottomY` at minX up
  /// to `topY` at maxX (m).
  void addRamp(float minX, float minZ, float maxX, float maxZ, float bottomY, float topY);
  /// A flight of `count` steps rising along +X from `x` at floor height `y`: each `rise` high and
  /// `run` deep, `width` wide centred on z = `z` (m).
  void addStairs(float x, float y, int count, float rise, float run, float width, float z = 0);

  /// The world (built on the first call; shapes added later are ignored).
  btCollisionWorld& world();

 private:
  void triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c);
  void quad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
            const Eigen::Vector3f& d);

  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  btTriangleMesh mesh_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
  btCollisionObject object_;
};

}  // namespace gamecam::game::test
