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
  // eta above the focus; f = -(rho, eta) / d aims at the focus, up = (-eta, rho) / d. The end
  // spheres' centres, z above the focus, lie w = (d^2 - eta z) / d deep and y = rho z / d up; a
  // sphere of radius r there spans the tan-heights (y w +- r sqrt(y^2 + w^2 - r^2)) / (w^2 - r^2)
  // (the lines through the eye touching it). The capsule's outline is their hull.
  const double dx = eye.x() - s.focus.x(), dz = eye.z() - s.focus.z();
  const double rho = std::sqrt(dx * dx + dz * dz);
  const double eta = eye.y() - s.focus.y();
  const double d2 = rho * rho + eta * eta;
  if (!(d2 > 1e-18)) return behind;
  const double d = std::sqrt(d2);
  const double r = s.radius;
  const double centres[2] = {s.feet.y() + r - s.focus.y(), s.feet.y() + s.height - r - s.focus.y()};
  double lo = 0.0, hi = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double z = centres[i];
    const double w = (d2 - eta * z) / d, y = rho * z / d;
    if (!(w - r >= lens.nearPlane)) return behind;  // the sphere reaches the near plane
    const double root = r * std::sqrt(std::max(0.0, y * y + w * w - r * r));
    const double den = w * w - r * r;
    const double top = (y * w + root) / den, bottom = (y * w - root) / den;
    lo = i == 0 ? bottom : std::min(lo, bottom);
    hi = i == 0 ? top : std::max(hi, top);
  }
  return std::min((hi - lo) / (2.0 * lens.tanHalfFovY), behind);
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

namespace {

// An upper bound on the tan-height extent of the subject's outline (screenHeightFrom() times
// 2 tan) from any eye `dist` from the focus, the end spheres' centres `a` and `b` (m, >= 0) from
// it, radius r. A centre z from the focus lies w >= dist - z deep, at most dist + z from the eye
// and |y| <= z up, so its sphere's tan-heights are at most T = (z w + r (dist + z)) / (w^2 - r^2)
// (decreasing in w) from the centre of the picture, and one sphere spans at most
// W = 2 r (dist + z) / (w^2 - r^2): the outline spans at most max(T(a) + T(b), W(max(a, b))).
// Decreasing in dist; infinite where a sphere may reach the eye.
double outlineBound(double dist, double a, double b, double r) {
  const auto tipOf = [&](double z) {
    const double w = dist - z;
    return w > r ? (z * w + r * (dist + z)) / (w * w - r * r)
                 : std::numeric_limits<double>::infinity();
  };
  const double m = std::max(a, b), w = dist - m;
  const double width =
      w > r ? 2.0 * r * (dist + m) / (w * w - r * r) : std::numeric_limits<double>::infinity();
  return std::max(tipOf(a) + tipOf(b), width);
}

constexpr double kRelative = 1e-9;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The bound's inputs: the end spheres' centres a and b from the focus, the radius, K.
struct BoundInputs {
  double a = 0.0, b = 0.0, r = 0.0, k = 0.0;
  bool valid = false;
};

BoundInputs boundInputs(const Subject& s, const Lens& lens, double limit) {
  BoundInputs in;
  in.r = s.radius;
  in.a = std::abs(s.feet.y() + s.height - in.r - s.focus.y());
  in.b = std::abs(s.feet.y() + in.r - s.focus.y());
  in.k = 2.0 * lens.tanHalfFovY * limit * (1.0 - kRelative);
  in.valid = in.k > 0.0 && std::isfinite(in.k) && std::isfinite(in.a) && std::isfinite(in.b) &&
             std::isfinite(in.r);
  return in;
}

// Where outlineBound() falls to k: it falls from infinity just beyond m + r, so bracketed by
// doubling, then bisected; infinity when that lies beyond any level's reach.
double outlineRoot(const BoundInputs& in) {
  const double m = std::max(in.a, in.b);
  double lo = m + in.r, hi = std::max(2.0 * (m + in.r), 1e-3);
  while (outlineBound(hi, in.a, in.b, in.r) > in.k) {
    lo = hi;
    hi *= 2.0;
    if (!(hi < 1e15)) return kInfinity;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (outlineBound(mid, in.a, in.b, in.r) > in.k ? lo : hi) = mid;
  }
  return hi;
}

double framedFromRoot(const Subject& s, const Lens& lens, double nearRadius, const BoundInputs& in,
                      double root) {
  const double r = in.r, m = std::max(in.a, in.b);
  const double bottom = s.feet.y() + r, top = s.feet.y() + s.height - r;
  const double across = std::hypot(s.feet.x() - s.focus.x(), s.feet.z() - s.focus.z());
  const double along = std::max(std::abs(s.focus.y() - bottom), std::abs(top - s.focus.y()));
  const double reach = std::hypot(across, along);
  const double scale =
      1.0 + s.focus.cwiseAbs().maxCoeff() + std::abs(s.feet.x()) + std::abs(s.feet.z());
  const double from =
      std::max({root, m + r + lens.nearPlane, reach + r + nearRadius}) * (1.0 + 4.0 * kRelative) +
      kRelative * scale;
  // the bound checked where it is returned (its own rounding)
  if (!std::isfinite(from) || !(outlineBound(from, in.a, in.b, r) <= in.k)) return kInfinity;
  return from;
}

}  // namespace

// From an eye d from the focus the outline spans at most outlineBound() (the end spheres at least
// d - max(a, b) deep): d where that meets K = 2 tan x limit frames the subject within the limit,
// and beyond max(a, b) + r + near no sphere reaches the near plane. The grown capsule's axis lies
// within `reach` of the focus: an eye further than reach + its radius is outside. Relative slack
// (the depths' margin over the near plane grows with d, so their rounding cannot matter) and
// absolute slack (the eye's coordinates) cover the rounding.
double surelyFramedFrom(const Subject& s, const Lens& lens, double limit, double nearRadius) {
  return SurelyFramed().from(s, lens, limit, nearRadius);
}

double SurelyFramed::from(const Subject& s, const Lens& lens, double limit, double nearRadius) {
  const BoundInputs in = boundInputs(s, lens, limit);
  if (!in.valid) return kInfinity;
  if (!(known_ && a_ == in.a && b_ == in.b && r_ == in.r && k_ == in.k)) {
    known_ = true;
    a_ = in.a;
    b_ = in.b;
    r_ = in.r;
    k_ = in.k;
    root_ = outlineRoot(in);
  }
  return framedFromRoot(s, lens, nearRadius, in, root_);
}

}  // namespace gamecam::detail
