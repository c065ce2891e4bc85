// sRGB encoding of linear colours on the CPU.
#include "srgb.h"

#include <algorithm>
#include <cmath>

namespace gamecam::render::detail {

float srgbEncode(float linear) {
  const float v = std::clamp(linear, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

Eigen::Vector3f srgbEncode(const Eigen::Vector3f& linear) {
  return {srgbEncode(linear[0]), srgbEncode(linear[1]), srgbEncode(linear[2])};
}

Eigen::Vector4f displayColor(const Eigen::Vector4f& linear) {
  const Eigen::Vector3f rgb = srgbEncode(Eigen::Vector3f(linear.head<3>()));
  return {rgb[0], rgb[1], rgb[2], std::clamp(linear[3], 0.0f, 1.0f)};
}

}  // namespace gamecam::render::detail
