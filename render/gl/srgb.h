// sRGB encoding of linear colours on the CPU (private): the framebuffer is plain RGBA8 and holds
// sRGB-encoded values, so every colour that reaches it without a shader (clear colours) or that
// the shaders take as it is (HUD colours) is encoded here.
#pragma once

#include <Eigen/Core>

namespace gamecam::render::detail {

/// The sRGB encoding (IEC 61966-2-1) of a linear value: 12.92 v up to 0.0031308, then
/// 1.055 v^(1/2.4) - 0.055; clamped to [0, 1].
float srgbEncode(float linear);

/// srgbEncode() of each channel: linear RGB in, sRGB-encoded RGB out, each in [0, 1].
Eigen::Vector3f srgbEncode(const Eigen::Vector3f& linear);

/// Linear RGBA to sRGB-encoded RGB with alpha clamped to [0, 1] as it is: the colour of
/// geometry blended in display (encoded) space, as the HUD is.
Eigen::Vector4f displayColor(const Eigen::Vector4f& linear);

}  // namespace gamecam::render::detail
