// Private: the two PNG encoders (zlib-backed and stb's own deflate), each in its own
// translation unit because stb_image_write picks its compressor at compile time.
#pragma once

#include <cstdint>
#include <vector>

#include <gamecam/render/scene_data.h>

namespace gamecam::render::detail {

/// PNG bytes compressed by zlib's compress2() at `level` (0..9); empty on failure.
std::vector<std::uint8_t> encodePngZlib(const Image& image, int level);

/// PNG bytes compressed by stb_image_write's built-in deflate (quality 8); empty on failure.
std::vector<std::uint8_t> encodePngStbDeflate(const Image& image);

}  // namespace gamecam::render::detail
