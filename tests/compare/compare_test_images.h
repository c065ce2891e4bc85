// Image edits for the comparator tests: noise, shifts, a pillar, single pixels.
#pragma once

#include <algorithm>
#include <cstdint>

#include <gamecam/render/scene_data.h>

namespace gamecam::render::testing {

inline void setPixel(Image& image, int x, int y, int r, int g, int b) {
  std::uint8_t* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
  p[0] = std::uint8_t(r);
  p[1] = std::uint8_t(g);
  p[2] = std::uint8_t(b);
}

/// Adds `delta` to one channel of one pixel, saturating at 0..255 by moving the other way.
inline void addToPixel(Image& image, int x, int y, int channel, int delta) {
  std::uint8_t& v = image.rgba[(std::size_t(y) * image.width + x) * 4 + channel];
  v = std::uint8_t(v + delta <= 255 ? v + delta : v - delta);
}

/// Every colour channel changed by a deterministic amount in [-amplitude, amplitude].
inline Image withShadingNoise(const Image& image, int amplitude) {
  Image out = image;
  for (std::size_t i = 0; i < out.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const int d = int(((i * 2654435761u) >> 7) % unsigned(2 * amplitude + 1)) - amplitude;
    out.rgba[i] = std::uint8_t(std::clamp(int(out.rgba[i]) + d, 0, 255));
  }
  return out;
}

/// The image moved `dx` pixels to the right (the first column repeated).
inline Image shiftedRight(const Image& image, int dx) {
  Image out = image;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const int sx = std::max(0, x - dx);
      for (int c = 0; c < 4; ++c) {
        out.rgba[(std::size_t(y) * image.width + x) * 4 + c] =
            image.rgba[(std::size_t(y) * image.width + sx) * 4 + c];
      }
    }
  }
  return out;
}

/// The image with a light stone pillar (w x h pixels, top-left at x, y) drawn over it.
inline Image withPillar(const Image& image, int x0, int y0, int w, int h) {
  Image out = image;
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) setPixel(out, x, y, 235, 225, 205 - (x - x0) * 3);
  }
  return out;
}

}  // namespace gamecam::render::testing
