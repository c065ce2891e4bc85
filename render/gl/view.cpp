// perspective(), lookAt() and directorViewport(): the view helpers of view.h and
// overlay.h.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include <gamecam/render/overlay.h>
#include <gamecam/render/view.h>

namespace gamecam::render {

Eigen::Matrix4f perspective(float fovYDeg, float aspect, float near, float far) {
  const float f = 1.0f / std::tan(0.5f * fovYDeg * 3.14159265358979323846f / 180.0f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0f * far * near / (near - far);
  m(3, 2) = -1.0f;
  return m;
}

Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

PixelRect directorViewport(const DirectorView& director, int width, int height) {
  if (!director.view.viewport.empty()) return director.view.viewport;
  const int margin = std::max(4, height / 60);
  const int border = std::max(0, director.borderWidth);
  PixelRect r;
  r.width = width / 3;
  r.height = height / 3;
  r.x = width - margin - border - r.width;
  r.y = height - margin - border - r.height;
  return r;
}

}  // namespace gamecam::render
