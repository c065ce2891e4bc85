// Pad controls of the third-person and isometric routines.
#include "pad_controls.h"

#include "angles.h"

namespace gamecam::detail {

double updatedTpcAngle(double angleDeg, double stickY, double rateDegPerSec, double dt, double lo,
                       double hi) {
  return clamp(angleDeg - stickY * rateDegPerSec * dt, lo, hi);
}

double updatedZoom(double distance, bool dpadUp, bool dpadDown, double rateMetresPerSec, double dt,
                   double lo, double hi) {
  double d = distance;
  if (dpadDown) d += rateMetresPerSec * dt;
  if (dpadUp) d -= rateMetresPerSec * dt;
  return clamp(d, lo, hi);
}

}  // namespace gamecam::detail
