// makeDiffImage(): differences in magenta..red over a dimmed greyscale expected image.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gamecam/render/diff_image.h>

namespace gamecam::render {

Image makeDiffImage(const Image& actual, const Image& expected, const CompareTolerance& tolerance) {
  const CompareResult result = compareImages(actual, expected, tolerance);  // validates inputs
  if (result.verdict == CompareVerdict::SizeMismatch) {
    throw std::invalid_argument("makeDiffImage: " + result.reason);
  }
  const int w = expected.width, h = expected.height;
  const int threshold = tolerance.channelThreshold;
  Image diff;
  diff.width = w;
  diff.height = h;
  diff.rgba.resize(expected.rgba.size());
  for (std::size_t i = 0; i < diff.rgba.size(); i += 4) {
    const std::uint8_t* a = &actual.rgba[i];
    const std::uint8_t* e = &expected.rgba[i];
    std::uint8_t* out = &diff.rgba[i];
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(e[c])));
    if (d > threshold) {
      const double t = std::sqrt(double(d - threshold) / double(std::max(1, 255 - threshold)));
      out[0] = 255;
      out[1] = 0;
      out[2] = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - t)));
    } else {
      // Rec. 601 luma of the expected pixel, dimmed to 40..130.
      const double luma = 0.299 * e[0] + 0.587 * e[1] + 0.114 * e[2];
      const auto grey = static_cast<std::uint8_t>(std::lround(40.0 + luma * (90.0 / 255.0)));
      if (d > 0) {  // a blue cast that keeps the picture readable
        out[0] = static_cast<std::uint8_t>(grey * 3 / 4);
        out[1] = static_cast<std::uint8_t>(grey * 3 / 4);
        out[2] = static_cast<std::uint8_t>(std::min(255, grey + 45));
      } else {
        out[0] = out[1] = out[2] = grey;
      }
    }
    out[3] = 255;
  }

  if (result.worstBlockDifferingPixels > 0) {
    auto yellow = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= w || y >= h) return;
      std::uint8_t* p = &diff.rgba[(std::size_t(y) * w + x) * 4];
      p[0] = 255;
      p[1] = 230;
      p[2] = 0;
    };
    // Drawn one pixel outside the window so the differing pixels inside stay visible.
    const int x0 = result.worstBlockX - 1, y0 = result.worstBlockY - 1;
    const int x1 = result.worstBlockX + result.worstBlockWidth;
    const int y1 = result.worstBlockY + result.worstBlockHeight;
    for (int x = x0; x <= x1; ++x) yellow(x, y0), yellow(x, y1);
    for (int y = y0; y <= y1; ++y) yellow(x0, y), yellow(x1, y);
  }
  return diff;
}

}  // namespace gamecam::render
