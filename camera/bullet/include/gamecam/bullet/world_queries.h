// World queries: the geometric tests a GameCamera's queries need (closest ray hit, the
// triangles and shapes touching a sphere, sub-stepped and swept spheres, blocked segments),
// answered from any btCollisionWorld, with a collision filter group and mask.
//
// Metres, world space. Candidates come from the world's broadphase (as for Bullet's own
// rayTest: after moving objects, update their AABBs, e.g. world.updateAabbs(); stepSimulation
// does). Concave shapes (btBvhTriangleMeshShape, btScaledBvhTriangleMeshShape, height fields,
// btStaticPlaneShape, ...) are tested triangle by triangle in double precision (sphere sweeps
// too: SweepSphereTriangle); convex and compound shapes by Bullet's own algorithms
// (rayTestSingle, contactPairTest, objectQuerySingle). Every answer is deterministic: the same
// world and inputs give bit-identical results in any order of calls.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

class btCollisionWorld;

namespace gamecam::bullet {

/// Which objects a query sees, Bullet's rule: an object with group g and mask m is tested when
/// (g & mask) != 0 and (group & m) != 0. The defaults (Bullet's DefaultFilter and AllFilter)
/// see every object added with Bullet's defaults, static ones included.
struct QueryFilter {
  int group = 1;  ///< btBroadphaseProxy::DefaultFilter
  int mask = -1;  ///< btBroadphaseProxy::AllFilter
};

/// One triangle (of a concave shape) or one convex shape's contact point touching a sphere.
struct Contact {
  Eigen::Vector3f point{0, 0, 0};  ///< nearest point of the triangle / shape surface, m
  float distance = 0;              ///< |point - centre|, m, <= the sphere radius
  int object = 0;                  ///< the object's index in the world's object array
  int part = -1;                   ///< mesh part of a concave shape (-1: a convex shape)
  int index = -1;                  ///< triangle of that part (-1: a convex shape)
  /// The centre lies behind the triangle's face (its winding seen clockwise: inside a closed
  /// mesh); false for a convex shape, a static plane, a height field (their winding tells
  /// nothing).
  bool behind = false;
};

/// Everything within a sphere: the thesis's collision report (fig. 4.4, eq. 4.11).
struct SphereContacts {
  std::vector<Contact> contacts;  ///< sorted by (object, part, index), found order within
  /// C_avg = mean of the contacts' points (eq. 4.11); the centre itself when count == 0. m.
  Eigen::Vector3f avgPoint{0, 0, 0};
  int count = 0;          ///< contacts.size()
  float minDistance = 0;  ///< smallest Contact::distance; the radius when count == 0
  explicit operator bool() const { return count > 0; }
};

/// The first sub-step of a moving sphere with contacts (see firstContactAlong).
struct SphereContactAlong {
  bool found = false;                        ///< some sub-step had contacts
  Eigen::Vector3f substepPosition{0, 0, 0};  ///< P_sub: first sub-step centre with contacts, m
  SphereContacts contacts;                   ///< the contacts there; contacts.avgPoint = C_avg
  int substepIndex = 0;                      ///< which sub-step, 1..substepCount (0: none)
  int substepCount = 0;                      ///< sub-steps tested in all
  explicit operator bool() const { return found; }
};

/// The first contact of a sphere swept from `from` to `to`: the distance its centre travelled
/// (m) and the unit surface normal there, facing the sphere (zero when it cannot be told).
struct SweepHit {
  float distance = 0.0f;
  Eigen::Vector3f normal{0, 0, 0};
};

/// Closest hit of origin + t * unitDir, t in (0, maxT] (triangles from either side; t in units
/// of |unitDir|); nullopt when nothing is hit, maxT <= 0 (the camera's "nothing to test") or
/// an input is not finite.
std::optional<float> rayCast(const btCollisionWorld& world, const Eigen::Vector3f& origin,
                             const Eigen::Vector3f& unitDir, float maxT,
                             const QueryFilter& filter = {});

/// Whether the open segment a-b hits anything (a == b or not finite: false).
bool segmentBlocked(const btCollisionWorld& world, const Eigen::Vector3f& a,
                    const Eigen::Vector3f& b, const QueryFilter& filter = {});

/// Every triangle whose nearest point is within `radius` of `center` (distance <= radius), and
/// every convex shape the sphere overlaps (its surface point nearest the centre), into `out`
/// (its storage is reused). radius <= 0 or not finite: no contacts.
void sphereContacts(const btCollisionWorld& world, const Eigen::Vector3f& center, float radius,
                    SphereContacts& out, const QueryFilter& filter = {});
SphereContacts sphereContacts(const btCollisionWorld& world, const Eigen::Vector3f& center,
                              float radius, const QueryFilter& filter = {});

/// Tests the sphere at from + k/n * (to - from), k = 1..n, n = ceil(|to - from| / radius)
/// (each step at most `radius`, at least one; `from` itself is not tested: it was the previous
/// frame's position) and returns the first position with contacts. n is capped at 4096.
SphereContactAlong firstContactAlong(const btCollisionWorld& world, const Eigen::Vector3f& from,
                                     const Eigen::Vector3f& to, float radius,
                                     const QueryFilter& filter = {});

/// The distance from `from` to the centre of a sphere of `radius` moving to `to` when it first
/// touches something (concave shapes exactly, convex ones by Bullet's sweep), m, in
/// [0, |to - from|]; nullopt when it touches nothing, when from == to, radius <= 0 or an input
/// is not finite. A sphere already touching something at `from` gives 0.
std::optional<float> sphereSweep(const btCollisionWorld& world, const Eigen::Vector3f& from,
                                 const Eigen::Vector3f& to, float radius,
                                 const QueryFilter& filter = {});

/// sphereSweep() with the contact's normal, for a body that keeps out of closed meshes (the
/// camera's motion sweep); a triangle mesh's triangles count from the front only
/// (counter-clockwise seen from outside; a mirroring scale or placement turns that round). A sphere
/// touching at `from` gives distance 0 and, of the touching triangles whose face the centre lies
/// in front of, the sum of the directions from each one's nearest point to `from` weighted by the
/// depth (radius - distance), normalized (none deeper than touching: the direction from their
/// mean point to `from`); touching only triangles it lies
/// behind (its centre inside a closed mesh), the direction from `from` to the nearest of them: out
/// through it. Along the way a triangle met from behind does not count, so a centre inside a closed
/// mesh is not held in there by its far side.
std::optional<SweepHit> sphereSweepHit(const btCollisionWorld& world, const Eigen::Vector3f& from,
                                       const Eigen::Vector3f& to, float radius,
                                       const QueryFilter& filter = {});

/// The sweep from a start known to touch nothing (sphereContacts gave none): the sweep
/// alone. For callers that test many sweeps from one start (CameraQueries does).
std::optional<float> sphereSweepFromClearStart(const btCollisionWorld& world,
                                               const Eigen::Vector3f& from,
                                               const Eigen::Vector3f& to, float radius,
                                               const QueryFilter& filter = {});

/// Whether from, to and radius make a sweep to test: finite, radius > 0, from != to.
bool validSweep(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float radius);

}  // namespace gamecam::bullet
