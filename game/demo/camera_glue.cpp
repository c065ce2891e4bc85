// The camera glue: Bullet answers the camera's ray, sphere and sphere sweeps.
#include "camera_glue.h"

#include <algorithm>
#include <btBulletCollisionCommon.h>
#include <cmath>

namespace gamecam::game {

namespace {

bool validSweep(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float radius) {
  return from.allFinite() && to.allFinite() && std::isfinite(radius) && radius > 0.0f &&
         (to - from).norm() > 0.0f;
}

// Bullet's convex cast misses a sphere that already touches geometry at the start when it
// moves along or away from it: callers test the start itself first.
bool touchesAt(const CollisionWorld& world, const Eigen::Vector3f& center, float radius) {
  SphereContacts contacts;
  world.sphereContacts(center, radius, contacts);
  return contacts.count > 0;
}

// Bullet's closest-contact sweep of a sphere from `from` to `to` (its start not tested).
btCollisionWorld::ClosestConvexResultCallback bulletSweep(const CollisionWorld& world,
                                                          const Eigen::Vector3f& from,
                                                          const Eigen::Vector3f& to, float radius) {
  const btVector3 a(from.x(), from.y(), from.z());
  const btVector3 b(to.x(), to.y(), to.z());
  btTransform start = btTransform::getIdentity();
  btTransform end = btTransform::getIdentity();
  start.setOrigin(a);
  end.setOrigin(b);
  const btSphereShape shape(radius);
  btCollisionWorld::ClosestConvexResultCallback callback(a, b);
  world.bulletWorld().convexSweepTest(&shape, start, end, callback);
  return callback;
}

// The distance along from -> to at the callback's contact.
float contactDistance(const btCollisionWorld::ClosestConvexResultCallback& callback,
                      const Eigen::Vector3f& from, const Eigen::Vector3f& to) {
  return std::clamp(static_cast<float>(callback.m_closestHitFraction), 0.0f, 1.0f) *
         (to - from).norm();
}

// The sweep of a valid sphere whose start touches nothing.
std::optional<float> sweepFromClearStart(const CollisionWorld& world, const Eigen::Vector3f& from,
                                         const Eigen::Vector3f& to, float radius) {
  const auto callback = bulletSweep(world, from, to, radius);
  if (!callback.hasHit()) return std::nullopt;
  return contactDistance(callback, from, to);
}

}  // namespace

std::optional<SweepHit> sphereSweepHit(const CollisionWorld& world, const Eigen::Vector3f& from,
                                       const Eigen::Vector3f& to, float radius) {
  if (!validSweep(from, to, radius)) return std::nullopt;
  SphereContacts contacts;
  world.sphereContacts(from, radius, contacts);
  if (contacts.count > 0) {  // touching at the start: away from the contacts' mean point
    const Eigen::Vector3f away = from - contacts.avgPoint;
    return SweepHit{
        0.0f, away.norm() > 1e-6f ? Eigen::Vector3f(away.normalized()) : Eigen::Vector3f::Zero()};
  }
  const auto callback = bulletSweep(world, from, to, radius);
  if (!callback.hasHit()) return std::nullopt;
  const btVector3& n = callback.m_hitNormalWorld;
  Eigen::Vector3f normal(n.x(), n.y(), n.z());
  if ((to - from).dot(normal) > 0.0f) normal = -normal;  // facing the sphere
  return SweepHit{contactDistance(callback, from, to), normal.norm() > 1e-6f
                                                           ? Eigen::Vector3f(normal.normalized())
                                                           : Eigen::Vector3f::Zero()};
}

std::optional<float> sphereSweep(const CollisionWorld& world, const Eigen::Vector3f& from,
                                 const Eigen::Vector3f& to, float radius) {
  if (!validSweep(from, to, radius)) return std::nullopt;
  if (touchesAt(world, from, radius)) return 0.0f;
  return sweepFromClearStart(world, from, to, radius);
}

std::optional<float> CameraGlue::sweepContact(const Eigen::Vector3f& from,
                                              const Eigen::Vector3f& to, float radius) {
  if (!(from == testedStart_) || radius != testedRadius_) {
    testedStart_ = from;
    testedRadius_ = radius;
    startTouches_ = touchesAt(world_, from, radius);
  }
  return startTouches_ ? std::optional<float>(0.0f) : sweepFromClearStart(world_, from, to, radius);
}

void CameraGlue::reportSweeps(GameCamera& camera, GlueReport& out) {
  testedStart_ = Eigen::Vector3f(NAN, NAN, NAN);  // the level may have changed since
  for (const SweepKind kind :
       {SweepKind::Desired, SweepKind::Current, SweepKind::Ahead, SweepKind::Path}) {
    const SphereSweep sweep = camera.sphereSweep(kind);
    if (!validSweep(sweep.from, sweep.to, sweep.radius)) continue;
    ++out.sweepsTested;
    const std::optional<float> contact = sweepContact(sweep.from, sweep.to, sweep.radius);
    const float length = (sweep.to - sweep.from).norm();
    camera.setSweepResult(kind, contact ? *contact : length);
    if (contact) {
      switch (kind) {
        case SweepKind::Desired:
          out.desiredSweepContact = *contact;
          break;
        case SweepKind::Current:
          out.currentSweepContact = *contact;
          break;
        case SweepKind::Ahead:
          out.aheadSweepContact = *contact;
          break;
        case SweepKind::Path:
          out.pathSweepContact = *contact;
          break;
        case SweepKind::Motion:  // reportMotion()'s
          break;
      }
    }
  }
}

void CameraGlue::reportMotion(GameCamera& camera, GlueReport& out) {
  const SphereSweep sweep = camera.sphereSweep(SweepKind::Motion);
  if (!validSweep(sweep.from, sweep.to, sweep.radius)) return;
  ++out.sweepsTested;
  const std::optional<SweepHit> hit = sphereSweepHit(world_, sweep.from, sweep.to, sweep.radius);
  if (hit) {
    out.motionSweepContact = hit->distance;
    camera.setSweepResult(SweepKind::Motion, hit->distance, hit->normal);
  } else {
    camera.setSweepResult(SweepKind::Motion, (sweep.to - sweep.from).norm());
  }
}

void CameraGlue::reportProbes(GameCamera& camera, GlueReport& out) {
  for (int i = 0; i < camera.viewProbeCount(); ++i) {
    const ViewProbe& p = camera.viewProbe(i);
    if (!validSweep(p.from, p.to, p.radius)) continue;
    ++out.probesTested;
    const float length = (p.to - p.from).norm();
    const std::optional<float> contact = sweepContact(p.from, p.to, p.radius);
    const float free = contact ? *contact : length;
    const Eigen::Vector3f stop = p.from + (p.to - p.from) * (free / length);
    std::uint32_t blocked = 0;
    for (int k = 0; k < p.targetCount && k < kMaxProbeTargets; ++k) {
      ++out.probeRays;
      if (world_.segmentBlocked(stop, p.targets[k])) blocked |= 1u << k;
    }
    camera.setViewProbeResult(i, free, blocked);
  }
}

void CameraGlue::reportRay(GameCamera& camera, GlueReport& out) {
  const Ray ray = camera.intersectionRay();
  if (ray.maxT > 0.0f) {
    out.rayTested = true;
    const std::optional<float> t = world_.rayCast(ray.position, ray.direction, ray.maxT);
    if (t && *t > 0.0f && *t < ray.maxT) {
      camera.setRayCastParameter(*t);
      out.rayHit = *t;
    }
  }
}

void CameraGlue::reportSphere(GameCamera& camera, GlueReport& out) {
  const BoundingSphere sphere = camera.boundingSphere();
  if (sphere.radius > 0.0f) {
    const bool moved = previousCenter_ && (sphere.center - *previousCenter_).norm() > sphere.radius;
    if (moved) {
      const SphereContactAlong along =
          world_.firstContactAlong(*previousCenter_, sphere.center, sphere.radius);
      out.substeps = along.substepCount;
      if (along.found) {
        out.sphereContacts = along.contacts.count;
        out.avgPoint = along.contacts.avgPoint;
        out.substep = along.substepPosition;
      }
    } else {
      out.substeps = 1;
      world_.sphereContacts(sphere.center, sphere.radius, contacts_);
      if (contacts_.count > 0) {
        out.sphereContacts = contacts_.count;
        out.avgPoint = contacts_.avgPoint;
        out.substep = sphere.center;
      }
    }
    if (out.sphereContacts > 0) {
      camera.setCollisionParameter(out.avgPoint, out.substep);
      out.sphereReported = true;
    }
  }
  previousCenter_ = sphere.center;
}

}  // namespace gamecam::game
