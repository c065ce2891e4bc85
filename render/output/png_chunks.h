// Private: the walk over a PNG's chunks that runs before libspng decodes it, so a damaged file
// is reported by chunk and byte (libspng reads a flipped bit inside IDAT as a bad scanline
// filter or a zlib error, and accepts a file cut inside its IEND chunk).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gamecam::render::detail {

/// Checks the signature, every chunk's length and CRC, IHDR first and IEND present. Throws
/// std::runtime_error "<name>: not a PNG file (...)", "<name>: truncated PNG: ...",
/// "<name>: corrupt PNG: chunk IDAT at byte N has a bad CRC (the file is damaged)".
void validatePngChunks(const std::vector<std::uint8_t>& bytes, const std::string& name);

}  // namespace gamecam::render::detail
