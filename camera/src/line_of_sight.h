// The "smart" line of sight: swept spheres the camera publishes, the hysteresis of the
// desired distance they limit, and the clamp that keeps the camera on the free part of its
// line of sight to the player (beyond the thesis: ch. 5 asks for better visibility tests and
// look-ahead).
//
// Two sweeps of a sphere start at the player's focus F each frame:
//   desired: F -> the uncorrected desired position D (radius sweepRadius); its first contact
//            at distance t0 limits the desired distance: pulled in at once, released after a
//            delay at a rate (hysteresis);
//   current: F -> the camera's predicted next position A (radius clampRadius), predicted by
//            integrating one more update towards the desired position.
// Each reported sweep proves a capsule free of geometry: the segment from F to the first
// contact (or to the end when clear), with the sweep's radius. After the next integration the
// camera must lie in one of the "free capsules": those segments with radius r - r_near, r_near
// being the near-plane sphere's radius. If it does not (its line of sight is about to be
// blocked, or it moved where nothing was tested) it is clamped to the nearest point of them
// and its velocity loses the component that pushed it out, so it neither stays occluded nor
// bounces. Every point of a free capsule has its near-plane sphere inside the swept sphere's
// free volume, and a capsule is convex, so a camera inside one, framing a focus inside the
// swept volume, is neither occluded nor penetrating (the geometry being static).
#pragma once

#include <limits>

#include <Eigen/Core>

