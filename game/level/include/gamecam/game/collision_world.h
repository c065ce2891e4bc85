// CollisionWorld: a level's triangles in a Bullet btCollisionWorld (btBvhTriangleMeshShape)
// with the deterministic queries the ground truth needs (the camera's own queries go through
// gamecam::bullet on bulletWorld()).
//
// Implemented queries (metres, world space, all deterministic: the same world and inputs give
// bit-identical results, in any order of calls):
//   [x] rayCast            closest hit t in (0, maxT]                      (eqs. 4.1-4.8)
//   [x] sphereContacts     every triangle within r, its nearest point, C_avg (eq. 4.11)
//   [x] firstContactAlong  sub-stepped sphere sweep, first contacting position (P_sub, A.3.2)
//   [x] segmentBlocked     occlusion ground truth
//   [x] penetrationDepth   how far a sphere reaches into the level's solids
//   [x] isInside           point inside a closed solid (signed crossings along three rays)
// Every query also sees the optional ground plane (a solid half-space under the level).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <gamecam/game/level_error.h>
#include <gamecam/render/scene_data.h>

class btCollisionWorld;

namespace gamecam::game {

/// One triangle touching a query sphere.
struct TriangleContact {
  Eigen::Vector3f point{0, 0, 0};   ///< nearest point of the triangle to the sphere centre, m
  float distance = 0;               ///< |point - centre|, m, <= the sphere radius
  std::uint32_t meshIndex = 0;      ///< into SceneData::meshes; kGroundMesh for the ground plane
  std::uint32_t triangleIndex = 0;  ///< triangle of that mesh (indices[3 * triangleIndex ...])
};

/// TriangleContact::meshIndex of the ground plane's contact (its triangleIndex is 0).
inline constexpr std::uint32_t kGroundMesh = 0xffffffffu;

/// Every triangle within a sphere: the thesis's collision report (fig. 4.4, eq. 4.11).
struct SphereContacts {
  /// The contacting triangles, sorted by (meshIndex, triangleIndex).
  std::vector<TriangleContact> triangles;
  /// C_avg = mean of the nearest points (eq. 4.11); the centre itself when count == 0. m.
  Eigen::Vector3f avgPoint{0, 0, 0};
  int count = 0;          ///< triangles.size()
  float minDistance = 0;  ///< smallest TriangleContact::distance; the radius when count == 0
  explicit operator bool() const { return count > 0; }
};

/// Result of sweeping a sphere in sub-steps (see CollisionWorld::firstContactAlong).
struct SphereContactAlong {
  bool found = false;                        ///< some sub-step had contacts
  Eigen::Vector3f substepPosition{0, 0, 0};  ///< P_sub: first sub-step centre with contacts, m
  SphereContacts contacts;                   ///< the contacts there; contacts.avgPoint = C_avg
  int substepIndex = 0;                      ///< which sub-step, 1..substepCount (0: none)
  int substepCount = 0;                      ///< sub-steps tested in all
  explicit operator bool() const { return found; }
};

/// A static level for queries and for Bullet-based movers (the player's capsule sweeps
/// against bulletWorld(); the player is never added to it).
///
/// Built from render::SceneData: the triangles of all meshes are copied into chunks of at most
/// kMaxTrianglesPerShape, each one btBvhTriangleMeshShape (quantised BVH) in one static
/// btCollisionObject with identity transform. Building costs about 1 s per million triangles.
///
/// With a ground height the world also holds the ground plane: the solid half-space
/// y <= groundHeight (m), unbounded sideways, as one static btStaticPlaneShape in
/// bulletWorld() (what the player and the camera's queries meet) and, exactly, in every query
/// here: rays hit its surface from either side, a sphere's contact is the point below its
/// centre (meshIndex kGroundMesh), every point below it is inside a solid.
class CollisionWorld {
 public:
  /// Triangles per btBvhTriangleMeshShape (Bullet's quantised BVH allows 2^21 per part).
  static constexpr std::uint32_t kMaxTrianglesPerShape = 1u << 20;

  /// Throws LevelError when a mesh has an index out of range or a non-finite vertex, or the
  /// ground height is not finite.
  explicit CollisionWorld(const render::SceneData& scene,
                          std::optional<float> groundHeight = std::nullopt);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// The Bullet world holding the level (static objects, group StaticFilter). Use it for
  /// convexSweepTest / contactTest; do not add or remove the level's objects.
  btCollisionWorld& bulletWorld();
  const btCollisionWorld& bulletWorld() const;

  /// Closest hit of the ray origin + t * unitDir with any triangle (both sides), t in
  /// (0, maxT]; nullopt when nothing is hit, maxT <= 0 (the camera's "nothing to test") or an
  /// input is not finite. t is in units of |unitDir| (metres when it is unit length).
  std::optional<float> rayCast(const Eigen::Vector3f& origin, const Eigen::Vector3f& unitDir,
                               float maxT) const;

  /// Every triangle whose nearest point is within `radius` of `center` (distance <= radius),
  /// with that point; avgPoint is their mean (C_avg). radius <= 0 or non-finite: no contacts.
  SphereContacts sphereContacts(const Eigen::Vector3f& center, float radius) const;
  /// The same, into `out` (its storage is reused: no allocation once it is large enough).
  void sphereContacts(const Eigen::Vector3f& center, float radius, SphereContacts& out) const;

  /// Tests the sphere at from + k/n * (to - from), k = 1..n, n = ceil(|to - from| / radius)
  /// (so each step is at most `radius`, at least one step; `from` itself is not tested, it was
  /// the previous frame's position) and returns the first position with contacts. A fast
  /// move through a wall thinner than the move is caught at the wall. n is capped at 4096.
  SphereContactAlong firstContactAlong(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                                       float radius) const;

  /// Ground truth occlusion: does the open segment a-b hit any triangle? (a == b: false.)
  bool segmentBlocked(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const;

  /// Ground truth penetration, m, >= 0: with d the distance from `center` to the nearest
  /// triangle, radius - d when the centre is outside every solid and d < radius; radius + d
  /// when the centre is inside a closed solid (isInside); 0 when the sphere is free.
  float penetrationDepth(const Eigen::Vector3f& center, float radius) const;

  /// Whether `point` lies inside a closed solid: along each of three fixed, generic
  /// directions, the crossings of the ray with triangles are summed with the sign of
  /// dot(direction, face normal) (+1 leaving a solid, -1 entering one; the face normal follows
  /// the counter-clockwise winding, outward for the generated levels). The sum is the number of
  /// solids containing the point along that ray, so overlapping and touching closed primitives
  /// are handled; the point is inside when at least two of the three rays give a sum > 0.
  /// Meant for closed, outward-wound solids; for open meshes it means "behind a back face".
  bool isInside(const Eigen::Vector3f& point) const;

  /// Distance from `point` to the nearest triangle, m (searches outwards; infinity for an
  /// empty world).
  float distanceToSurface(const Eigen::Vector3f& point) const;

  std::size_t triangleCount() const;  ///< triangles in the world (the ground plane not counted)
  Eigen::Vector3f boundsMin() const;  ///< m, of all triangles (the ground plane not counted)
  Eigen::Vector3f boundsMax() const;  ///< m
  /// m, world y of the ground plane's surface; nullopt: the world has none.
  std::optional<float> groundHeight() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gamecam::game
