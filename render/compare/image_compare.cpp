// compareImages(): exact match, then channel threshold, global and block-local fractions.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <gamecam/render/image_compare.h>

namespace gamecam::render {
namespace {

void checkBuffer(const Image& image, const char* which) {
  if (image.width < 0 || image.height < 0 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4) {
    throw std::invalid_argument(std::string("compareImages: the ") + which + " image buffer has " +
                                std::to_string(image.rgba.size()) + " bytes for " +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " RGBA8");
  }
}

void checkTolerance(const CompareTolerance& t) {
  if (t.channelThreshold < 0 || t.channelThreshold > 255) {
    throw std::invalid_argument("channel threshold must be in 0..255, got " +
                                std::to_string(t.channelThreshold));
  }
  if (!(t.maxDifferingFraction >= 0.0 && t.maxDifferingFraction <= 1.0)) {
    throw std::invalid_argument("max differing fraction must be in 0..1");
  }
  if (!(t.maxBlockFraction >= 0.0 && t.maxBlockFraction <= 1.0)) {
    throw std::invalid_argument("max block fraction must be in 0..1");
  }
  if (t.blockSize < 1) {
    throw std::invalid_argument("block size must be at least 1 pixel, got " +
                                std::to_string(t.blockSize));
  }
}

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g %%", fraction * 100.0);
  return buffer;
}

}  // namespace

const char* toString(CompareVerdict verdict) {
  switch (verdict) {
    case CompareVerdict::Identical:
      return "identical";
    case CompareVerdict::WithinTolerance:
      return "within tolerance";
    case CompareVerdict::Different:
      return "different";
    case CompareVerdict::SizeMismatch:
      return "size mismatch";
  }
  return "?";
}

