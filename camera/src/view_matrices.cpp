// View and projection matrices.
#include "view_matrices.h"

#include <cassert>
#include <cmath>

#include <Eigen/Geometry>

#include "angles.h"

namespace gamecam::detail {

Eigen::Matrix4d lookAlong(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward) {
  const Eigen::Vector3d f = forward.normalized();
  assert(std::abs(f.y()) < 1.0 - 1e-12 && "lookAlong needs a forward not parallel to +Y");
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fovYDeg, double aspect, double n, double f) {
  const double t = 1.0 / std::tan(0.5 * fovYDeg * kDegToRad);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

}  // namespace gamecam::detail
