// The camera's shot model: subject capsule, sight targets, screen height, inside.
#include "shot_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  // In the vertical plane through the subject's axis and the eye: the eye rho from the axis and
  // eta above the focus; f = -(rho, eta) / d aims at the focus, up = (-eta, rho) / d. The crown,
  // hc above the focus, lies at depth (d^2 - eta hc) / d and height rho hc / d; the feet, hf
  // below it, at (d^2 + eta hf) / d and -rho hf / d.
  const double dx = eye.x() - s.focus.x(), dz = eye.z() - s.focus.z();
  const double rho = std::sqrt(dx * dx + dz * dz);
  const double eta = eye.y() - s.focus.y();
  const double d2 = rho * rho + eta * eta;
  if (!(d2 > 1e-18)) return behind;
  const double d = std::sqrt(d2);
  const double hc = s.feet.y() + s.height - s.focus.y(), hf = s.focus.y() - s.feet.y();
  const double zc = d2 - eta * hc, zf = d2 + eta * hf;  // depths times d
  if (zc < lens.nearPlane * d || zf < lens.nearPlane * d) return behind;
  const double extent = rho * std::abs(hc / zc + hf / zf) / (2.0 * lens.tanHalfFovY);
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

double surelyFramedFrom(const Subject& s, const Lens& lens, double limit, double nearRadius) {
  // From an eye d from the focus (rho <= d across, |eta| <= d above) the depths times d in
  // screenHeightFrom() are at least d (d - a) and d (d - b), a and b the crown's and the feet's
  // distances from the focus, so the extent is at most (a / (d - a) + b / (d - b)) / (2 tan):
  // d at or beyond the larger root of a / (d - a) + b / (d - b) = K frames the subject within
  // K / (2 tan) and, beyond max(a, b) + near, nothing lies behind the near plane. The grown
  // capsule's axis lies within `reach` of the focus: an eye further than reach + its radius is
  // outside. Relative slack (the depths' margin over the near plane grows with d, so their
  // rounding cannot matter) and absolute slack (the eye's coordinates) cover the rounding.
  constexpr double kRelative = 1e-9;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const double a = std::abs(s.feet.y() + s.height - s.focus.y());
  const double b = std::abs(s.focus.y() - s.feet.y());
  const double k = 2.0 * lens.tanHalfFovY * limit * (1.0 - kRelative);
  if (!(k > 0.0) || !std::isfinite(k) || !std::isfinite(a) || !std::isfinite(b)) return kInfinity;
  const double root =
      ((k + 1.0) * (a + b) + std::sqrt((k + 1.0) * (k + 1.0) * (a - b) * (a - b) + 4.0 * a * b)) /
      (2.0 * k);
  const double bottom = s.feet.y() + s.radius, top = s.feet.y() + s.height - s.radius;
  const double across = std::hypot(s.feet.x() - s.focus.x(), s.feet.z() - s.focus.z());
  const double along = std::max(std::abs(s.focus.y() - bottom), std::abs(top - s.focus.y()));
  const double reach = std::hypot(across, along);
  const double scale =
      1.0 + s.focus.cwiseAbs().maxCoeff() + std::abs(s.feet.x()) + std::abs(s.feet.z());
  const double from =
      std::max({root, std::max(a, b) + lens.nearPlane, reach + s.radius + nearRadius}) *
          (1.0 + 4.0 * kRelative) +
      kRelative * scale;
  // the root checked as computed (its own rounding)
  if (!std::isfinite(from) || !(a / (from - a) + b / (from - b) <= k)) return kInfinity;
  return from;
}

}  // namespace gamecam::detail
