// The chunk walk of png_chunks.h: signature, lengths, CRCs (zlib's crc32), IHDR first, IEND.
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <zlib.h>

#include "png_chunks.h"

namespace gamecam::render::detail {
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

}  // namespace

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

}  // namespace gamecam::render::detail
