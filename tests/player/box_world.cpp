// BoxWorld: triangulates boxes, ramps, floors and stairs into one btBvhTriangleMeshShape.
#include "box_world.h"

#include <cmath>

namespace gamecam::game::test {
namespace {

btVector3 bt(const Eigen::Vector3f& v) { return btVector3(v.x(), v.y(), v.z()); }

}  // namespace

BoxWorld::BoxWorld()
    : dispatcher_(&configuration_), world_(&dispatcher_, &broadphase_, &configuration_) {}

BoxWorld::~BoxWorld() {
  if (shape_) world_.removeCollisionObject(&object_);
}

void BoxWorld::triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                        const Eigen::Vector3f& c) {
  mesh_.addTriangle(bt(a), bt(b), bt(c));
}

void BoxWorld::quad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                    const Eigen::Vector3f& d) {
  triangle(a, b, c);
  triangle(a, c, d);
}

void BoxWorld::addBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  using V = Eigen::Vector3f;
  const V p000(lo.x(), lo.y(), lo.z()), p100(hi.x(), lo.y(), lo.z());
  const V p010(lo.x(), hi.y(), lo.z()), p110(hi.x(), hi.y(), lo.z());
  const V p001(lo.x(), lo.y(), hi.z()), p101(hi.x(), lo.y(), hi.z());
  const V p011(lo.x(), hi.y(), hi.z()), p111(hi.x(), hi.y(), hi.z());
  quad(p010, p011, p111, p110);  // top (+Y)
  quad(p000, p100, p101, p001);  // bottom (-Y)
  quad(p000, p001, p011, p010);  // -X
  quad(p100, p110, p111, p101);  // +X
  quad(p000, p010, p110, p100);  // -Z
  quad(p001, p101, p111, p011);  // +Z
}

void BoxWorld::addFloor(float minX, float minZ, float maxX, float maxZ, float y, float tile) {
  const int nx = static_cast<int>(std::ceil((maxX - minX) / tile));
  const int nz = static_cast<int>(std::ceil((maxZ - minZ) / tile));
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k) {
      const float x0 = minX + tile * i, x1 = std::fmin(maxX, x0 + tile);
      const float z0 = minZ + tile * k, z1 = std::fmin(maxZ, z0 + tile);
      quad({x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0});
    }
  }
}

void BoxWorld::addRamp(float minX, float minZ, float maxX, float maxZ, float bottomY, float topY) {
  using V = Eigen::Vector3f;
  const V b00(minX, bottomY, minZ), b10(maxX, bottomY, minZ);
  const V b01(minX, bottomY, maxZ), b11(maxX, bottomY, maxZ);
  const V t10(maxX, topY, minZ), t11(maxX, topY, maxZ);
  quad(b00, b01, t11, t10);  // the slope
  quad(b10, t10, t11, b11);  // the high end (+X)
  quad(b00, b10, b11, b01);  // bottom
  triangle(b00, t10, b10);   // -Z side
  triangle(b01, b11, t11);   // +Z side
}

void BoxWorld::addStairs(float x, float y, int count, float rise, float run, float width, float z) {
  for (int i = 0; i < count; ++i) {
    addBox({x + run * i, y, z - width / 2}, {x + run * count, y + rise * (i + 1), z + width / 2});
  }
}

btCollisionWorld& BoxWorld::world() {
  if (!shape_) {
    shape_ = std::make_unique<btBvhTriangleMeshShape>(&mesh_, true);
    object_.setCollisionShape(shape_.get());
    world_.addCollisionObject(&object_);
  }
  return world_;
}

}  // namespace gamecam::game::test
