// RGBA8 -> I420 (BT.601, limited range): plain integer loops over rows that GCC and Clang
// vectorise (this file is built with -O3; see render/output/CMakeLists.txt).
#include "yuv420.h"

#include <cstring>

// With GCC on x86-64 the two hot row loops are also built for AVX2 and AVX-512 and the best
// one the CPU has is picked when the program loads (glibc ifunc). Measured at 1280x720 on tour
// frames here: 1.0 ms with the SSE2 baseline only, 0.36 ms with the clones (libswscale: 1.4 ms
// with SWS_POINT, 2.1 ms with ffmpeg's default SWS_BICUBIC).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GAMECAM_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GAMECAM_VECTOR_CLONES
#endif

namespace gamecam::render::detail {
namespace {

// Y = (kYR R + kYG G + kYB B + kYOffset) >> 15: 0.299, 0.587, 0.114 times 219/255 in units of
// 2^-15, rounded so that they sum to round(219/255 * 2^15) = 28142 (grey levels exact, white
// 235). The offset is 16 plus one half.
constexpr int kYR = 8414, kYG = 16520, kYB = 3208;
constexpr int kYOffset = (16 << 15) + (1 << 14);
// U and V from the sums of R, G, B over a 2x2 block (4x the average), hence >> 17:
// U = 224/255 * (-0.168736 R - 0.331264 G + 0.5 B), V = 224/255 * (0.5 R - 0.418688 G -
// 0.081312 B), each row rounded to sum to 0 (grey gives exactly 128). Offset: 128 plus a half;
// it keeps every sum positive, so the shift is a plain division.
constexpr int kUR = -4857, kUG = -9535, kUB = 14392;
constexpr int kVR = 14392, kVG = -12052, kVB = -2340;
constexpr int kCOffset = (128 << 17) + (1 << 16);
static_assert(kYR + kYG + kYB == 28142, "luma coefficients must sum to 219/255");
static_assert(kUR + kUG + kUB == 0 && kVR + kVG + kVB == 0, "grey must have no chroma");
static_assert(kUB * 4 * 255 + kCOffset < (1 << 30), "sums fit 32-bit ints");

constexpr std::uint8_t kPadLuma = 16;  // black

inline std::uint8_t luma(int r, int g, int b) {
  return static_cast<std::uint8_t>((kYR * r + kYG * g + kYB * b + kYOffset) >> 15);
}
inline std::uint8_t chromaU(int r4, int g4, int b4) {
  return static_cast<std::uint8_t>((kUR * r4 + kUG * g4 + kUB * b4 + kCOffset) >> 17);
}
inline std::uint8_t chromaV(int r4, int g4, int b4) {
  return static_cast<std::uint8_t>((kVR * r4 + kVG * g4 + kVB * b4 + kCOffset) >> 17);
}

// Y of `count` pixels of one row.
GAMECAM_VECTOR_CLONES void lumaRow(const std::uint8_t* __restrict src, std::uint8_t* __restrict dst,
                                   int count) {
  for (int x = 0; x < count; ++x) {
    dst[x] = luma(src[4 * x], src[4 * x + 1], src[4 * x + 2]);
  }
}

// U and V of `blocks` 2x2 blocks whose top row is `top` and bottom row `bottom`.
GAMECAM_VECTOR_CLONES void chromaRows(const std::uint8_t* __restrict top,
                                      const std::uint8_t* __restrict bottom,
                                      std::uint8_t* __restrict u, std::uint8_t* __restrict v,
                                      int blocks) {
  for (int i = 0; i < blocks; ++i) {
    const std::uint8_t* a = top + 8 * i;
    const std::uint8_t* b = bottom + 8 * i;
    const int r = a[0] + a[4] + b[0] + b[4];
    const int g = a[1] + a[5] + b[1] + b[5];
    const int bl = a[2] + a[6] + b[2] + b[6];
    u[i] = chromaU(r, g, bl);
    v[i] = chromaV(r, g, bl);
  }
}

// The same for a last row with black below it (odd heights).
void chromaLastRow(const std::uint8_t* __restrict top, std::uint8_t* __restrict u,
                   std::uint8_t* __restrict v, int blocks) {
  for (int i = 0; i < blocks; ++i) {
    const std::uint8_t* a = top + 8 * i;
    const int r = a[0] + a[4], g = a[1] + a[5], bl = a[2] + a[6];
    u[i] = chromaU(r, g, bl);
    v[i] = chromaV(r, g, bl);
  }
}

}  // namespace

Yuv420Layout yuv420LayoutFor(int width, int height) {
  Yuv420Layout layout;
  layout.paddedWidth = width + (width & 1);
  layout.paddedHeight = height + (height & 1);
  return layout;
}

void convertRgbaToYuv420(const std::uint8_t* rgba, int width, int height, std::uint8_t* out) {
  const Yuv420Layout layout = yuv420LayoutFor(width, height);
  const int pw = layout.paddedWidth;
  const int cw = pw / 2;
  const int fullBlocks = width / 2;  // blocks with both columns inside the picture
  const bool oddWidth = (width & 1) != 0;
  const std::size_t stride = std::size_t(width) * 4;
  std::uint8_t* yPlane = out;
  std::uint8_t* uPlane = out + layout.lumaBytes();
  std::uint8_t* vPlane = uPlane + layout.chromaBytes();

  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = rgba + std::size_t(y) * stride;
    std::uint8_t* dst = yPlane + std::size_t(y) * pw;
    lumaRow(row, dst, width);
    if (oddWidth) dst[width] = kPadLuma;
  }
  if (height & 1) std::memset(yPlane + std::size_t(height) * pw, kPadLuma, std::size_t(pw));

  for (int cy = 0; cy < layout.paddedHeight / 2; ++cy) {
    const std::uint8_t* top = rgba + std::size_t(2 * cy) * stride;
    const bool hasBottom = 2 * cy + 1 < height;
    const std::uint8_t* bottom = top + stride;
    std::uint8_t* u = uPlane + std::size_t(cy) * cw;
    std::uint8_t* v = vPlane + std::size_t(cy) * cw;
    if (hasBottom) {
      chromaRows(top, bottom, u, v, fullBlocks);
    } else {
      chromaLastRow(top, u, v, fullBlocks);
    }
    if (oddWidth) {  // the last block: one real column, one black
      const std::uint8_t* a = top + std::size_t(width - 1) * 4;
      int r = a[0], g = a[1], b = a[2];
      if (hasBottom) r += a[stride], g += a[stride + 1], b += a[stride + 2];
      u[cw - 1] = chromaU(r, g, b);
      v[cw - 1] = chromaV(r, g, b);
    }
  }
}

}  // namespace gamecam::render::detail
