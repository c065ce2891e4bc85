// The motion limit (part of the guard): the camera's velocity changes by at most a bounded
// acceleration from one update to the next, so no stage's correction (a contact plane let go,
// a keep-out, a rescue) shows as a cut. Metres, seconds.
#pragma once

#include <Eigen/Core>

#include "camera_state.h"

namespace gamecam::detail {

class MotionLimit {
 public:
  /// Remembers where the body starts this update.
  void begin(const Body& body) { start_ = body.position; }
  /// Moves the body back along its displacement this update so that its velocity over the
  /// update, (position - start) / dt, differs from the last update's by at most
  /// maxAcceleration * dt (m/s^2); the body's velocity becomes that velocity where it was
  /// limited. Returns whether it moved the body.
  bool limit(Body& body, double dt, double maxAcceleration);
  /// Takes the body's velocity over this update as it is (an update the limit does not apply to).
  void track(const Body& body, double dt);
  /// The camera was placed at rest: the last update's velocity is zero.
  void reset() { velocity_ = Eigen::Vector3d::Zero(); }
  /// The velocity (m/s) over the last limited update.
  const Eigen::Vector3d& lastVelocity() const { return velocity_; }

 private:
  Eigen::Vector3d start_{0, 0, 0};
  Eigen::Vector3d velocity_{0, 0, 0};
};

}  // namespace gamecam::detail
