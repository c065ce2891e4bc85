// A btCollisionWorld for the adapter's tests, with helpers adding boxes, single triangles (as
// a btBvhTriangleMeshShape), planes and compounds that the world owns.
#pragma once

#include <btBulletCollisionCommon.h>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace gamecam::bullet::test {

inline btVector3 Bt(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

class BulletWorld {
 public:
  BulletWorld() = default;
  ~BulletWorld() {
    for (auto& o : objects_) world.removeCollisionObject(o.get());
  }
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  /// An axis-aligned box from lo to hi (m), static, in `group` (Bullet's static defaults).
  btCollisionObject& addBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                            int group = btBroadphaseProxy::StaticFilter,
                            int mask = btBroadphaseProxy::AllFilter ^
                                       btBroadphaseProxy::StaticFilter) {
    auto shape = std::make_unique<btBoxShape>(Bt((hi - lo) * 0.5f));
    btTransform at = btTransform::getIdentity();
    at.setOrigin(Bt((lo + hi) * 0.5f));
    return add(std::move(shape), at, group, mask);
  }

  /// Triangles (3 corners each) in one btBvhTriangleMeshShape, placed at `at`.
  btCollisionObject& addTriangles(const std::vector<Eigen::Vector3f>& corners,
                                  const btTransform& at = btTransform::getIdentity(),
                                  int group = btBroadphaseProxy::StaticFilter,
                                  int mask = btBroadphaseProxy::AllFilter ^
                                             btBroadphaseProxy::StaticFilter) {
    auto mesh = std::make_unique<btTriangleMesh>();
    for (std::size_t i = 0; i + 2 < corners.size(); i += 3) {
      mesh->addTriangle(Bt(corners[i]), Bt(corners[i + 1]), Bt(corners[i + 2]));
    }
    auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    meshes_.push_back(std::move(mesh));
    return add(std::move(shape), at, group, mask);
  }

  /// Any shape the world then owns.
  btCollisionObject& add(std::unique_ptr<btCollisionShape> shape, const btTransform& at,
                         int group = btBroadphaseProxy::StaticFilter,
                         int mask = btBroadphaseProxy::AllFilter ^
                                    btBroadphaseProxy::StaticFilter) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(at);
    world.addCollisionObject(object.get(), group, mask);
    shapes_.push_back(std::move(shape));
    objects_.push_back(std::move(object));
    return *objects_.back();
  }

  /// Keeps a compound's children alive.
  btCollisionShape& own(std::unique_ptr<btCollisionShape> shape) {
    shapes_.push_back(std::move(shape));
    return *shapes_.back();
  }

 private:
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_{&configuration_};
  btDbvtBroadphase broadphase_;

 public:
  btCollisionWorld world{&dispatcher_, &broadphase_, &configuration_};

 private:
  std::vector<std::unique_ptr<btTriangleMesh>> meshes_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
};

}  // namespace gamecam::bullet::test
