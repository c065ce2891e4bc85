// Golden-image comparison: an exact pixel match first, else a tolerance that combines a
// per-pixel channel threshold, a global fraction and a block-local fraction of differing pixels.
//
// Why three limits (defaults in CompareTolerance):
//  * llvmpipe renders bit-identical pixels for a given Mesa build, so the normal outcome is
//    CompareVerdict::Identical and the tolerance only matters across machines: another Mesa,
//    LLVM or CPU (AVX2 vs AVX-512 code paths, FMA contraction) changes shading and texture
//    filtering by a few levels everywhere, and flips isolated pixels along triangle edges whose
//    coverage is decided by a rounding.
//  * channelThreshold (8 of 255, ~3 %) absorbs the everywhere-small part: rounding noise is
//    1-3 levels, while a visible change of colour or light is more than 8.
//  * maxDifferingFraction (0.5 % of the pixels; 4,608 at 1280x720, 1,152 at 640x360) absorbs
//    scattered edge flips, but not a moved camera: a shift of one pixel changes every edge
//    and textured surface, typically 5-30 % of the frame.
//  * A small but concentrated change, such as a missing 12x40 pixel pillar in a 640x360 shot
//    (480 pixels, 0.21 % of the frame), stays under the global limit. So every square window
//    of blockSize x blockSize pixels (16x16, at every position, not only on a grid) may hold at
//    most maxBlockFraction (25 %, 64 pixels) differing pixels. Edge flips form lines: a line one
//    pixel wide crosses a 16x16 window in at most ~23 pixels (9 %), two pixels wide in ~45
//    (18 %), so such noise stays under;
//    any solid change of about 8x8 pixels or more, or a pole 5 pixels wide, fails. The pillar
//    fills 12x16 = 192 pixels (75 %) of its worst window.
// Alpha is compared like the colour channels.
#pragma once

#include <cstdint>
#include <string>

#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// When two images count as the same. The defaults are the golden-test defaults.
struct CompareTolerance {
  /// A pixel differs when any channel (R, G, B or A) differs by more than this (0..255).
  int channelThreshold = 8;
  /// At most this fraction of all pixels may differ (0..1). 0.005 = 0.5 %.
  double maxDifferingFraction = 0.005;
  /// Side of the square window of the block-local limit, pixels (clamped to the image size).
  int blockSize = 16;
  /// At most this fraction of any blockSize x blockSize window may differ (0..1).
  double maxBlockFraction = 0.25;
};

/// The outcome of a comparison.
enum class CompareVerdict {
  Identical,        ///< same size, same bytes
  WithinTolerance,  ///< differences, all within the tolerance
  Different,        ///< a limit was exceeded (see CompareResult::reason)
  SizeMismatch      ///< different width or height: no pixel comparison was made
};

/// "identical", "within tolerance", "different", "size mismatch".
const char* toString(CompareVerdict verdict);

/// The verdict and the figures behind it.
struct CompareResult {
  CompareVerdict verdict = CompareVerdict::Identical;
  /// One sentence saying which limit failed (or why it passed), with the numbers.
  std::string reason;
  int actualWidth = 0, actualHeight = 0;      ///< pixels
  int expectedWidth = 0, expectedHeight = 0;  ///< pixels

  std::int64_t changedPixels = 0;    ///< pixels with any channel different at all
  std::int64_t differingPixels = 0;  ///< pixels with a channel delta > channelThreshold
  double differingFraction = 0.0;    ///< differingPixels / all pixels
  int maxChannelDelta = 0;           ///< largest |actual - expected| of any channel, 0..255
  double meanChannelDelta = 0.0;     ///< mean |actual - expected| over all channels and pixels

  int worstBlockX = 0, worstBlockY = 0;           ///< top-left pixel of the worst window
  int worstBlockWidth = 0, worstBlockHeight = 0;  ///< its size (blockSize, clamped)
  std::int64_t worstBlockDifferingPixels = 0;     ///< differing pixels inside it
  double worstBlockFraction = 0.0;                ///< worstBlockDifferingPixels / its area

  /// Identical or WithinTolerance.
  bool passed() const {
    return verdict == CompareVerdict::Identical || verdict == CompareVerdict::WithinTolerance;
  }
};

/// Compares `actual` with `expected` (the golden). Throws std::invalid_argument when an
/// image's buffer does not match its size or the tolerance is out of range.
CompareResult compareImages(const Image& actual, const Image& expected,
                            const CompareTolerance& tolerance = {});

/// The figures as indented "name: value" lines, for test and CLI output.
std::string describeFigures(const CompareResult& result, const CompareTolerance& tolerance);

}  // namespace gamecam::render
