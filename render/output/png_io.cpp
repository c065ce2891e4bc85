// PNG encoding and decoding by libspng (over zlib), and atomic PNG writes.
#include <cstdlib>
#include <memory>
#include <spng.h>
#include <stdexcept>
#include <zlib.h>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/png_io.h>

#include "png_chunks.h"

namespace gamecam::render {
namespace {

// The largest image decoded: 16384 px a side and 64 Mpx (256 MiB of RGBA8), so a damaged or
// hostile header cannot make us allocate gigabytes.
constexpr std::uint32_t kMaxSide = 16384;
constexpr std::size_t kMaxPixels = std::size_t{1} << 26;

struct ContextFree {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Context = std::unique_ptr<spng_ctx, ContextFree>;

Context newContext(int flags) {
  Context ctx(spng_ctx_new(flags));
  if (!ctx) throw std::runtime_error("libspng: out of memory");
  return ctx;
}

void checkImage(const Image& image, const char* what) {
  if (image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument(std::string(what) + ": the image is empty (" +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                ")");
  }
  const std::size_t expected = std::size_t(image.width) * std::size_t(image.height) * 4;
  if (image.rgba.size() != expected) {
    throw std::invalid_argument(std::string(what) + ": the image buffer has " +
                                std::to_string(image.rgba.size()) + " bytes, expected " +
                                std::to_string(expected) + " for " + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + " RGBA8");
  }
}

// A libspng error while decoding (the chunk walk has passed: the chunks are whole and their
// CRCs match, so what is left is a bad header, zlib stream or filter).
void check(int error, const std::string& name) {
  if (error == 0) return;
  const std::string what = spng_strerror(error);
  if (error == SPNG_EIDAT_TOO_SHORT || error == SPNG_IO_EOF || error == SPNG_EOF) {
    throw std::runtime_error(name + ": truncated PNG: the image data ends early (libspng: " + what +
                             ")");
  }
  throw std::runtime_error(name + ": corrupt PNG, cannot decode it (libspng: " + what + ")");
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, const PngWriteOptions& options) {
  checkImage(image, "encodePng");
  if (options.zlibLevel < 0 || options.zlibLevel > 9) {
    throw std::invalid_argument("encodePng: zlibLevel must be in 0..9, got " +
                                std::to_string(options.zlibLevel));
  }
  const Context ctx = newContext(SPNG_CTX_ENCODER);
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, options.zlibLevel);
  // Filter None on every row: with zlib level 1 on game frames it gives the smallest files
  // (zlib finds the repeated pixels itself) and skips the per-row filter trials.
  spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_NONE);
  spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_STRATEGY, Z_DEFAULT_STRATEGY);
  spng_ihdr ihdr{};
  ihdr.width = std::uint32_t(image.width);
  ihdr.height = std::uint32_t(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  int error = spng_set_ihdr(ctx.get(), &ihdr);
  if (error == 0) {
    error = spng_encode_image(ctx.get(), image.rgba.data(), image.rgba.size(), SPNG_FMT_PNG,
                              SPNG_ENCODE_FINALIZE);
  }
  std::size_t length = 0;
  void* png = error == 0 ? spng_get_png_buffer(ctx.get(), &length, &error) : nullptr;
  if (png == nullptr) {
    throw std::runtime_error("encodePng: compressing a " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) +
                             " image failed (libspng: " + spng_strerror(error) + ")");
  }
  const auto* bytes = static_cast<const std::uint8_t*>(png);
  std::vector<std::uint8_t> out(bytes, bytes + length);
  std::free(png);
  return out;
}

void writePng(const std::string& path, const Image& image, const PngWriteOptions& options) {
  std::vector<std::uint8_t> png;
  try {
    png = encodePng(image, options);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  writeFileAtomically(path, png);
}

Image decodePng(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  detail::validatePngChunks(bytes, name);
  const Context ctx = newContext(0);
  spng_ctx* c = ctx.get();
  // Every chunk's CRC is checked, ancillary ones too: a damaged file is reported, not decoded
  // into wrong pixels.
  spng_set_crc_action(c, SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  spng_set_image_limits(c, kMaxSide, kMaxSide);
  check(spng_set_png_buffer(c, bytes.data(), bytes.size()), name);
  spng_ihdr ihdr{};
  check(spng_get_ihdr(c, &ihdr), name);
  if (std::size_t(ihdr.width) * ihdr.height > kMaxPixels) {
    throw std::runtime_error(name + ": the PNG is " + std::to_string(ihdr.width) + "x" +
                             std::to_string(ihdr.height) + ", more than the " +
                             std::to_string(kMaxPixels >> 20) + " Mpx gamecam reads");
  }
  std::size_t size = 0;
  check(spng_decoded_image_size(c, SPNG_FMT_RGBA8, &size), name);
  Image image;
  image.width = int(ihdr.width);
  image.height = int(ihdr.height);
  image.rgba.resize(size);
  check(spng_decode_image(c, image.rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS), name);
  check(spng_decode_chunks(c), name);  // the chunks after the image, to IEND
  return image;
}

Image readPng(const std::string& path) { return decodePng(readWholeFile(path), path); }

}  // namespace gamecam::render
