// PixelCheck: the sampled shot judgement (telemetry's seen_fraction, 17 capsule samples) against
// the renderer's pixel count of the player (pixel_seen_fraction, `gamecam play --pixel-check`),
// over a playthrough's judged frames. Fractions of the player, 0..1.
#pragma once

#include <string>
#include <vector>

#include "telemetry.h"

namespace gamecam::game {

/// How far the sampled seen fraction lies from the pixel one.
struct PixelCheck {
  int frames = 0;                 ///< judged frames compared: the camera outside the player
                                  ///< (frames marked "inside" show no player and are left out)
  double meanAbsDiff = 0.0;       ///< mean |sampled - pixel|
  double maxAbsDiff = 0.0;        ///< the largest |sampled - pixel|
  double maxAbsDiffTime = 0.0;    ///< s, the first frame with the largest
  double verdictAgreement = 0.0;  ///< of the frames compared, those where "seen >= 0.5" gives
                                  ///< the same answer for both fractions (1 when none)
};

/// Compares the rows' seenFraction with their pixelSeenFraction (rows without one, first
/// person and camera-inside frames are left out).
PixelCheck comparePixelCheck(const std::vector<TelemetryRow>& rows);

/// The check as summary.json's "pixel_check" member: frames, then the fractions and the time
/// (s) with 4 decimals.
render::Json pixelCheckJson(const PixelCheck& check);

}  // namespace gamecam::game
