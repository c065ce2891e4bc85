// The sampled seen fraction against the pixel count, over a playthrough.
#include "pixel_check.h"

#include <cmath>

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

render::Json pixelCheckJson(const PixelCheck& c) {
  using render::fixedDecimals;
  return {{"frames", c.frames},
          {"mean_abs_diff", fixedDecimals(c.meanAbsDiff, 4)},
          {"max_abs_diff", fixedDecimals(c.maxAbsDiff, 4)},
          {"max_abs_diff_time_s", fixedDecimals(c.maxAbsDiffTime, 4)},
          {"verdict_agreement", fixedDecimals(c.verdictAgreement, 4)}};
}

}  // namespace gamecam::game
