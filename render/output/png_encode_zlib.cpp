// PNG encoding with stb_image_write's filters and zlib's compress2() as the deflate stage.
// stb's own deflate writes only ~8 frames/s at 1280x720; zlib level 1 is several times faster.
#include <cstdlib>
#include <zlib.h>

#include "png_encoders.h"

namespace {
// The level for the current call; stb passes its own quality (8) which we ignore.
thread_local int tZlibLevel = 1;
}  // namespace

// Called by stb_image_write through STBIW_ZLIB_COMPRESS; the result is freed with free().
static unsigned char* gamecamZlibCompress(unsigned char* data, int dataLen, int* outLen,
                                          int /*stbQuality*/) {
  uLongf size = compressBound(static_cast<uLong>(dataLen));
  auto* out = static_cast<unsigned char*>(std::malloc(size));
  if (out == nullptr) return nullptr;
  if (compress2(out, &size, data, static_cast<uLong>(dataLen), tZlibLevel) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *outLen = static_cast<int>(size);
  return out;
}

#define STBIW_ZLIB_COMPRESS gamecamZlibCompress
#define STB_IMAGE_WRITE_STATIC  // private copy: another library may link its own stb
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

namespace gamecam::render::detail {

std::vector<std::uint8_t> encodePngZlib(const Image& image, int level) {
  tZlibLevel = level;
  int length = 0;
  unsigned char* png = stbi_write_png_to_mem(image.rgba.data(), image.width * 4, image.width,
                                             image.height, 4, &length);
  if (png == nullptr) return {};
  std::vector<std::uint8_t> bytes(png, png + length);
  std::free(png);
  return bytes;
}

}  // namespace gamecam::render::detail
