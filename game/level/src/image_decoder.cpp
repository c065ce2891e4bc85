// DecodeImage: stb_image first (it decodes what this project's own levels carry, and the
// goldens were rendered from its pixels), FreeImage for what stb_image does not read.
#include "image_decoder.h"

#include <FreeImage.h>
#include <cstring>
#include <memory>

#include <climits>
#include <stb/stb_image.h>

namespace gamecam::game {
namespace {

struct StbFree {
  void operator()(stbi_uc* p) const { stbi_image_free(p); }
};
struct BitmapFree {
  void operator()(FIBITMAP* b) const { FreeImage_Unload(b); }
};
struct MemoryClose {
  void operator()(FIMEMORY* m) const { FreeImage_CloseMemory(m); }
};
using Bitmap = std::unique_ptr<FIBITMAP, BitmapFree>;

render::Image FromStb(stbi_uc* pixels, int width, int height, const std::string& source) {
  std::unique_ptr<stbi_uc, StbFree> owner(pixels);
  render::Image image;
  image.width = width;
  image.height = height;
  image.source = source;
  image.rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
  return image;
}

std::string StbReason() {
  const char* reason = stbi_failure_reason();
  return reason ? reason : "unknown reason";
}

/// FreeImage reports errors through one process-wide callback; decoding runs under the level
/// loader's import lock, so the last message is this decode's.
std::string& FreeImageMessage() {
  static std::string message;
  return message;
}

void OnFreeImageMessage(FREE_IMAGE_FORMAT, const char* message) {
  FreeImageMessage() = message ? message : "";
}

void ListenToFreeImage() {
  static const bool once = [] {
    FreeImage_SetOutputMessage(OnFreeImageMessage);
    return true;
  }();
  (void)once;
  FreeImageMessage().clear();
}

/// A FreeImage bitmap (any bit depth, bottom-up rows) -> RGBA8, row 0 at the top.
render::Image FromFreeImage(FIBITMAP* loaded, const std::string& source) {
  Bitmap original(loaded);
  Bitmap bgra(FreeImage_ConvertTo32Bits(original.get()));
  if (!bgra) throw ImageDecodeError{"FreeImage cannot convert it to 32-bit colour"};
  render::Image image;
  image.width = static_cast<int>(FreeImage_GetWidth(bgra.get()));
  image.height = static_cast<int>(FreeImage_GetHeight(bgra.get()));
  image.source = source;
  if (image.width <= 0 || image.height <= 0) throw ImageDecodeError{"FreeImage read no pixels"};
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  for (int y = 0; y < image.height; ++y) {
    const BYTE* row = FreeImage_GetScanLine(bgra.get(), image.height - 1 - y);
    std::uint8_t* out = image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4;
    for (int x = 0; x < image.width; ++x, row += 4, out += 4) {
      out[0] = row[FI_RGBA_RED];
      out[1] = row[FI_RGBA_GREEN];
      out[2] = row[FI_RGBA_BLUE];
      out[3] = row[FI_RGBA_ALPHA];
    }
  }
  return image;
}

std::string Unreadable(FREE_IMAGE_FORMAT format, const std::string& stbReason) {
  std::string why = "stb_image: " + stbReason + "; FreeImage: ";
  if (format == FIF_UNKNOWN) return why + "not a format it recognises";
  const char* name = FreeImage_GetFormatFromFIF(format);
  if (!FreeImage_FIFSupportsReading(format)) {
    return why + "does not read " + (name ? name : "this format");
  }
  const std::string& message = FreeImageMessage();
  return why + "cannot decode this " + (name ? name : "") + " file" +
         (message.empty() ? std::string() : " (" + message + ")");
}

}  // namespace

const char* ReadableImageFormats() {
  return "PNG, JPEG, TGA, BMP, GIF, PSD, HDR, SGI RGB, DDS (uncompressed, BC1-BC3), TIFF, EXR, "
         "WebP, PCX, ...";
}

render::Image DecodeImageFile(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  if (stbi_uc* pixels = stbi_load(path.c_str(), &w, &h, &channels, 4)) {
    return FromStb(pixels, w, h, path);
  }
  const std::string stbReason = StbReason();
  ListenToFreeImage();
  FREE_IMAGE_FORMAT format = FreeImage_GetFileType(path.c_str(), 0);
  if (format == FIF_UNKNOWN) format = FreeImage_GetFIFFromFilename(path.c_str());
  if (format == FIF_UNKNOWN || !FreeImage_FIFSupportsReading(format)) {
    throw ImageDecodeError{Unreadable(format, stbReason)};
  }
  FIBITMAP* bitmap = FreeImage_Load(format, path.c_str(), 0);
  if (!bitmap) throw ImageDecodeError{Unreadable(format, stbReason)};
  return FromFreeImage(bitmap, path);
}

render::Image DecodeImageMemory(const unsigned char* data, std::size_t size,
                                const std::string& source) {
  if (size == 0 || size > static_cast<std::size_t>(INT_MAX)) {
    throw ImageDecodeError{"the image is empty or larger than 2 GiB"};
  }
  int w = 0, h = 0, channels = 0;
  if (stbi_uc* pixels = stbi_load_from_memory(data, static_cast<int>(size), &w, &h, &channels, 4)) {
    return FromStb(pixels, w, h, source);
  }
  const std::string stbReason = StbReason();
  ListenToFreeImage();
  std::unique_ptr<FIMEMORY, MemoryClose> memory(
      FreeImage_OpenMemory(const_cast<BYTE*>(data), static_cast<DWORD>(size)));
  if (!memory) throw ImageDecodeError{"FreeImage cannot open the bytes"};
  const FREE_IMAGE_FORMAT format = FreeImage_GetFileTypeFromMemory(memory.get(), 0);
  if (format == FIF_UNKNOWN || !FreeImage_FIFSupportsReading(format)) {
    throw ImageDecodeError{Unreadable(format, stbReason)};
  }
  FIBITMAP* bitmap = FreeImage_LoadFromMemory(format, memory.get(), 0);
  if (!bitmap) throw ImageDecodeError{Unreadable(format, stbReason)};
  return FromFreeImage(bitmap, source);
}

}  // namespace gamecam::game