CompareResult compareImages(const Image& actual, const Image& expected,
                            const CompareTolerance& tolerance) {
  checkBuffer(actual, "actual");
  checkBuffer(expected, "expected");
  checkTolerance(tolerance);

  CompareResult r;
  r.actualWidth = actual.width;
  r.actualHeight = actual.height;
  r.expectedWidth = expected.width;
  r.expectedHeight = expected.height;
  if (actual.width != expected.width || actual.height != expected.height) {
    r.verdict = CompareVerdict::SizeMismatch;
    r.reason = "the actual image is " + std::to_string(actual.width) + "x" +
               std::to_string(actual.height) + " but the expected image is " +
               std::to_string(expected.width) + "x" + std::to_string(expected.height);
    return r;
  }
  const int w = actual.width, h = actual.height;
  if (actual.rgba == expected.rgba) {
    r.verdict = CompareVerdict::Identical;
    r.reason = "the pixels are identical";
    return r;
  }

  // Per-pixel deltas, and an integral image of the "differs" mask for the window search:
  // sat[(y) * (w + 1) + x] = differing pixels in rows < y and columns < x.
  const int threshold = tolerance.channelThreshold;
  std::vector<std::int32_t> sat(std::size_t(w + 1) * std::size_t(h + 1), 0);
  std::uint64_t deltaSum = 0;
  const std::uint8_t* a = actual.rgba.data();
  const std::uint8_t* e = expected.rgba.data();
  for (int y = 0; y < h; ++y) {
    std::int32_t rowCount = 0;
    std::int32_t* above = &sat[std::size_t(y) * (w + 1)];
    std::int32_t* row = above + (w + 1);
    for (int x = 0; x < w; ++x) {
      const std::size_t i = (std::size_t(y) * w + x) * 4;
      int maxDelta = 0;
      for (int c = 0; c < 4; ++c) {
        const int d = std::abs(int(a[i + c]) - int(e[i + c]));
        deltaSum += unsigned(d);
        maxDelta = std::max(maxDelta, d);
      }
      if (maxDelta > 0) ++r.changedPixels;
      r.maxChannelDelta = std::max(r.maxChannelDelta, maxDelta);
      if (maxDelta > threshold) {
        ++r.differingPixels;
        ++rowCount;
      }
      row[x + 1] = above[x + 1] + rowCount;
    }
  }
  const double pixels = double(w) * double(h);
  r.differingFraction = double(r.differingPixels) / pixels;
  r.meanChannelDelta = double(deltaSum) / (pixels * 4.0);

  // The worst window, at every position; ties go to the topmost, then leftmost.
  const int bw = std::min(tolerance.blockSize, w);
  const int bh = std::min(tolerance.blockSize, h);
  r.worstBlockWidth = bw;
  r.worstBlockHeight = bh;
  if (r.differingPixels > 0) {
    std::int32_t best = -1;
    for (int y = 0; y + bh <= h; ++y) {
      const std::int32_t* top = &sat[std::size_t(y) * (w + 1)];
      const std::int32_t* bottom = &sat[std::size_t(y + bh) * (w + 1)];
      for (int x = 0; x + bw <= w; ++x) {
        const std::int32_t n = bottom[x + bw] - bottom[x] - top[x + bw] + top[x];
        if (n > best) {
          best = n;
          r.worstBlockX = x;
          r.worstBlockY = y;
        }
      }
    }
    r.worstBlockDifferingPixels = best;
  }
  r.worstBlockFraction = double(r.worstBlockDifferingPixels) / (double(bw) * double(bh));

  const bool globalFails = r.differingFraction > tolerance.maxDifferingFraction;
  const bool blockFails = r.worstBlockFraction > tolerance.maxBlockFraction;
  const std::string where =
      " at (" + std::to_string(r.worstBlockX) + ", " + std::to_string(r.worstBlockY) + ")";
  if (globalFails) {
    r.verdict = CompareVerdict::Different;
    r.reason = std::to_string(r.differingPixels) + " pixels (" + percent(r.differingFraction) +
               ") differ by more than " + std::to_string(threshold) + ", the limit is " +
               percent(tolerance.maxDifferingFraction);
    if (blockFails) {
      r.reason += "; the worst " + std::to_string(bw) + "x" + std::to_string(bh) + " block" +
                  where + " has " + percent(r.worstBlockFraction) + " differing";
    }
  } else if (blockFails) {
    r.verdict = CompareVerdict::Different;
    r.reason = "a concentrated change: the " + std::to_string(bw) + "x" + std::to_string(bh) +
               " block" + where + " has " + std::to_string(r.worstBlockDifferingPixels) +
               " differing pixels (" + percent(r.worstBlockFraction) + "), the limit is " +
               percent(tolerance.maxBlockFraction) + " (only " + percent(r.differingFraction) +
               " of the whole image differs)";
  } else {
    r.verdict = CompareVerdict::WithinTolerance;
    r.reason = std::to_string(r.changedPixels) + " pixels changed, " +
               std::to_string(r.differingPixels) + " by more than " + std::to_string(threshold) +
               " (" + percent(r.differingFraction) + ", worst block " +
               percent(r.worstBlockFraction) + "): within the tolerance";
  }
  return r;
}

std::string describeFigures(const CompareResult& r, const CompareTolerance& t) {
  char line[256];
  std::string text;
  auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    text += line;
  };
  add("  verdict:              %s\n", toString(r.verdict));
  add("  reason:               %s\n", r.reason.c_str());
  add("  size:                 actual %dx%d, expected %dx%d\n", r.actualWidth, r.actualHeight,
      r.expectedWidth, r.expectedHeight);
  if (r.verdict == CompareVerdict::SizeMismatch) return text;
  add("  changed pixels:       %lld\n", static_cast<long long>(r.changedPixels));
  add("  differing pixels:     %lld (%.4f %% of the image; limit %.4f %%, channel delta > %d)\n",
      static_cast<long long>(r.differingPixels), r.differingFraction * 100.0,
      t.maxDifferingFraction * 100.0, t.channelThreshold);
  add("  worst block:          %dx%d at (%d, %d): %lld differing (%.2f %%; limit %.2f %%)\n",
      r.worstBlockWidth, r.worstBlockHeight, r.worstBlockX, r.worstBlockY,
      static_cast<long long>(r.worstBlockDifferingPixels), r.worstBlockFraction * 100.0,
      t.maxBlockFraction * 100.0);
  add("  max channel delta:    %d\n", r.maxChannelDelta);
  add("  mean channel delta:   %.4f\n", r.meanChannelDelta);
  return text;
}

}  // namespace gamecam::render
