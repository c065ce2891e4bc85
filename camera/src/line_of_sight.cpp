// Sweeps, the desired-distance hysteresis and the capsule clamp of the "smart" line of sight.
#include "line_of_sight.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "angles.h"

namespace gamecam::detail {

namespace {
// Of the bounded acceleration a pull-in keeps in hand for braking.
constexpr double kBrakingShare = 0.8;
}  // namespace

double sweepLength(const SweepD& sweep) { return (sweep.to - sweep.from).norm(); }

bool sweepHit(double contactDistance, double length) {
  return contactDistance < length - std::max(1e-4, 1e-6 * length);
}

DistanceLimit updatedDistanceLimit(const DistanceLimit& current, double allowed,
                                   double fullDistance, double dt, double releaseDelay,
                                   double releaseRate) {
  DistanceLimit d = current;
  if (allowed <= d.limit) {  // pulled in, or the contact still at the limit: hold from now
    d.limit = allowed;
    d.heldFor = 0.0;
    return d;
  }
  if (d.limit == kNoLimit) return d;
  d.heldFor += dt;
  if (d.heldFor < releaseDelay) return d;
  d.limit = std::min(d.limit + releaseRate * dt, allowed);
  if (allowed == kNoLimit && d.limit >= fullDistance) d.limit = kNoLimit;
  return d;
}

Eigen::Vector3d limitAlongLine(const Eigen::Vector3d& focus, const Eigen::Vector3d& desired,
                               double limit) {
  const Eigen::Vector3d d = desired - focus;
  const double length = d.norm();
  if (!(length > limit)) return desired;  // also when limit is kNoLimit
  return focus + d * (std::max(0.0, limit) / length);
}

Eigen::Vector3d clampIntoCapsule(const Eigen::Vector3d& point, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  const Eigen::Vector3d nearest = a + ab * s;
  const Eigen::Vector3d offset = point - nearest;
  const double distance = offset.norm();
  if (distance <= radius) return point;
  return nearest + offset * (std::max(0.0, radius) / distance);
}

FreeCapsule freeCapsule(const SweepD& sweep, double contactDistance, double nearRadius) {
  const double length = sweepLength(sweep);
  FreeCapsule c;
  c.a = sweep.from;
  c.b = sweep.to;
  if (length > 0.0 && sweepHit(contactDistance, length)) {
    c.b = sweep.from + (sweep.to - sweep.from) * (std::max(0.0, contactDistance) / length);
  }
  c.radius = std::max(0.0, sweep.radius - nearRadius);
  return c;
}

Eigen::Vector3d clampIntoCapsules(const Eigen::Vector3d& point, const FreeCapsule* capsules,
                                  int count) {
  Eigen::Vector3d best = point;
  double bestDistance = kNoLimit;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p =
        clampIntoCapsule(point, capsules[i].a, capsules[i].b, capsules[i].radius);
    if (p == point) return point;
    const double d = (p - point).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = p;
    }
  }
  return best;
}

bool insideCapsules(const Eigen::Vector3d& point, const FreeCapsule* capsules, int count) {
  return clampIntoCapsules(point, capsules, count) == point;
}

Eigen::Vector3d freeAlongSegment(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 const FreeCapsule* capsules, int count, double clearance) {
  const auto inside = [&](const Eigen::Vector3d& p) { return insideCapsules(p, capsules, count); };
  if (inside(to)) return to;
  if (!inside(from)) return from;
  double lo = 0.0, hi = 1.0;  // held at lo, not at hi
  for (int i = 0; i < 8; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(from + (to - from) * mid) ? lo : hi) = mid;
  }
  const double length = (to - from).norm();
  return from + (to - from) * std::max(0.0, lo - clearance / length);
}

Eigen::Vector3d velocityAfterClamp(const Eigen::Vector3d& velocity, const Eigen::Vector3d& before,
                                   const Eigen::Vector3d& after) {
  const Eigen::Vector3d out = before - after;
  const double length = out.norm();
  if (!(length > 0.0)) return velocity;
  const Eigen::Vector3d n = out / length;
  const double outward = velocity.dot(n);
  return outward > 0.0 ? Eigen::Vector3d(velocity - n * outward) : velocity;
}

