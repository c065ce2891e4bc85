// CameraGlue: the game's half of the thesis interface (fig. 4.2, appendix A.3):
// after each camera update, test the camera's ray, bounding sphere and sphere
// sweeps against the level with Bullet and report the results for the next update.
#pragma once

#include <cmath>
#include <optional>

#include <Eigen/Core>

#include <gamecam/game/collision_world.h>
#include <gamecam/game_camera.h>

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
  int sweepsTested = 0;               ///< sphere sweeps with something to test (0..4)
  float desiredSweepContact = -1.0f;  ///< m, first contact of the desired sweep; -1: clear
  float currentSweepContact = -1.0f;  ///< m, first contact of the current sweep; -1: clear
  float aheadSweepContact = -1.0f;    ///< m, first contact of the look-ahead sweep; -1: clear
  float pathSweepContact = -1.0f;     ///< m, first contact of the focus-path sweep; -1: clear
  float motionSweepContact = -1.0f;   ///< m, first contact of the camera's motion sweep; -1: clear
  int probesTested = 0;               ///< view probes answered (viewpoint search)
  int probeRays = 0;                  ///< sight segments tested for them
};

/// The first contact of a sphere swept from `from` to `to`: the distance its centre travelled
/// (m) and the unit surface normal there, facing the sphere (zero when it cannot be told).
struct SweepHit {
  float distance = 0.0f;
  Eigen::Vector3f normal{0, 0, 0};
};

/// sphereSweep() with the contact's normal; a sphere touching at `from` gives distance 0 and
/// the direction from the touching triangles' mean nearest point to `from`.
std::optional<SweepHit> sphereSweepHit(const CollisionWorld& world, const Eigen::Vector3f& from,
                                       const Eigen::Vector3f& to, float radius);

/// The distance from `from` to the centre of a sphere of `radius` moving to `to` when it first
/// touches the world's geometry (Bullet convexSweepTest with a btSphereShape, closest hit), m,
/// in [0, |to - from|]; nullopt when it touches nothing, when from == to, radius <= 0 or an
/// input is not finite. A sphere already touching geometry at `from` gives 0.
std::optional<float> sphereSweep(const CollisionWorld& world, const Eigen::Vector3f& from,
                                 const Eigen::Vector3f& to, float radius);

/// Answers a GameCamera's queries against a CollisionWorld. The player is not in
/// the world, so it is excluded from every query by construction.
class CameraGlue {
 public:
  explicit CameraGlue(const CollisionWorld& world) : world_(world) {}

  /// Call after camera.update(): answers every query the camera published (those of the
  /// strategies it runs; the others have nothing to test). Casts intersectionRay() (closest
  /// hit) and reports t; contact-tests boundingSphere(), sub-stepping from the previous frame's
  /// centre when the camera moved more than a radius, and reports C_avg (the mean nearest point
  /// of the contacting triangles) and the sub-step position where the contact was first found;
  /// sweeps every sphereSweep() and reports each first contact (or the sweep's length when
  /// clear).
  GlueReport report(GameCamera& camera) {
    GlueReport out;
    reportRay(camera, out);
    reportSweeps(camera, out);
    reportMotion(camera, out);
    reportProbes(camera, out);
    reportSphere(camera, out);
    return out;
  }
  /// The ray part of report().
  void reportRay(GameCamera& camera, GlueReport& out);
  /// The sweep part of report(): every sweep with something to test is reported, hit or not.
  void reportSweeps(GameCamera& camera, GlueReport& out);
  /// The guard's motion sweep of report(): its first contact and the normal there.
  void reportMotion(GameCamera& camera, GlueReport& out);
  /// The view probes of report(): each probe's sweep, then the sight segments from where its
  /// sphere stopped to each target.
  void reportProbes(GameCamera& camera, GlueReport& out);
  /// The sphere part of report(); a sphere of radius 0 is only remembered (for the next
  /// frame's sub-steps).
  void reportSphere(GameCamera& camera, GlueReport& out);

  /// Forget the previous sphere position (after a cut or a teleport).
  void reset() { previousCenter_.reset(); }

 private:
  /// The first contact of a valid sweep (nullopt: clear); the start's contact test is kept for
  /// the next sweeps from the same start and radius (most start at the player's focus).
  std::optional<float> sweepContact(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                                    float radius);

  const CollisionWorld& world_;
  std::optional<Eigen::Vector3f> previousCenter_;
  Eigen::Vector3f testedStart_{NAN, NAN, NAN};  // of the last start contact test
  float testedRadius_ = NAN;
  bool startTouches_ = false;
  SphereContacts contacts_;  // reused storage
};

}  // namespace gamecam::game
