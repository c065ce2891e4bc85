// PNG encoding entirely by stb_image_write, its own deflate included (kept for comparison
// in bench_output and for callers who want stb's smaller files).
#include <cstdlib>

#define STB_IMAGE_WRITE_STATIC  // private copy: another library may link its own stb
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

#include "png_encoders.h"

namespace gamecam::render::detail {

std::vector<std::uint8_t> encodePngStbDeflate(const Image& image) {
  int length = 0;
  unsigned char* png = stbi_write_png_to_mem(image.rgba.data(), image.width * 4, image.width,
                                             image.height, 4, &length);
  if (png == nullptr) return {};
  std::vector<std::uint8_t> bytes(png, png + length);
  std::free(png);
  return bytes;
}

}  // namespace gamecam::render::detail
