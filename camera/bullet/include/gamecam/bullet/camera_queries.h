// CameraQueries: the game's half of the camera interface (thesis fig. 4.2, appendix A.3) for a
// game on Bullet: after each camera update, one call answers every query the GameCamera
// published (its ray, bounding sphere, the line of sight's and guard's sphere sweeps and the
// viewpoint search's view probes) from a btCollisionWorld, and reports the results back.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include <gamecam/bullet/world_queries.h>
#include <gamecam/game_camera.h>

namespace gamecam::bullet {

/// What the queries found and told the camera this frame (distances in metres).
struct QueryReport {
  bool rayTested = false;             ///< the ray had something to test (maxT > 0)
  float rayHit = -1.0f;               ///< t reported (0 < t < maxT); -1: no hit reported
  int sphereContacts = 0;             ///< triangles / shapes touching the sphere where found
  bool sphereReported = false;        ///< setCollisionParameter() was called
  Eigen::Vector3f avgPoint{0, 0, 0};  ///< C_avg reported
  Eigen::Vector3f substep{0, 0, 0};   ///< P_sub reported
  int substeps = 0;                   ///< sphere positions tested along the motion
  int sweepsTested = 0;               ///< sphere sweeps with something to test (0..5)
  float desiredSweepContact = -1.0f;  ///< first contact of the desired sweep; -1: clear
  float currentSweepContact = -1.0f;  ///< first contact of the current sweep; -1: clear
  float aheadSweepContact = -1.0f;    ///< first contact of the look-ahead sweep; -1: clear
  float pathSweepContact = -1.0f;     ///< first contact of the focus-path sweep; -1: clear
  float motionSweepContact = -1.0f;   ///< first contact of the camera's motion sweep; -1: clear
  int probesTested = 0;               ///< view probes answered (viewpoint search)
  int probeRays = 0;                  ///< sight segments tested for them
};

/// Answers a GameCamera's queries against a btCollisionWorld, seeing the objects `filter` lets
/// through (give the player's own objects a group the mask leaves out: the camera must not
/// collide with the player). The world must outlive this object; it is only read.
class CameraQueries {
 public:
  explicit CameraQueries(const btCollisionWorld& world, const QueryFilter& filter = {})
      : world_(world), filter_(filter) {}

  /// Call after camera.update(): answers every query the camera published (those of the
  /// strategies it runs; the others have nothing to test). Casts intersectionRay() (closest
  /// hit) and reports t; sweeps every sphereSweep() and reports each first contact (or the
  /// sweep's length when clear), the motion sweep with its normal; sweeps each view probe and
  /// tests the sight segments from where its sphere stopped to each target; contact-tests
  /// boundingSphere(), sub-stepping from the previous call's centre when the camera moved more
  /// than a radius, and reports C_avg (the mean nearest point of the contacts) and the
  /// sub-step where the contact was first found.
  QueryReport answer(GameCamera& camera) {
    QueryReport out;
    answerRay(camera, out);
    answerSweeps(camera, out);
    answerMotion(camera, out);
    answerProbes(camera, out);
    answerSphere(camera, out);
    return out;
  }
  /// The ray part of answer().
  void answerRay(GameCamera& camera, QueryReport& out);
  /// The line of sight's sweeps (desired, current, ahead, path): each with something to test
  /// is reported, hit or not.
  void answerSweeps(GameCamera& camera, QueryReport& out);
  /// The guard's motion sweep: its first contact and the normal there.
  void answerMotion(GameCamera& camera, QueryReport& out);
  /// The view probes: each probe's sweep, then the sight segments from where it stopped.
  void answerProbes(GameCamera& camera, QueryReport& out);
  /// The sphere part; a sphere of radius 0 is only remembered (for the next sub-steps).
  void answerSphere(GameCamera& camera, QueryReport& out);

  /// Forget the previous sphere position (after a cut or a teleport).
  void reset() { previousCenter_.reset(); }

  const QueryFilter& filter() const { return filter_; }

 private:
  /// The first contact of a valid sweep (nullopt: clear); the start's contact test is kept for
  /// the next sweeps from the same start and radius (most start at the player's focus).
  std::optional<float> sweepContact(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                                    float radius);

  const btCollisionWorld& world_;
  QueryFilter filter_;
  std::optional<Eigen::Vector3f> previousCenter_;
  Eigen::Vector3f testedStart_{NAN, NAN, NAN};  // of the last start contact test
  float testedRadius_ = NAN;
  bool startTouches_ = false;
  SphereContacts contacts_;  // reused storage
};

}  // namespace gamecam::bullet
