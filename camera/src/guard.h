// The guard as a stage of the camera (beyond the thesis): the camera's own motion over the next
// update is published as a sphere sweep; the reported first contact and its normal become a
// plane the camera does not cross after its next integration (it slides along it, the velocity
// into the plane removed), so it neither enters geometry nor is teleported out of it; at an
// inside corner the last update's plane holds too.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "camera_state.h"
#include "gamecam/camera_settings.h"
#include "gamecam/camera_types.h"

namespace gamecam::detail {

class Guard {
 public:
  /// The published motion sweep (radius 0: nothing to test).
  SphereSweep sweep() const;
  /// Takes the sweep's first-contact distance (m) and the surface normal there (any length;
  /// zero: unknown, the sweep's direction reversed is taken).
  void report(double contactDistance, const Eigen::Vector3d& normal);
  /// After the integration: keeps the body on the free side of the reported contact's plane;
  /// when the sweep touched already at its start (the camera nearer geometry than the radius),
  /// also moves it out along the normal at a speed that grows by settings.rescueAcceleration up
  /// to settings.rescueSpeed (no jump). Returns whether it moved the body.
  bool constrain(Body& body, double dt, const GuardSettings& settings);
  /// Keeps the body on the free side of the contact plane constrain() last used, and of the one
  /// before it at a corner (whatever moved it since), without a push out. Returns whether it
  /// moved the body.
  bool keepPlane(Body& body) const;
  /// Publishes the sweep from `position` towards `predicted` (where the camera will be after
  /// the next update, `dt` s on), extended by settings.extrapolate times that motion, or as far
  /// as the camera at that speed needs to stop at settings.brakeAcceleration when that is further.
  void publish(bool enabled, const Eigen::Vector3d& position, const Eigen::Vector3d& predicted,
               double dt, const GuardSettings& settings);
  /// Forgets the pending contact and the plane (the camera was placed elsewhere).
  void reset() {
    pending_ = false;
    planeActive_ = false;
    secondActive_ = false;
    touching_ = false;
    outSpeed_ = 0.0;
  }

 private:
  /// A contact's plane: through `point` (moved out with a push out), unit `normal` towards the
  /// free side, `met` the sphere's centre where the sweep met its face.
  struct Plane {
    Eigen::Vector3d point{0, 0, 0};   // m
    Eigen::Vector3d met{0, 0, 0};     // m
    Eigen::Vector3d normal{0, 0, 0};  // unit
  };
  /// Whether `old` holds beside a new contact's plane (the sphere's centre `met` where it met
  /// it, normal `n`): another face of an inside corner that the sweep starts on.
  bool holdsBeside(const Plane& old, const Eigen::Vector3d& met, const Eigen::Vector3d& n) const;
  /// Slows the body's velocity into plane_ so that it can stop on it at brakeAcceleration, when
  /// stopping there in one update would exceed maxAcceleration. Returns whether it did.
  bool brake(Body& body, double dt, const GuardSettings& settings) const;

  Eigen::Vector3d from_{0, 0, 0};
  Eigen::Vector3d to_{0, 0, 0};
  double radius_ = 0.0;
  bool pending_ = false;
  double contact_ = 0.0;
  Eigen::Vector3d normal_{0, 0, 0};
  double outSpeed_ = 0.0;     // m/s of a push out of a start contact
  bool planeActive_ = false;  // constrain() found a contact: plane_ holds
  Plane plane_;
  bool touching_ = false;      // the plane holds the sphere touching a face (not pushed out of one)
  bool secondActive_ = false;  // the last update's plane holds too (a corner): second_
  Plane second_;
};

}  // namespace gamecam::detail
