// The motion limit: a bounded change of velocity between updates.
#include "motion_limit.h"

namespace gamecam::detail {

bool MotionLimit::limit(Body& body, double dt, double maxAcceleration) {
  const Eigen::Vector3d v = (body.position - start_) / dt;
  const Eigen::Vector3d change = v - velocity_;
  const double most = maxAcceleration * dt;
  if (!(change.norm() > most)) {
    velocity_ = v;
    return false;
  }
  velocity_ += change * (most / change.norm());
  body.position = start_ + velocity_ * dt;
  body.velocity = velocity_;
  return true;
}

void MotionLimit::track(const Body& body, double dt) { velocity_ = (body.position - start_) / dt; }

}  // namespace gamecam::detail
