// CameraGlue: the game's half of the thesis interface (fig. 4.2, appendix A.3):
// after each camera update, test the camera's ray and bounding sphere against
// the level with Bullet and report the results for the next update.
#pragma once

#include <optional>

#include <Eigen/Core>

#include <gamecam/game/collision_world.h>
#include <gamecam/game_camera.h>

#include "avoidance.h"

namespace gamecam::game {

/// What the glue found and told the camera this frame.
struct GlueReport {
  bool rayTested = false;             ///< the ray had something to test (maxT > 0)
  float rayHit = -1.0f;               ///< m, the t reported (0 < t < maxT); -1: no hit reported
  int sphereContacts = 0;             ///< triangles touching the sphere where it was found
  bool sphereReported = false;        ///< setCollisionParameter() was called
  Eigen::Vector3f avgPoint{0, 0, 0};  ///< C_avg reported, m
  Eigen::Vector3f substep{0, 0, 0};   ///< P_sub reported, m
  int substeps = 0;                   ///< sphere positions tested along the motion
};

/// Answers a GameCamera's queries against a CollisionWorld. The player is not in
/// the world, so it is excluded from every query by construction.
class CameraGlue {
 public:
  explicit CameraGlue(const CollisionWorld& world) : world_(world) {}

  /// Call after camera.update(): casts intersectionRay() (closest hit) and reports t
  /// when `flags.ray`; contact-tests boundingSphere() when `flags.sphere`, sub-stepping
  /// from the previous frame's centre when the camera moved more than a radius, and
  /// reports C_avg (the mean nearest point of the contacting triangles) and the
  /// sub-step position where the contact was first found.
  GlueReport report(GameCamera& camera, const AvoidanceFlags& flags) {
    GlueReport out;
    if (flags.ray) reportRay(camera, out);
    reportSphere(camera, flags.sphere, out);
    return out;
  }
  /// The ray half of report().
  void reportRay(GameCamera& camera, GlueReport& out);
  /// The sphere half of report(); `test` false only remembers the sphere's position.
  void reportSphere(GameCamera& camera, bool test, GlueReport& out);

  /// Forget the previous sphere position (after a cut or a teleport).
  void reset() { previousCenter_.reset(); }

 private:
  const CollisionWorld& world_;
  std::optional<Eigen::Vector3f> previousCenter_;
  SphereContacts contacts_;  // reused storage
};

}  // namespace gamecam::game
