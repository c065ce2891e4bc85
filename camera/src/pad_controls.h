// The camera's own pad controls (appendix A.2.5), per second, never per frame:
// right-stick y changes the third-person angle, the D-pad zooms.
#pragma once

namespace gamecam::detail {

/// alpha -= stickY * rate * dt, clamped to [lo, hi]. Degrees.
double updatedTpcAngle(double angleDeg, double stickY, double rateDegPerSec, double dt, double lo,
                       double hi);
/// D-pad down: d += rate * dt; up: d -= rate * dt; both held cancel; clamped to
/// [lo, hi]. Metres.
double updatedZoom(double distance, bool dpadUp, bool dpadDown, double rateMetresPerSec, double dt,
                   double lo, double hi);

}  // namespace gamecam::detail
