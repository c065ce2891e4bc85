// DecodeImage: one image file or in-memory image -> RGBA8 (row 0 at the top), with stb_image
// for the common formats and FreeImage for the rest (SGI RGB, DDS, TIFF, EXR, WebP, ...).
#pragma once

#include <cstddef>
#include <string>

#include <gamecam/render/scene_data.h>

namespace gamecam::game {

/// Thrown when neither decoder reads the image; what() says why (both decoders' reasons).
struct ImageDecodeError {
  std::string reason;
};

/// Decodes the file at `path`; image.source = path. Throws ImageDecodeError.
render::Image DecodeImageFile(const std::string& path);

/// Decodes `size` bytes of an encoded image (PNG, JPEG, DDS, ...); image.source = `source`.
/// Throws ImageDecodeError.
render::Image DecodeImageMemory(const unsigned char* data, std::size_t size,
                                const std::string& source);

/// The formats that are read, for messages.
const char* ReadableImageFormats();

}  // namespace gamecam::game
