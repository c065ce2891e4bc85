// The camera's shot model: subject capsule, sight targets, screen height, inside.
#include "shot_model.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "angles.h"

namespace gamecam::detail {

Subject subjectAt(const Eigen::Vector3d& focus, const SubjectSettings& s) {
  Subject subject;
  subject.focus = focus;
  subject.feet = focus - Eigen::Vector3d(0, s.focusHeight, 0);
  subject.radius = s.radius;
  subject.height = std::max(double(s.height), 2.0 * s.radius);
  return subject;
}

void sightTargets(const Subject& s, const Eigen::Vector3d& eye, Eigen::Vector3f* out) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  const double r = s.radius, h = s.height;
  const Eigen::Vector3d mid = s.feet + up * (0.5 * h);
  Eigen::Vector3d side = up.cross(mid - eye);
  side = side.norm() > 1e-6 ? Eigen::Vector3d(side.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d points[kSightTargets] = {s.feet,
                                                 s.feet + up * r,
                                                 mid,
                                                 s.feet + up * (h - r),
                                                 s.feet + up * h,
                                                 mid + side * (0.9 * r),
                                                 mid - side * (0.9 * r)};
  for (int i = 0; i < kSightTargets; ++i) out[i] = points[i].cast<float>();
}

double screenHeightFrom(const Subject& s, const Eigen::Vector3d& eye, const Lens& lens,
                        double behind) {
  const Eigen::Vector3d toFocus = s.focus - eye;
  const double d = toFocus.norm();
  if (!(d > 1e-9)) return behind;
  const Eigen::Vector3d f = toFocus / d;
  Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitY());
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();  // straight above or below
  const Eigen::Vector3d u = right.normalized().cross(f);
  const Eigen::Vector3d crown = s.feet + Eigen::Vector3d(0, s.height, 0) - eye;
  const Eigen::Vector3d feet = s.feet - eye;
  const double zc = crown.dot(f), zf = feet.dot(f);
  if (zc < lens.nearPlane || zf < lens.nearPlane) return behind;
  const double extent = std::abs(crown.dot(u) / zc - feet.dot(u) / zf) / (2.0 * lens.tanHalfFovY);
  return std::min(extent, behind);
}

double openShotHeight(const Subject& s, double distance, double angleDeg, const Lens& lens) {
  const double a = angleDeg * kDegToRad;
  const Eigen::Vector3d eye = s.focus + distance * Eigen::Vector3d(-std::cos(a), std::sin(a), 0);
  return screenHeightFrom(s, eye, lens);
}

bool insideSubject(const Subject& s, const Eigen::Vector3d& eye, double nearRadius) {
  const double bottom = s.feet.y() + s.radius, top = s.feet.y() + s.height - s.radius;
  const Eigen::Vector3d nearest(s.feet.x(), clamp(eye.y(), bottom, top), s.feet.z());
  return (eye - nearest).norm() < s.radius + nearRadius;
}

}  // namespace gamecam::detail