namespace gamecam::detail {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();
/// The look-ahead extrapolates no further than this, m (a teleported player is no velocity).
constexpr double kMaxPrediction = 10.0;

/// A sphere swept from `from` to `to` (metres).
struct SweepD {
  Eigen::Vector3d from{0, 0, 0};
  Eigen::Vector3d to{0, 0, 0};
  double radius = 0.0;
};

/// The sweep's length |to - from|, m.
double sweepLength(const SweepD& sweep);

/// Whether a reported first-contact distance means a contact: below the sweep's length by
/// more than the float rounding of a report (max(0.1 mm, 1e-6 length)). A game that reports
/// the length itself for "clear" may round it either way.
bool sweepHit(double contactDistance, double length);

/// The desired distance's limit along the line of sight and how long it has been held.
struct DistanceLimit {
  double limit = kNoLimit;  ///< m; kNoLimit: the desired distance is free
  double heldFor = 0.0;     ///< s since the last pull-in
};

/// One update of the limit with hysteresis. `allowed` is the reported free distance (the
/// desired sweep's first contact, kNoLimit when clear), `fullDistance` the uncorrected
/// desired distance, both m; dt s, releaseDelay s, releaseRate m/s.
///   allowed <= limit:         limit = allowed, heldFor = 0       (pull in at once; a contact
///                                                                at the limit holds it)
///   no limit:                 unchanged                          (free and clear)
///   heldFor += dt; < delay:   limit kept                         (hold)
///   else:                     limit = min(limit + rate dt, allowed); with a clear sweep
///                             (allowed = kNoLimit) a limit at or past the full distance
///                             is lifted (kNoLimit)               (release)
DistanceLimit updatedDistanceLimit(const DistanceLimit& current, double allowed,
                                   double fullDistance, double dt, double releaseDelay,
                                   double releaseRate);

/// The point at distance min(|desired - focus|, limit) from `focus` towards `desired`.
Eigen::Vector3d limitAlongLine(const Eigen::Vector3d& focus, const Eigen::Vector3d& desired,
                               double limit);

/// A capsule proven free by a reported sweep: every point within `radius` of the segment a-b.
struct FreeCapsule {
  Eigen::Vector3d a{0, 0, 0};
  Eigen::Vector3d b{0, 0, 0};
  double radius = 0.0;
};

/// The free capsule of a reported sweep: from `from` to the first contact (the end when the
/// report is not a hit), radius max(0, sweep.radius - nearRadius).
FreeCapsule freeCapsule(const SweepD& sweep, double contactDistance, double nearRadius);

/// `point` when it lies in one of the `count` capsules, else the nearest point of them (the
/// first on a tie). count == 0: `point`.
Eigen::Vector3d clampIntoCapsules(const Eigen::Vector3d& point, const FreeCapsule* capsules,
                                  int count);
/// Whether `point` lies in one of the `count` capsules.
bool insideCapsules(const Eigen::Vector3d& point, const FreeCapsule* capsules, int count);
/// The furthest point of the segment from `from` to `to` that the `count` capsules hold with
/// all of the segment before it, found to 1/256 of the segment by bisection: `to` when it lies
/// in them, `from` when `from` does not (the free part of a line is taken as one piece). Where
/// the capsules end before `to`, the point `clearance` (m) short of that end, no nearer `from`.
Eigen::Vector3d freeAlongSegment(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 const FreeCapsule* capsules, int count, double clearance = 0.0);

/// The point of the capsule {x : dist(x, segment a-b) <= radius} nearest to `point` (the point
/// itself when it is inside).
Eigen::Vector3d clampIntoCapsule(const Eigen::Vector3d& point, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b, double radius);

/// The velocity after the position was clamped from `before` to `after`: the component along
/// n = (before - after) / |before - after| (the way out of the free capsule) is removed when it
/// is positive, so the camera does not push on into the blocker and bounce back; the rest is
/// kept. before == after: unchanged.
Eigen::Vector3d velocityAfterClamp(const Eigen::Vector3d& velocity, const Eigen::Vector3d& before,
                                   const Eigen::Vector3d& after);

/// The unit vector a fraction s in [0, 1] of the way from unit `from` to unit `to` along the
/// great circle (slerp): the direction of a camera pivoting around the player. Nearly opposite
/// vectors turn over +Y (over +X when they are vertical).
Eigen::Vector3d slerpDirection(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double s);

/// The smoothed limit on the camera's distance from the player: it follows the hysteresis limit
/// with a critically damped spring whose acceleration is bounded, so the camera pulled in by it
/// moves fast but continuously (no cut) and its acceleration changes by at most the bound.
struct PullIn {
  double distance = kNoLimit;  ///< m; kNoLimit: inactive (the camera's distance is free)
  double rate = 0.0;           ///< m/s
};

/// One sub-step h (s) of the pull-in towards `target` (m): with e = target - distance, the
/// acceleration clamp(2 omega (w - rate), -maxAcceleration, maxAcceleration), where
/// w = sign(e) min(omega |e| / 2, sqrt(2 * 0.8 * maxAcceleration |e|)): the critically damped
/// spring (w = omega e / 2 gives omega^2 e - 2 omega rate), its rate kept to what still stops at
/// the target braking at 0.8 of the bound, so a long pull-in does not overshoot; then
/// rate += a h, distance += rate h (semi-implicit Euler). omega 1/s, maxAcceleration m/s^2. An
/// inactive pull-in is returned unchanged.
PullIn pulledIn(const PullIn& current, double target, double omega, double maxAcceleration,
                double h);

/// Keeps `position` within `limit` (m) of `focus`: beyond it, it is moved towards the focus along
/// its own line to the focus (the direction a clear sweep from the focus proved free), and the
/// velocity's component away from the focus, relative to the focus's `focusVelocity`, is cut to
/// `limitRate` (m/s) when larger, so it follows the limit without pushing against it.
/// Returns whether it moved the position.
bool keepWithinDistance(Eigen::Vector3d& position, Eigen::Vector3d& velocity,
                        const Eigen::Vector3d& focus, const Eigen::Vector3d& focusVelocity,
                        double limit, double limitRate);

/// Places `position` at `distance` (m) from `focus` along its own line to it and sets the
/// velocity's component along that line, relative to `focusVelocity`, to `rate` (m/s): a camera
/// held on a spring arm whose length the pull-in sets. position == focus: unchanged.
void keepAtDistance(Eigen::Vector3d& position, Eigen::Vector3d& velocity,
                    const Eigen::Vector3d& focus, const Eigen::Vector3d& focusVelocity,
                    double distance, double rate);

/// A camera held at the pull-in distance is let go once the spring's target is this much
/// closer to the focus, m.
constexpr double kPinTolerance = 0.01;

/// `displacement` shortened to at most `maxLength` (m); a prediction no further than that.
Eigen::Vector3d limitedDisplacement(const Eigen::Vector3d& displacement, double maxLength);

/// The offset `current` carried on by `ratio` times the change from `previous` (both m): turned
/// about the axis previous x current by ratio times their angle (at most 90 deg), its length
/// changed by ratio times the length change (never below 0). The desired position's offset from
/// the player a look-ahead of ratio updates later: a turning player's camera swings on its
/// circle instead of flying off along the tangent.
Eigen::Vector3d extrapolatedOffset(const Eigen::Vector3d& previous, const Eigen::Vector3d& current,
                                   double ratio);

/// 3x^2 - 2x^3 for x clamped to [0, 1]: 0 and 1 with zero slope at both ends.
double smoothstep(double x);
/// 6x^5 - 15x^4 + 10x^3 for x clamped to [0, 1]: zero slope and curvature at both ends, so a path
/// timed by it starts and stops without a jump in acceleration.
double smootherstep(double x);
/// d smootherstep / dx = 30x^2 (1 - x)^2 for x in [0, 1], 0 outside.
double smootherstepSlope(double x);
/// The highest speed (m/s) that still comes to rest within `distance` (m) losing
/// `acceleration` * dt (m/s^2, s) an update: with x = distance / (acceleration dt^2), the speeds
/// n, n - 1, ..., 1 times acceleration dt cover acceleration dt^2 n (n + 1) / 2, so
/// acceleration dt (sqrt(2x + 1/4) - 1/2); never below acceleration dt (it arrives).
double arrivingSpeed(double distance, double dt, double acceleration);

/// Radius of the sphere around the eye enclosing the near-plane rectangle, m:
/// sqrt(n^2 + (n tan(fovY/2))^2 (1 + aspect^2)); 0.138 m for n = 0.1 m, 50 deg, 16:9.
double nearPlaneSphereRadius(double nearPlane, double fovYDeg, double aspect);

}  // namespace gamecam::detail
