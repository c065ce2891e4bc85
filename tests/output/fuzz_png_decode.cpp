// fuzz_png_decode: libFuzzer over decodePng(), the reader of goldens and screenshots. Any
// input must either decode (and then re-encode and decode to the same pixels) or throw
// std::runtime_error; crashes, leaks and undefined behaviour are bugs. Each input is tried
// as is and with its chunk CRCs recomputed, so mutations also reach the decoder behind the
// CRC check.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>
#include <zlib.h>

#include <gamecam/render/png_io.h>

namespace {

void fixChunkCrcs(std::vector<std::uint8_t>& png) {
  std::size_t pos = 8;
  while (png.size() >= 12 && pos <= png.size() - 12) {
    const std::uint32_t length = (std::uint32_t{png[pos]} << 24) |
                                 (std::uint32_t{png[pos + 1]} << 16) |
                                 (std::uint32_t{png[pos + 2]} << 8) | png[pos + 3];
    if (length > png.size() - pos - 12) return;
    const auto crc = static_cast<std::uint32_t>(crc32(0L, &png[pos + 4], length + 4));
    for (int i = 0; i < 4; ++i) png[pos + 8 + length + i] = std::uint8_t(crc >> (24 - 8 * i));
    pos += 12 + std::size_t{length};
  }
}

void check(const std::vector<std::uint8_t>& bytes) {
  using namespace gamecam::render;
  Image image;
  try {
    image = decodePng(bytes, "fuzz.png");
  } catch (const std::runtime_error&) {
    return;
  }
  if (image.width > 0 && image.height > 0 && image.rgba.size() <= (std::size_t{1} << 22)) {
    const Image back = decodePng(encodePng(image), "round-trip.png");
    if (back.rgba != image.rgba) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  check(bytes);
  fixChunkCrcs(bytes);
  check(bytes);
  return 0;
}
