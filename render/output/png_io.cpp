// PNG encoding/decoding and atomic PNG writes.
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <zlib.h>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/png_io.h>

#include "png_encoders.h"

// A private copy of stb_image's PNG decoder: static symbols, so it cannot clash with the
// level library's own STB_IMAGE_IMPLEMENTATION.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>

namespace gamecam::render {
namespace {

constexpr std::uint8_t kPngSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

std::uint32_t readBigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::string chunkTypeName(const std::uint8_t* p) {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>(p[i]);
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) {
      name += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", p[i]);
      name += hex;
    }
  }
  return name;
}

// Walks the chunk list and checks signature, lengths, CRCs, IHDR first and IEND last, so a
// truncated or bit-flipped file is reported precisely instead of decoding to wrong pixels.
void validatePngChunks(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  const std::size_t size = bytes.size();
  if (size < 8 || std::memcmp(bytes.data(), kPngSignature, 8) != 0) {
    throw std::runtime_error(name + ": not a PNG file (" +
                             (size == 0
                                  ? std::string("the file is empty")
                                  : std::string("its first bytes are not the PNG signature")) +
                             ")");
  }
  std::size_t pos = 8;
  bool first = true;
  while (true) {
    if (size - pos < 12) {
      throw std::runtime_error(name + ": truncated PNG: the file ends at byte " +
                               std::to_string(size) + " before the IEND chunk; it was cut off");
    }
    const std::uint8_t* chunk = bytes.data() + pos;
    const std::uint32_t length = readBigEndian32(chunk);
    const std::string type = chunkTypeName(chunk + 4);
    if (length > 0x7fffffffu) {
      throw std::runtime_error(name + ": corrupt PNG: chunk " + type + " at byte " +
                               std::to_string(pos) + " has an impossible length");
    }
    if (size - pos - 12 < length) {
      throw std::runtime_error(name + ": truncated PNG: chunk " + type + " at byte " +
                               std::to_string(pos) + " needs " + std::to_string(length) +
                               " bytes but the file ends at byte " + std::to_string(size));
    }
    const std::uint32_t stored = readBigEndian32(chunk + 8 + length);
    const auto computed =
        static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), chunk + 4, length + 4));
    if (stored != computed) {
      throw std::runtime_error(name + ": corrupt PNG: chunk " + type + " at byte " +
                               std::to_string(pos) + " has a bad CRC (the file is damaged)");
    }
    if (first && type != "IHDR") {
      throw std::runtime_error(name + ": corrupt PNG: the first chunk is " + type + ", not IHDR");
    }
    first = false;
    pos += 12 + std::size_t{length};
    if (type == "IEND") return;
  }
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

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, const PngWriteOptions& options) {
  checkImage(image, "encodePng");
  std::vector<std::uint8_t> png;
  if (options.deflate == PngDeflate::StbBuiltin) {
    png = detail::encodePngStbDeflate(image);
  } else {
    if (options.zlibLevel < 0 || options.zlibLevel > 9) {
      throw std::invalid_argument("encodePng: zlibLevel must be in 0..9, got " +
                                  std::to_string(options.zlibLevel));
    }
    png = detail::encodePngZlib(image, options.zlibLevel);
  }
  if (png.empty()) {
    throw std::runtime_error("encodePng: compressing a " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " image failed (out of memory?)");
  }
  return png;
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
  validatePngChunks(bytes, name);
  int width = 0, height = 0, channels = 0;
  if (bytes.size() > 0x7fffffff) throw std::runtime_error(name + ": PNG file too large");
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width,
                                          &height, &channels, 4);
  if (pixels == nullptr) {
    throw std::runtime_error(name + ": cannot decode the PNG (" + stbi_failure_reason() + ")");
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels, pixels + std::size_t(width) * std::size_t(height) * 4);
  stbi_image_free(pixels);
  return image;
}

Image readPng(const std::string& path) { return decodePng(readWholeFile(path), path); }

}  // namespace gamecam::render
