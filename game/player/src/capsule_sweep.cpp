// CapsuleSweep: capsule sweeps and rays against the level, skipping triggers and filtered objects.
#include "capsule_sweep.h"

namespace gamecam::game::detail {
namespace {

bool blocks(const btBroadphaseProxy* proxy, int group, int mask) {
  if ((proxy->m_collisionFilterGroup & mask) == 0 || (group & proxy->m_collisionFilterMask) == 0) {
    return false;
  }
  const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
  return object != nullptr && object->hasContactResponse();
}

// Closest convex hit on objects that respond to contacts.
struct ClosestSolidSweep : btCollisionWorld::ClosestConvexResultCallback {
  ClosestSolidSweep(const btVector3& from, const btVector3& to, int group, int mask)
      : ClosestConvexResultCallback(from, to) {
    m_collisionFilterGroup = group;
    m_collisionFilterMask = mask;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return blocks(proxy, m_collisionFilterGroup, m_collisionFilterMask);
  }
};

// Closest ray hit on objects that respond to contacts.
struct ClosestSolidRay : btCollisionWorld::ClosestRayResultCallback {
  ClosestSolidRay(const btVector3& from, const btVector3& to, int group, int mask)
      : ClosestRayResultCallback(from, to) {
    m_collisionFilterGroup = group;
    m_collisionFilterMask = mask;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return blocks(proxy, m_collisionFilterGroup, m_collisionFilterMask);
  }
};

}  // namespace

CapsuleSweep::CapsuleSweep(const btCollisionWorld& world, btScalar radius, btScalar height,
                           btScalar skin, int group, int mask)
    : world_(world),
      shape_(radius, height - 2 * radius),
      radius_(radius),
      skin_(skin),
      feetToCenter_(0, height / 2, 0),
      group_(group),
      mask_(mask) {}

SweepHit CapsuleSweep::sweep(const btVector3& fromFeet, const btVector3& toFeet) const {
  SweepHit result;
  const btVector3 motion = toFeet - fromFeet;
  if (motion.length2() < btScalar(1e-14)) return result;
  const btVector3 from = fromFeet + feetToCenter_;
  const btVector3 to = toFeet + feetToCenter_;
  ClosestSolidSweep callback(from, to, group_, mask_);
  btTransform fromTransform = btTransform::getIdentity();
  btTransform toTransform = btTransform::getIdentity();
  fromTransform.setOrigin(from);
  toTransform.setOrigin(to);
  world_.convexSweepTest(&shape_, fromTransform, toTransform, callback, -skin_);
  if (!callback.hasHit()) return result;
  btVector3 normal = callback.m_hitNormalWorld;
  const btScalar length = normal.length();
  if (!(length > btScalar(1e-6))) return result;  // degenerate contact: Bullet gave no direction
  normal /= length;
  result.hit = true;
  result.fraction = btMax(btScalar(0), btMin(btScalar(1), callback.m_closestHitFraction));
  result.normal = normal;
  result.point = callback.m_hitPointWorld;
  return result;
}

RayHit CapsuleSweep::ray(const btVector3& from, const btVector3& to) const {
  RayHit result;
  ClosestSolidRay callback(from, to, group_, mask_);
  world_.rayTest(from, to, callback);
  if (!callback.hasHit()) return result;
  btVector3 normal = callback.m_hitNormalWorld;
  const btScalar length = normal.length();
  if (!(length > btScalar(1e-6))) return result;
  result.hit = true;
  result.normal = normal / length;
  result.point = callback.m_hitPointWorld;
  return result;
}

}  // namespace gamecam::game::detail
