// The sampled seen fraction against the pixel count, over a playthrough.
#include "pixel_check.h"

#include <cmath>
#include <cstdio>

#include "shot_quality.h"

namespace gamecam::game {

PixelCheck comparePixelCheck(const std::vector<TelemetryRow>& rows) {
  PixelCheck c;
  const float half = ShotRules{}.minSeenFraction;
  int agree = 0;
  double sum = 0.0;
  for (const TelemetryRow& r : rows) {
    if (r.pixelSeenFraction < 0.0f || r.mode == "first_person" || (r.shotFaults & kShotInside)) {
      continue;
    }
    const double d = std::abs(double(r.seenFraction) - double(r.pixelSeenFraction));
    ++c.frames;
    sum += d;
    if (d > c.maxAbsDiff) {
      c.maxAbsDiff = d;
      c.maxAbsDiffTime = r.time;
    }
    agree += (r.seenFraction >= half) == (r.pixelSeenFraction >= half);
  }
  if (c.frames > 0) {
    c.meanAbsDiff = sum / c.frames;
    c.verdictAgreement = double(agree) / c.frames;
  } else {
    c.verdictAgreement = 1.0;
  }
  return c;
}

std::string pixelCheckJson(const PixelCheck& c) {
  char b[320];
  std::snprintf(b, sizeof(b),
                "\"pixel_check\": {\"frames\": %d, \"mean_abs_diff\": %.4f, \"max_abs_diff\": "
                "%.4f, \"max_abs_diff_time_s\": %.4f, \"verdict_agreement\": %.4f}",
                c.frames, c.meanAbsDiff, c.maxAbsDiff, c.maxAbsDiffTime, c.verdictAgreement);
  return b;
}

}  // namespace gamecam::game
