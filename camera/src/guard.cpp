// The guard: the camera's motion swept, a contact's plane kept.
#include "guard.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "line_of_sight.h"

namespace gamecam::detail {

namespace {
constexpr double kSameNormal = 0.999;  // cosine: a start contact's normal is the last plane's
constexpr double kOnPlane = 1e-3;      // m: the sweep starts on the last plane
constexpr double kFacing = -0.5;       // cosine: two planes facing each other more are a slot
constexpr double kNearPlane = 0.01;    // m: a sweep starting this near a plane (or behind) is on it

// Puts `body` back on the free side of the plane through `point` with unit normal `n`, the
// velocity into it removed. Returns whether it was behind.
bool pushOut(Body& body, const Eigen::Vector3d& point, const Eigen::Vector3d& n) {
  const double depth = n.dot(body.position - point);
  if (depth >= 0.0) return false;
  body.position -= n * depth;
  const double into = n.dot(body.velocity);
  if (into < 0.0) body.velocity -= n * into;
  return true;
}
}  // namespace

SphereSweep Guard::sweep() const {
  return SphereSweep{from_.cast<float>(), to_.cast<float>(), static_cast<float>(radius_)};
}

void Guard::report(double contactDistance, const Eigen::Vector3d& normal) {
  pending_ = true;
  contact_ = contactDistance;
  normal_ = normal;
}

bool Guard::constrain(Body& body, double dt, const GuardSettings& s) {
  const bool hadPlane = planeActive_;
  planeActive_ = false;
  if (!pending_) {
    outSpeed_ = 0.0;
    return false;
  }
  pending_ = false;
  const SweepD sweep{from_, to_, radius_};
  const double length = sweepLength(sweep);
  if (!(length > 0.0) || !sweepHit(contact_, length)) {
    outSpeed_ = 0.0;
    return false;
  }
  const Eigen::Vector3d along = (to_ - from_) / length;
  const Eigen::Vector3d n =
      normal_.norm() > 1e-9 ? Eigen::Vector3d(normal_.normalized()) : Eigen::Vector3d(-along);
  const Eigen::Vector3d met = from_ + along * std::max(0.0, contact_);  // the sphere's centre
  Eigen::Vector3d contact = met;
  bool moved = false;
  if (contact_ <= 0.0 && normal_.norm() > 1e-9) {  // too near already: out, gradually
    outSpeed_ = std::min(double(s.rescueSpeed), outSpeed_ + double(s.rescueAcceleration) * dt);
    body.position += n * (outSpeed_ * dt);
    // the plane goes out with it: whatever moved the camera in this update, it ends out there;
    // not from a plane that held the sphere touching a face, met again with its normal (not
    // inside: pushed off it, the camera would come back onto it the next update)
    const bool touching = hadPlane && touching_ && n.dot(plane_.normal) > kSameNormal &&
                          std::abs(plane_.normal.dot(from_ - plane_.point)) < kOnPlane;
    if (!touching) contact += n * (outSpeed_ * dt);
    touching_ = touching;
    moved = true;
  } else {
    outSpeed_ = 0.0;
    touching_ = true;  // the sphere's centre where it touches the face
  }
  // an inside corner: a plane of the last update met at another face holds too while the
  // sweep starts on it (one plane at a time, the camera slid along the new face into the old
  // one: 0.2 m deep at a wall's corner, every other update)
  const bool hadSecond = secondActive_;
  secondActive_ = false;
  if (hadPlane && holdsBeside(plane_, met, n)) {
    secondActive_ = true;
    second_ = plane_;
  } else if (hadPlane && hadSecond && holdsBeside(second_, met, n)) {
    secondActive_ = true;  // second_ stays
  }
  planeActive_ = true;
  plane_ = Plane{contact, met, n};
  if (keepPlane(body)) return true;
  const double into = n.dot(body.velocity);
  if (moved && into < 0.0) body.velocity -= n * into;
  return brake(body, dt, s) || moved;
}

bool Guard::brake(Body& body, double dt, const GuardSettings& s) const {
  // the most speed into the plane from which, slowing by a*dt an update and moving on at the
  // slower speed, the camera stops on it: v^2/(2a) + v*dt/2 = gap
  const double a = s.brakeAcceleration;
  const double gap = std::max(0.0, plane_.normal.dot(body.position - plane_.point));
  const double half = 0.5 * a * dt;
  const double most = std::sqrt(half * half + 2.0 * a * gap) - half;
  const double into = -plane_.normal.dot(body.velocity);
  // only a camera the plane would stop harder than the motion limit allows: a slower one is
  // stopped there as before (braked too, one sliding off a roof's edge hovered on the plane its
  // sweep grazed)
  if (!(into > most) || !(into > double(s.maxAcceleration) * dt)) return false;
  body.velocity += plane_.normal * (into - most);
  return true;
}

bool Guard::holdsBeside(const Plane& old, const Eigen::Vector3d& met,
                        const Eigen::Vector3d& n) const {
  const double turn = old.normal.dot(n);
  if (!(turn < kSameNormal) || !(turn > kFacing)) return false;         // the same face, or a slot
  if (!(old.normal.dot(from_ - old.point) < kNearPlane)) return false;  // left it
  // an inside corner: where the sphere met each face lies on the free side of the other (at an
  // outside one the old face ends where the camera goes round)
  return old.normal.dot(met - old.met) > -kNearPlane && n.dot(old.met - met) > -kNearPlane;
}

bool Guard::keepPlane(Body& body) const {
  if (!planeActive_) return false;
  const Eigen::Vector3d& n1 = plane_.normal;
  const Eigen::Vector3d& n2 = second_.normal;
  const bool first = pushOut(body, plane_.point, n1);
  if (!secondActive_ || !pushOut(body, second_.point, n2)) return first;
  // the second plane took it back across the first (a wedge sharper than a right angle): onto
  // the line the two share, the nearest point of it; the velocity along that line
  const double d1 = n1.dot(plane_.point - body.position);
  if (d1 > 0.0) {
    const double c = n1.dot(n2);
    const double d2 = n2.dot(second_.point - body.position);
    const double det = 1.0 - c * c;
    body.position += n1 * ((d1 - c * d2) / det) + n2 * ((d2 - c * d1) / det);
  }
  if (n1.dot(body.velocity) < 0.0) {
    const Eigen::Vector3d line = n1.cross(n2).normalized();
    body.velocity = line * line.dot(body.velocity);
  }
  return true;
}

void Guard::publish(bool enabled, const Eigen::Vector3d& position, const Eigen::Vector3d& predicted,
                    double dt, const GuardSettings& s) {
  pending_ = false;
  from_ = position;
  const Eigen::Vector3d motion = predicted - position;
  to_ = predicted + motion * double(s.extrapolate);
  // a fast camera's sweep goes on as far as it needs to stop (v^2 / 2a), so brake() has room
  const double step = motion.norm();
  if (dt > 0.0 && step > 0.0) {
    const double v = step / dt;
    const double stopping = v * v / (2.0 * double(s.brakeAcceleration));
    if (stopping > step * double(s.extrapolate)) to_ = predicted + motion * (stopping / step);
  }
  radius_ = enabled ? double(s.radius) : 0.0;
}

}  // namespace gamecam::detail
