// OpenGL view (look-at, +Y up) and perspective projection matrices.
#pragma once

#include <Eigen/Core>

namespace gamecam::detail {

/// Look-at from `eye` along unit `forward` with up +Y; the camera looks down its -Z.
/// `forward` must not be parallel to +Y (the pitch limit of 89.9 deg ensures it).
Eigen::Matrix4d lookAlong(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward);
/// Perspective with vertical field of view (degrees), OpenGL clip depth [-1, 1].
Eigen::Matrix4d perspective(double fovYDeg, double aspect, double nearPlane, double farPlane);

}  // namespace gamecam::detail
