// A 3D view (view and projection matrices, OpenGL conventions) and the pixel
// rectangle it is drawn into.
#pragma once

#include <Eigen/Core>

namespace gamecam::render {

/// A rectangle in framebuffer pixels; origin at the top-left corner, y down (the
/// same rows as Image).
struct PixelRect {
  int x = 0;       ///< pixels from the left edge
  int y = 0;       ///< pixels from the top edge
  int width = 0;   ///< pixels
  int height = 0;  ///< pixels
  bool empty() const { return width <= 0 || height <= 0; }
  bool contains(int px, int py) const {
    return px >= x && py >= y && px < x + width && py < y + height;
  }
};

/// A camera for one picture. OpenGL conventions: the eye looks down -Z with +Y up,
/// clip-space depth in [-w, w] (what gamecam::GameCamera's matrices are).
struct View {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();        ///< world -> eye, metres
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();  ///< eye -> clip
  PixelRect viewport;  ///< where it is drawn; empty: the whole framebuffer
};

/// A right-handed perspective projection like gluPerspective.
/// fovYDeg: vertical field of view, degrees; aspect: width / height; near, far: metres.
Eigen::Matrix4f perspective(float fovYDeg, float aspect, float near, float far);

/// A view matrix at `eye` looking at `target`, `up` roughly up (like gluLookAt).
Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up = Eigen::Vector3f::UnitY());

}  // namespace gamecam::render
