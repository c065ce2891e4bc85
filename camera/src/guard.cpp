// The guard: the camera's motion swept, a contact's plane kept.
#include "guard.h"

#include <algorithm>
#include <cmath>

#include "line_of_sight.h"

namespace gamecam::detail {

namespace {
constexpr double kSameNormal = 0.999;  // cosine: a start contact's normal is the last plane's
constexpr double kOnPlane = 1e-3;      // m: the sweep starts on the last plane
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
  Eigen::Vector3d contact = from_ + along * std::max(0.0, contact_);
  bool moved = false;
  if (contact_ <= 0.0 && normal_.norm() > 1e-9) {  // too near already: out, gradually
    outSpeed_ = std::min(double(s.rescueSpeed), outSpeed_ + double(s.rescueAcceleration) * dt);
    body.position += n * (outSpeed_ * dt);
    // the plane goes out with it: whatever moved the camera in this update, it ends out there;
    // not from a plane that held the sphere touching a face, met again with its normal (not
    // inside: pushed off it, the camera would come back onto it the next update)
    const bool touching = hadPlane && touching_ && n.dot(planeNormal_) > kSameNormal &&
                          std::abs(planeNormal_.dot(from_ - planePoint_)) < kOnPlane;
    if (!touching) contact += n * (outSpeed_ * dt);
    touching_ = touching;
    moved = true;
  } else {
    outSpeed_ = 0.0;
    touching_ = true;  // the sphere's centre where it touches the face
  }
  planeActive_ = true;
  planePoint_ = contact;
  planeNormal_ = n;
  if (keepPlane(body)) return true;
  const double into = n.dot(body.velocity);
  if (moved && into < 0.0) body.velocity -= n * into;
  return moved;
}

bool Guard::keepPlane(Body& body) const {
  if (!planeActive_) return false;
  const double depth = planeNormal_.dot(body.position - planePoint_);
  if (depth >= 0.0) return false;
  body.position -= planeNormal_ * depth;
  const double into = planeNormal_.dot(body.velocity);
  if (into < 0.0) body.velocity -= planeNormal_ * into;
  return true;
}

void Guard::publish(bool enabled, const Eigen::Vector3d& position, const Eigen::Vector3d& predicted,
                    const GuardSettings& s) {
  pending_ = false;
  from_ = position;
  to_ = predicted + (predicted - position) * double(s.extrapolate);
  radius_ = enabled ? double(s.radius) : 0.0;
}

}  // namespace gamecam::detail
