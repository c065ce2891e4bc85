// The camera glue: Bullet answers the camera's ray and sphere.
#include "camera_glue.h"

namespace gamecam::game {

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

void CameraGlue::reportSphere(GameCamera& camera, bool test, GlueReport& out) {
  const BoundingSphere sphere = camera.boundingSphere();
  if (test && sphere.radius > 0.0f) {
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
