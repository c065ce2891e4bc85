// The shot-quality judge: capsule samples, frustum, occlusion, framing.
#include "shot_quality.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace gamecam::game {

namespace {

Eigen::Vector4f clip(const ShotView& view, const Eigen::Vector3f& p) {
  return view.projection * (view.view * p.homogeneous());
}

// In front of the eye by more than a hair: a point on the eye plane has no picture position.
bool inFront(const Eigen::Vector4f& c) { return c.w() > 1e-6f; }

// The near plane's distance of an OpenGL perspective projection, m (0 for any other matrix).
float nearPlaneOf(const Eigen::Matrix4f& p) {
  const float d = p(2, 2) - 1.0f;
  return p(3, 2) == -1.0f && d != 0.0f ? std::max(0.0f, p(2, 3) / d) : 0.0f;
}

}  // namespace

std::array<Eigen::Vector3f, kShotSamples> shotSamples(const PlayerCapsule& capsule,
                                                      const Eigen::Vector3f& eye,
                                                      const Eigen::Vector3f& right) {
  std::array<Eigen::Vector3f, kShotSamples> s;
  const float r = std::max(capsule.radius, 0.0f);
  const float h = std::max(capsule.height, 2.0f * r);
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3f axis = capsule.feet + up * (r + (h - 2.0f * r) * float(i) / 4.0f);
    Eigen::Vector3f side = up.cross(axis - eye);  // horizontal, across the line of sight
    if (side.norm() < 1e-4f) side = right;        // straight above or below: the camera's right
    side.normalize();
    s[i] = axis;
    s[5 + i] = axis + side * (0.9f * r);
    s[10 + i] = axis - side * (0.9f * r);
  }
  s[15] = capsule.feet + up * h;
  s[16] = capsule.feet;
  return s;
}

Eigen::Vector3f sightStart(const ShotView& view, const Eigen::Vector3f& p, float nearPlane) {
  const float depth = -(view.view * p.homogeneous()).z();  // along the view axis
  if (!(depth > nearPlane) || !(nearPlane > 0.0f)) return view.eye;
  return view.eye + (p - view.eye) * (nearPlane / depth);
}

bool inFrustum(const ShotView& view, const Eigen::Vector3f& p) {
  const Eigen::Vector4f c = clip(view, p);
  return inFront(c) && c.z() >= -c.w() && std::abs(c.x()) <= c.w() && std::abs(c.y()) <= c.w();
}

float screenHeight(const ShotView& view, const PlayerCapsule& capsule, const ShotRules& rules) {
  // The capsule's outline on the picture is the hull of its two end spheres' outlines; a sphere
  // of radius r centred y up and w deep in the camera's frame spans tan-heights t (picture y =
  // t / tan(fov/2)) between the planes through the eye and its right axis that touch it:
  // (y - t w)^2 = r^2 (1 + t^2), t = (y w +- r sqrt(y^2 + w^2 - r^2)) / (w^2 - r^2).
  const double r = std::max(capsule.radius, 0.0f);
  const double h = std::max(capsule.height, 2.0f * capsule.radius);
  const double near = nearPlaneOf(view.projection);
  const double scale = view.projection(1, 1);  // 1 / tan(fov / 2): tan-heights to NDC
  double lo = 0.0, hi = 0.0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3f centre = capsule.feet + Eigen::Vector3f(0, float(i == 0 ? r : h - r), 0);
    const Eigen::Vector3f c = (view.view * centre.homogeneous()).head<3>();
    const double y = c.y(), w = -double(c.z());
    if (!(w - r > near) || !(w > 1e-6)) return rules.behindScreenHeight;  // reaches the near plane
    const double root = r * std::sqrt(std::max(0.0, y * y + w * w - r * r));
    const double d = w * w - r * r;
    const double top = (y * w + root) / d, bottom = (y * w - root) / d;
    lo = i == 0 ? bottom : std::min(lo, bottom);
    hi = i == 0 ? top : std::max(hi, top);
  }
  const double extent = (hi - lo) * scale / 2.0;
  return static_cast<float>(std::min(extent, double(rules.behindScreenHeight)));
}

