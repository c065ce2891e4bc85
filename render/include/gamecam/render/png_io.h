// PNG screenshots: encoding/decoding RGBA8 images and writing them atomically to disk.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// How PNGs are written (by libspng over zlib, filter None on every row). The default favours
/// speed; measured by bench_output at 1280x720 on a game-like frame (README "Measured
/// performance"): level 1 ~50 frames per CPU second and 561 KiB files, level 6 ~13 frames/s
/// and 393 KiB. Encoding runs on the calling thread.
struct PngWriteOptions {
  int zlibLevel = 1;  ///< zlib level 0 (store) .. 9 (smallest)
};

/// Encodes an RGBA8 image (rows top to bottom) as an 8-bit RGBA PNG in memory.
/// Throws std::invalid_argument when the image is empty or its buffer size is not
/// width * height * 4, std::runtime_error when compression fails.
std::vector<std::uint8_t> encodePng(const Image& image, const PngWriteOptions& options = {});

/// Writes `image` to `path` as a PNG, atomically (see writeFileAtomically()): an existing
/// file is replaced only by a complete new one, and nothing is left behind on error.
/// The folder must exist. Throws std::runtime_error naming `path` on failure.
void writePng(const std::string& path, const Image& image, const PngWriteOptions& options = {});

/// Decodes a PNG by libspng (any bit depth or colour type, tRNS applied; converted to RGBA8,
/// rows top to bottom; at most 16384 px a side and 64 Mpx). Every chunk's CRC is checked
/// first, so a damaged file is reported as such rather than decoded into wrong pixels. `name`
/// is used in error messages (usually the path).
/// Throws std::runtime_error ("<name>: not a PNG file ...", "<name>: truncated ...",
/// "<name>: chunk IDAT at byte N has a bad CRC ...").
Image decodePng(const std::vector<std::uint8_t>& bytes, const std::string& name);

/// Reads and decodes a PNG file. Throws std::runtime_error naming `path` when the file is
/// missing, unreadable, not a PNG or corrupt.
Image readPng(const std::string& path);

}  // namespace gamecam::render