Eigen::Vector3d slerpDirection(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double s) {
  const double c = std::clamp(from.dot(to), -1.0, 1.0);
  Eigen::Vector3d axis = from.cross(to);
  double sine = axis.norm();
  if (sine < 1e-9) {
    if (c > 0.0) return to;  // the same direction
    // opposite: turn over +Y, or over +X for vertical vectors
    const Eigen::Vector3d over =
        std::abs(from.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    axis = from.cross(over).normalized();
    sine = 0.0;
  } else {
    axis /= sine;
  }
  const double angle = std::atan2(sine, c) * std::clamp(s, 0.0, 1.0);
  // Rodrigues' rotation of `from` about `axis` (perpendicular to it) by `angle`
  return from * std::cos(angle) + axis.cross(from) * std::sin(angle);
}

PullIn pulledIn(const PullIn& current, double target, double omega, double maxAcceleration,
                double h) {
  if (current.distance == kNoLimit) return current;
  // the critically damped spring, omega^2 e - 2 omega rate = 2 omega (omega e / 2 - rate), tracks
  // the rate omega e / 2; that rate is kept to what still stops at the target with the bounded
  // acceleration (a saturated spring alone overshoots a long way)
  const double e = target - current.distance;
  const double stoppable = std::sqrt(2.0 * kBrakingShare * maxAcceleration * std::abs(e));
  const double wanted = std::copysign(std::min(omega * std::abs(e) / 2.0, stoppable), e);
  double a = std::clamp(2.0 * omega * (wanted - current.rate), -maxAcceleration, maxAcceleration);
  // moving towards the target faster than braking at the share allows: brake as hard as needed
  if (current.rate * e > 0.0 && std::abs(e) > 0.0) {
    const double needed = current.rate * current.rate / (2.0 * std::abs(e));
    if (needed >= kBrakingShare * maxAcceleration) {
      a = -std::copysign(std::min(maxAcceleration, needed), current.rate);
    }
  }
  PullIn p;
  p.rate = current.rate + a * h;
  p.distance = current.distance + p.rate * h;
  return p;
}

bool keepWithinDistance(Eigen::Vector3d& position, Eigen::Vector3d& velocity,
                        const Eigen::Vector3d& focus, const Eigen::Vector3d& focusVelocity,
                        double limit, double limitRate) {
  const Eigen::Vector3d offset = position - focus;
  const double distance = offset.norm();
  if (!(distance > limit) || !(distance > 0.0)) return false;
  const Eigen::Vector3d u = offset / distance;
  position = focus + u * std::max(0.0, limit);
  const double outward = (velocity - focusVelocity).dot(u);
  if (outward > limitRate) velocity -= u * (outward - limitRate);
  return true;
}

void keepAtDistance(Eigen::Vector3d& position, Eigen::Vector3d& velocity,
                    const Eigen::Vector3d& focus, const Eigen::Vector3d& focusVelocity,
                    double distance, double rate) {
  const Eigen::Vector3d offset = position - focus;
  const double r = offset.norm();
  if (!(r > 0.0)) return;
  const Eigen::Vector3d u = offset / r;
  position = focus + u * std::max(0.0, distance);
  velocity += u * (rate - (velocity - focusVelocity).dot(u));
}

Eigen::Vector3d limitedDisplacement(const Eigen::Vector3d& displacement, double maxLength) {
  const double length = displacement.norm();
  if (!(length > maxLength)) return displacement;
  return displacement * (maxLength / length);
}

Eigen::Vector3d extrapolatedOffset(const Eigen::Vector3d& previous, const Eigen::Vector3d& current,
                                   double ratio) {
  const double lp = previous.norm();
  const double lc = current.norm();
  if (!(lp > 0.0) || !(lc > 0.0)) return current;
  const double length = std::max(0.0, lc + (lc - lp) * ratio);
  const Eigen::Vector3d axis = previous.cross(current);
  const double sine = axis.norm();
  const Eigen::Vector3d u = current / lc;
  if (!(sine > 1e-12 * lp * lc)) return u * length;
  const double angle = std::min(std::atan2(sine, previous.dot(current)) * ratio, 0.5 * kPi);
  const Eigen::Vector3d k = axis / sine;
  return (u * std::cos(angle) + k.cross(u) * std::sin(angle)) * length;
}

double smoothstep(double x) {
  const double t = std::clamp(x, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double smootherstep(double x) {
  const double t = std::clamp(x, 0.0, 1.0);
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

double smootherstepSlope(double x) {
  if (!(x > 0.0 && x < 1.0)) return 0.0;
  const double r = x * (1.0 - x);
  return 30.0 * r * r;
}

double arrivingSpeed(double distance, double dt, double acceleration) {
  const double step = acceleration * dt;
  const double x = std::max(0.0, distance) / (step * dt);
  return step * std::max(1.0, std::sqrt(2.0 * x + 0.25) - 0.5);
}

double nearPlaneSphereRadius(double nearPlane, double fovYDeg, double aspect) {
  const double halfHeight = nearPlane * std::tan(0.5 * fovYDeg * kDegToRad);
  return std::sqrt(nearPlane * nearPlane + halfHeight * halfHeight * (1.0 + aspect * aspect));
}

}  // namespace gamecam::detail