float openSpaceScreenHeight(const PlayerCapsule& capsule, const Eigen::Vector3f& focus,
                            float distance, float angleDeg, const Eigen::Matrix4f& projection) {
  const float a = angleDeg * 3.14159265f / 180.0f;
  // behind the player along -X; the judgement does not depend on the heading
  const Eigen::Vector3f eye = focus + distance * Eigen::Vector3f(-std::cos(a), std::sin(a), 0.0f);
  const Eigen::Vector3f f = (focus - eye).normalized();
  const Eigen::Vector3f s = f.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f u = s.cross(f);
  ShotView v;
  v.eye = eye;
  v.projection = projection;
  v.view << s.x(), s.y(), s.z(), -s.dot(eye), u.x(), u.y(), u.z(), -u.dot(eye), -f.x(), -f.y(),
      -f.z(), f.dot(eye), 0, 0, 0, 1;
  return screenHeight(v, capsule);
}

float allowedScreenHeight(const PlayerCapsule& capsule, const Eigen::Vector3f& focus,
                          float tpcDistance, float tpcAngleDeg, const Eigen::Matrix4f& projection,
                          const ShotRules& rules) {
  const float open = openSpaceScreenHeight(capsule, focus, tpcDistance, tpcAngleDeg, projection);
  return std::max(rules.maxScreenHeight, rules.closeShotSlack * open);
}

bool eyeInsidePlayer(const Eigen::Vector3f& eye, float nearRadius, const Eigen::Vector3f& feet,
                     float radius, float height) {
  const float r = std::max(radius, 0.0f);
  const float h = std::max(height, 2.0f * r);
  const float bottom = feet.y() + r, top = feet.y() + h - r;  // the axis' end points
  const Eigen::Vector3f nearest(feet.x(), std::clamp(eye.y(), bottom, top), feet.z());
  return (eye - nearest).norm() < r + std::max(nearRadius, 0.0f);
}

ShotQuality judgeShot(const CollisionWorld& world, const ShotView& view, const ShotSubject& subject,
                      const ShotRules& rules) {
  ShotQuality q;
  const Eigen::Vector3f right = view.view.block<1, 3>(0, 0).transpose();
  int seen = 0;
  const float nearPlane = nearPlaneOf(view.projection);
  for (const Eigen::Vector3f& p : shotSamples(subject.capsule, view.eye, right)) {
    if (inFrustum(view, p) && !world.segmentBlocked(sightStart(view, p, nearPlane), p)) ++seen;
  }
  q.seenFraction = float(seen) / float(kShotSamples);
  q.screenHeight = screenHeight(view, subject.capsule, rules);
  q.judged = subject.mode != CamMode::FirstPerson;
  if (!q.judged) return q;
  if (q.seenFraction < rules.minSeenFraction) q.faults |= kShotUnseen;
  const PlayerCapsule& c = subject.capsule;
  if (eyeInsidePlayer(view.eye, subject.nearRadius, c.feet, c.radius, c.height)) {
    q.faults |= kShotInside;
  }
  if (subject.mode == CamMode::ThirdPerson) {
    q.allowedHeight = allowedScreenHeight(c, subject.focus, subject.tpcDistance,
                                          subject.tpcAngleDeg, view.projection, rules);
    if (q.screenHeight > q.allowedHeight) q.faults |= kShotClose;
  }
  return q;
}

const char* shotFaultName(unsigned faults) {
  static const char* const kNames[8] = {
      "-",     "unseen",       "inside",       "unseen+inside",
      "close", "unseen+close", "inside+close", "unseen+inside+close"};
  return kNames[faults & 7u];
}

}  // namespace gamecam::game
