// Private: RGBA8 to planar YUV 4:2:0 (I420) conversion, BT.601 limited range, as ffmpeg's
// yuv420p; lets VideoWriter pipe 1.5 bytes per pixel to ffmpeg instead of 4.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gamecam::render::detail {

/// The I420 picture made from a width x height RGBA picture: sizes rounded up to even ones
/// (4:2:0 needs them), the Y plane (paddedWidth x paddedHeight), then U, then V (each
/// paddedWidth/2 x paddedHeight/2), rows top to bottom, no gaps between rows or planes.
/// This is ffmpeg's `-f rawvideo -pix_fmt yuv420p -s <paddedWidth>x<paddedHeight>`.
struct Yuv420Layout {
  int paddedWidth = 0;   ///< pixels, the source width rounded up to even
  int paddedHeight = 0;  ///< pixels, the source height rounded up to even

  /// Bytes of the Y plane (one per padded pixel).
  std::size_t lumaBytes() const { return std::size_t(paddedWidth) * std::size_t(paddedHeight); }
  /// Bytes of each chroma plane (one per 2x2 block).
  std::size_t chromaBytes() const { return lumaBytes() / 4; }
  /// Bytes of the whole picture: lumaBytes() + 2 * chromaBytes().
  std::size_t totalBytes() const { return lumaBytes() + 2 * chromaBytes(); }
};

/// The layout for a width x height source picture (both > 0).
Yuv420Layout yuv420LayoutFor(int width, int height);

/// Converts `rgba` (width x height pixels, 4 bytes each, rows top to bottom, alpha ignored)
/// into `out` (yuv420LayoutFor(width, height).totalBytes() bytes).
///
/// Colours: sRGB values taken as BT.601 R'G'B' (what ffmpeg assumes for untagged RGB), limited
/// ("tv") range: Y = 16 + 219 * (0.299 R + 0.587 G + 0.114 B) / 255, U = 128 + 224 * (B - Y')
/// / (1.772 * 255), V = 128 + 224 * (R - Y') / (1.402 * 255), rounded to nearest; black is
/// (16, 128, 128), white (235, 128, 128). Chroma is taken from the average R, G, B of each 2x2
/// block (centred between the four pixels). An odd width or height is padded by one black
/// column or row on the right or bottom (as ffmpeg's `pad` filter did), so an edge block
/// averages its real pixels with black ones.
///
/// Integer arithmetic with 15-bit coefficients (exact for grey levels, within 0.02 of the
/// formula otherwise); the result depends only on the input. Takes about 0.3 ms at 1280x720 on
/// one core here (bench_output's BM_Yuv420Convert720p).
void convertRgbaToYuv420(const std::uint8_t* rgba, int width, int height, std::uint8_t* out);

}  // namespace gamecam::render::detail
