// CameraQueries: each of the camera's published queries answered through the world queries.
#include <gamecam/bullet/camera_queries.h>

namespace gamecam::bullet {

std::optional<float> CameraQueries::sweepContact(const Eigen::Vector3f& from,
                                                 const Eigen::Vector3f& to, float radius) {
  if (!(from == testedStart_) || radius != testedRadius_) {
    testedStart_ = from;
    testedRadius_ = radius;
    sphereContacts(world_, from, radius, contacts_, filter_);
    startTouches_ = contacts_.count > 0;
  }
  return startTouches_ ? std::optional<float>(0.0f)
                       : sphereSweepFromClearStart(world_, from, to, radius, filter_);
}

void CameraQueries::answerSweeps(GameCamera& camera, QueryReport& out) {
  testedStart_ = Eigen::Vector3f(NAN, NAN, NAN);  // the world may have changed since
  for (const SweepKind kind :
       {SweepKind::Desired, SweepKind::Current, SweepKind::Ahead, SweepKind::Path}) {
    const SphereSweep sweep = camera.sphereSweep(kind);
    if (!validSweep(sweep.from, sweep.to, sweep.radius)) continue;
    ++out.sweepsTested;
    const std::optional<float> contact = sweepContact(sweep.from, sweep.to, sweep.radius);
    const float length = (sweep.to - sweep.from).norm();
    camera.setSweepResult(kind, contact ? *contact : length);
    if (!contact) continue;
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
      case SweepKind::Motion:  // answerMotion()'s
        break;
    }
  }
}

void CameraQueries::answerMotion(GameCamera& camera, QueryReport& out) {
  const SphereSweep sweep = camera.sphereSweep(SweepKind::Motion);
  if (!validSweep(sweep.from, sweep.to, sweep.radius)) return;
  ++out.sweepsTested;
  const std::optional<SweepHit> hit =
      sphereSweepHit(world_, sweep.from, sweep.to, sweep.radius, filter_);
  if (hit) {
    out.motionSweepContact = hit->distance;
    camera.setSweepResult(SweepKind::Motion, hit->distance, hit->normal);
  } else {
    camera.setSweepResult(SweepKind::Motion, (sweep.to - sweep.from).norm());
  }
}

void CameraQueries::answerProbes(GameCamera& camera, QueryReport& out) {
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
      if (segmentBlocked(world_, stop, p.targets[k], filter_)) blocked |= 1u << k;
    }
    camera.setViewProbeResult(i, free, blocked);
  }
}

void CameraQueries::answerRay(GameCamera& camera, QueryReport& out) {
  const Ray ray = camera.intersectionRay();
  if (!(ray.maxT > 0.0f)) return;
  out.rayTested = true;
  const std::optional<float> t = rayCast(world_, ray.position, ray.direction, ray.maxT, filter_);
  if (t && *t > 0.0f && *t < ray.maxT) {
    camera.setRayCastParameter(*t);
    out.rayHit = *t;
  }
}

void CameraQueries::answerSphere(GameCamera& camera, QueryReport& out) {
  const BoundingSphere sphere = camera.boundingSphere();
  if (sphere.radius > 0.0f) {
    const bool moved = previousCenter_ && (sphere.center - *previousCenter_).norm() > sphere.radius;
    if (moved) {
      const SphereContactAlong along =
          firstContactAlong(world_, *previousCenter_, sphere.center, sphere.radius, filter_);
      out.substeps = along.substepCount;
      if (along.found) {
        out.sphereContacts = along.contacts.count;
        out.avgPoint = along.contacts.avgPoint;
        out.substep = along.substepPosition;
      }
    } else {
      out.substeps = 1;
      sphereContacts(world_, sphere.center, sphere.radius, contacts_, filter_);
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

}  // namespace gamecam::bullet
