// PNG screenshots: encoding/decoding RGBA8 images and writing them atomically to disk.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// Which deflate implementation compresses the PNG pixel data.
enum class PngDeflate {
  Zlib,       ///< zlib's compress2() at PngWriteOptions::zlibLevel (fast; the default)
  StbBuiltin  ///< stb_image_write's own deflate and filter choice (~5x slower, larger files)
};

/// How PNGs are written. The defaults favour speed. Measured by bench_output at 1280x720 on a
/// game-like frame: zlib level 1 with PNG filter None writes ~47 frames per CPU second and
/// 560 KiB files; zlib level 6 ~13 frames/s, 390 KiB; stb's own deflate ~8.5 frames/s,
/// 730 KiB. Encoding runs on the calling thread.
struct PngWriteOptions {
  PngDeflate deflate = PngDeflate::Zlib;  ///< compressor
  int zlibLevel = 1;  ///< zlib level 0 (store) .. 9 (smallest); only with PngDeflate::Zlib
};

/// Encodes an RGBA8 image (rows top to bottom) as an 8-bit RGBA PNG in memory.
/// Throws std::invalid_argument when the image is empty or its buffer size is not
/// width * height * 4, std::runtime_error when compression fails.
std::vector<std::uint8_t> encodePng(const Image& image, const PngWriteOptions& options = {});

/// Writes `image` to `path` as a PNG, atomically (see writeFileAtomically()): an existing
/// file is replaced only by a complete new one, and nothing is left behind on error.
/// The folder must exist. Throws std::runtime_error naming `path` on failure.
void writePng(const std::string& path, const Image& image, const PngWriteOptions& options = {});

/// Decodes a PNG (any bit depth or colour type; converted to RGBA8, rows top to bottom).
/// Every chunk's CRC is checked first, so a damaged file is reported as such rather than
/// decoded into wrong pixels. `name` is used in error messages (usually the path).
/// Throws std::runtime_error ("<name>: not a PNG file ...", "<name>: truncated ...",
/// "<name>: chunk IDAT at byte N has a bad CRC ...").
Image decodePng(const std::vector<std::uint8_t>& bytes, const std::string& name);

/// Reads and decodes a PNG file. Throws std::runtime_error naming `path` when the file is
/// missing, unreadable, not a PNG or corrupt.
Image readPng(const std::string& path);

}  // namespace gamecam::render
