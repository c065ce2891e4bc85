// Validation of the camera's settings, group by group.
#include "gamecam/camera_settings.h"

#include <cmath>
#include <initializer_list>

#include "gamecam/camera_types.h"

namespace gamecam {

namespace {
bool allFinite(std::initializer_list<float> values) {
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}
}  // namespace

bool RaySettings::valid() const {
  return allFinite({margin, icClearance}) && margin >= 0 && icClearance >= 0;
}

bool SphereSettings::valid() const {
  return allFinite({radius, penaltyStiffness}) && radius >= 0 && penaltyStiffness >= 0;
}

bool LineOfSightSettings::valid() const {
  return allFinite({sweepRadius, clampRadius, releaseDelay, releaseRate, sweepLookAhead,
                    lookAheadTime, pullInFrequency, pullInMaxAcceleration, modeBlendTime}) &&
         sweepRadius >= 0 && clampRadius >= 0 && releaseDelay >= 0 && releaseRate >= 0 &&
         sweepLookAhead >= 0 && modeBlendTime >= 0 && lookAheadTime >= 0 && pullInFrequency > 0 &&
         pullInMaxAcceleration > 0;
}

bool GuardSettings::valid() const {
  return allFinite({radius, extrapolate, rescueSpeed, rescueAcceleration, brakeAcceleration,
                    maxAcceleration}) &&
         radius > 0 && extrapolate >= 0 && rescueSpeed > 0 && rescueAcceleration > 0 &&
         brakeAcceleration > 0 && maxAcceleration > 0;
}

bool SubjectSettings::valid() const {
  return allFinite({radius, height, focusHeight}) && radius >= 0 && height >= 2 * radius &&
         focusHeight >= 0 && focusHeight <= height;
}

bool ViewpointSearchSettings::valid() const {
  return allFinite({probeRadius,   minSeenFraction, maxScreenHeight,   closeShotSlack,
                    framingMargin, probeMaxAge,     predictionTime,    returnDelay,
                    switchMargin,  yawCost,         elevationCost,     pullInCost,
                    travelCost,    swingRate,       swingAcceleration, minElevation,
                    maxElevation,  aimStiffness,    modeBlendTime,     exitTime,
                    exitPatience,  enterTime,       exitAimStiffness,  keepOutAcceleration}) &&
         probesPerUpdate >= 1 && probesPerUpdate < kMaxViewProbes - 1 && probeRadius > 0 &&
         minSeenFraction >= 0 && minSeenFraction <= 1 && maxScreenHeight > 0 &&
         closeShotSlack > 0 && framingMargin > 0 && probeMaxAge > 0 && predictionTime >= 0 &&
         returnDelay >= 0 && switchMargin >= 0 && yawCost >= 0 && elevationCost >= 0 &&
         pullInCost >= 0 && travelCost >= 0 && swingRate > 0 && swingAcceleration > 0 &&
         minElevation >= -89.9f && maxElevation <= 89.9f && minElevation <= maxElevation &&
         aimStiffness > 0 && exitAimStiffness > 0 && modeBlendTime >= 0 && exitTime >= 0 &&
         exitPatience >= 0 && enterTime >= 0 && keepOutAcceleration > 0;
}

bool CameraSettings::valid() const {
  const bool finite = allFinite({positionStiffness, yawStiffness, pitchStiffness, stiffnessScale,
                                 dampingRatio, maxSubstep, maxElapsed, tpcAngleRate, zoomRate,
                                 tpcAngleMin, tpcAngleMax, tpcDistanceMin, tpcDistanceMax,
                                 icDistanceMin, icDistanceMax, nearPlane, farPlane});
  return finite && positionStiffness > 0 && yawStiffness > 0 && pitchStiffness > 0 &&
         stiffnessScale > 0 && dampingRatio >= 0 && maxSubstep > 0 && maxElapsed > 0 &&
         tpcAngleRate >= 0 && zoomRate >= 0 && tpcAngleMin <= tpcAngleMax &&
         tpcAngleMin >= -89.9f && tpcAngleMax <= 89.9f && tpcDistanceMin > 0 &&
         tpcDistanceMin <= tpcDistanceMax && icDistanceMin > 0 && icDistanceMin <= icDistanceMax &&
         nearPlane > 0 && farPlane > nearPlane && ray.valid() && sphere.valid() &&
         lineOfSight.valid() && search.valid() && guard.valid() && subject.valid();
}

}  // namespace gamecam
