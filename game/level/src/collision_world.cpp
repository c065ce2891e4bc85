// CollisionWorld: Bullet BVH traversal for candidate triangles, exact double-precision tests
// (Moller-Trumbore ray/triangle, Ericson closest point) for the answers.
#include <algorithm>
#include <array>
#include <btBulletCollisionCommon.h>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include <gamecam/bullet/closest_point_on_triangle.h>
#include <gamecam/bullet/ray_triangle.h>
#include <gamecam/game/collision_world.h>

namespace gamecam::game {
namespace {

using Vec3d = Eigen::Vector3d;

Vec3d ToD(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Vec3d ToD(const Eigen::Vector3f& v) { return v.cast<double>(); }
btVector3 ToBt(const Vec3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}

using bullet::ClosestPointOnTriangle;
using bullet::IntersectRayTriangle;

constexpr double kEdgeSlack = bullet::kRayEdgeSlack;

/// Closest hit with t in (0, maxT].
class ClosestRayCallback : public btTriangleCallback {
 public:
  ClosestRayCallback(const Vec3d& o, const Vec3d& d, double maxT) : o_(o), d_(d), maxT_(maxT) {}
  void processTriangle(btVector3* tri, int, int) override {
    double t = 0, div = 0;
    if (IntersectRayTriangle(o_, d_, ToD(tri[0]), ToD(tri[1]), ToD(tri[2]), kEdgeSlack, &t, &div) &&
        t > 0 && t <= maxT_ && t < best) {
      best = t;
    }
  }
  double best = std::numeric_limits<double>::infinity();

 private:
  Vec3d o_, d_;
  double maxT_;
};

/// Signed crossings of a ray: +1 where it leaves a solid (dot(d, n) > 0), -1 where it enters.
class WindingRayCallback : public btTriangleCallback {
 public:
  WindingRayCallback(const Vec3d& o, const Vec3d& d) : o_(o), d_(d) {}
  void processTriangle(btVector3* tri, int, int) override {
    double t = 0, div = 0;
    // No slack: a ray through a shared edge would count it twice.
    if (IntersectRayTriangle(o_, d_, ToD(tri[0]), ToD(tri[1]), ToD(tri[2]), 0.0, &t, &div) &&
        t > 0 && t <= 1) {
      winding += div < 0 ? 1 : -1;
    }
  }
  int winding = 0;

 private:
  Vec3d o_, d_;
};

/// Mesh triangles copied into one Bullet shape.
struct Chunk {
  std::vector<float> vertices;  // xyz per vertex
  std::vector<int> indices;     // 3 per triangle
  // Chunk triangle i belongs to mesh segMesh[s] as triangle segMeshTriangle[s] + (i -
  // segStart[s]), with s the last segment whose segStart <= i.
  std::vector<std::uint32_t> segStart, segMesh, segMeshTriangle;
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::unique_ptr<btCollisionObject> object;
  btVector3 aabbMin, aabbMax;

  std::uint32_t triangles() const { return static_cast<std::uint32_t>(indices.size() / 3); }
  void meshOf(std::uint32_t triangle, std::uint32_t* mesh, std::uint32_t* meshTriangle) const {
    const auto it = std::upper_bound(segStart.begin(), segStart.end(), triangle);
    const std::size_t s = static_cast<std::size_t>(it - segStart.begin()) - 1;
    *mesh = segMesh[s];
    *meshTriangle = segMeshTriangle[s] + (triangle - segStart[s]);
  }
};

/// Nearest triangle distance within a radius, no contact list.
class NearestCallback : public btTriangleCallback {
 public:
  NearestCallback(const Vec3d& c, double r) : c_(c), best2(r * r) {}
  void processTriangle(btVector3* tri, int, int) override {
    const Vec3d q = ClosestPointOnTriangle(c_, ToD(tri[0]), ToD(tri[1]), ToD(tri[2]));
    const double d2 = (q - c_).squaredNorm();
    if (d2 <= best2) {
      best2 = d2;
      found = true;
    }
  }

 private:
  Vec3d c_;

 public:
  double best2;  ///< squared distance of the nearest triangle so far (r^2 until one is found)
  bool found = false;
};

class ContactCallback : public btTriangleCallback {
 public:
  ContactCallback(const Vec3d& c, double r, const Chunk& chunk, SphereContacts& out)
      : c_(c), r2_(r * r), chunk_(chunk), out_(out) {}
  void processTriangle(btVector3* tri, int, int triangleIndex) override {
    const Vec3d q = ClosestPointOnTriangle(c_, ToD(tri[0]), ToD(tri[1]), ToD(tri[2]));
    const double d2 = (q - c_).squaredNorm();
    if (!(d2 <= r2_)) return;
    TriangleContact contact;
    contact.point = q.cast<float>();
    contact.distance = static_cast<float>(std::sqrt(d2));
    chunk_.meshOf(static_cast<std::uint32_t>(triangleIndex), &contact.meshIndex,
                  &contact.triangleIndex);
    out_.triangles.push_back(contact);
  }

 private:
  Vec3d c_;
  double r2_;
  const Chunk& chunk_;
  SphereContacts& out_;
};

bool Overlaps(const btVector3& aMin, const btVector3& aMax, const btVector3& bMin,
              const btVector3& bMax) {
  return aMin.x() <= bMax.x() && aMax.x() >= bMin.x() && aMin.y() <= bMax.y() &&
         aMax.y() >= bMin.y() && aMin.z() <= bMax.z() && aMax.z() >= bMin.z();
}

}  // namespace

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<Chunk>> chunks;
  std::size_t triangleCount = 0;
  Eigen::Vector3f boundsMin{0, 0, 0}, boundsMax{0, 0, 0};
  std::optional<double> ground;  // the ground plane's height: the half-space y <= *ground
  std::unique_ptr<btStaticPlaneShape> groundShape;
  std::unique_ptr<btCollisionObject> groundObject;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};

  ~Impl() {
    for (auto& chunk : chunks) world.removeCollisionObject(chunk->object.get());
    if (groundObject) world.removeCollisionObject(groundObject.get());
  }

  /// Distance from c to the ground plane's surface; infinity without one.
  double groundDistance(const Vec3d& c) const {
    return ground ? std::abs(c.y() - *ground) : std::numeric_limits<double>::infinity();
  }

  template <typename Visit>
  void forOverlapping(const btVector3& lo, const btVector3& hi, Visit visit) const {
    for (const auto& chunk : chunks) {
      if (Overlaps(lo, hi, chunk->aabbMin, chunk->aabbMax)) visit(*chunk);
    }
  }

  /// Squared distance to the nearest triangle within r; false when there is none.
  bool nearestWithin(const Vec3d& c, double r, double* d2) const {
    NearestCallback callback(c, r);
    const btVector3 lo = ToBt(c - Vec3d::Constant(r)), hi = ToBt(c + Vec3d::Constant(r));
    forOverlapping(
        lo, hi, [&](const Chunk& chunk) { chunk.shape->processAllTriangles(&callback, lo, hi); });
    const double g = groundDistance(c);
    if (g * g <= callback.best2) {
      callback.best2 = g * g;
      callback.found = true;
    }
    *d2 = callback.best2;
    return callback.found;
  }

  double closestRay(const Vec3d& o, const Vec3d& d, double maxT) const {
    ClosestRayCallback callback(o, d, maxT);
    const Vec3d end = o + d * maxT;
    const btVector3 from = ToBt(o), to = ToBt(end);
    const btVector3 lo = ToBt(o.cwiseMin(end)), hi = ToBt(o.cwiseMax(end));
    forOverlapping(lo, hi,
                   [&](const Chunk& chunk) { chunk.shape->performRaycast(&callback, from, to); });
    if (ground && d.y() != 0) {
      const double t = (*ground - o.y()) / d.y();
      if (t > 0 && t <= maxT && t < callback.best) callback.best = t;
    }
    return callback.best;
  }
};

CollisionWorld::CollisionWorld(const render::SceneData& scene, std::optional<float> groundHeight)
    : impl_(std::make_unique<Impl>()) {
  const std::string where = scene.source.empty() ? std::string("scene") : scene.source;
  if (groundHeight && !std::isfinite(*groundHeight)) {
    throw LevelError(where + ": the ground plane's height is not finite; give a finite height");
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;

  auto chunk = std::make_unique<Chunk>();
  std::vector<int> remap;
  auto flush = [&]() {
    if (chunk->indices.empty()) return;
    btIndexedMesh part;
    part.m_numTriangles = static_cast<int>(chunk->triangles());
    part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(chunk->indices.data());
    part.m_triangleIndexStride = 3 * sizeof(int);
    part.m_numVertices = static_cast<int>(chunk->vertices.size() / 3);
    part.m_vertexBase = reinterpret_cast<const unsigned char*>(chunk->vertices.data());
    part.m_vertexStride = 3 * sizeof(float);
    part.m_indexType = PHY_INTEGER;
    part.m_vertexType = PHY_FLOAT;
    chunk->array = std::make_unique<btTriangleIndexVertexArray>();
    chunk->array->addIndexedMesh(part, PHY_INTEGER);
    chunk->shape = std::make_unique<btBvhTriangleMeshShape>(chunk->array.get(), true, true);
    chunk->object = std::make_unique<btCollisionObject>();
    chunk->object->setCollisionShape(chunk->shape.get());
    chunk->object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    btTransform identity;
    identity.setIdentity();
    chunk->object->setWorldTransform(identity);
    chunk->shape->getAabb(identity, chunk->aabbMin, chunk->aabbMax);
    impl_->world.addCollisionObject(chunk->object.get(), btBroadphaseProxy::StaticFilter,
                                    btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    impl_->chunks.push_back(std::move(chunk));
    chunk = std::make_unique<Chunk>();
  };

  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const render::MeshData& mesh = scene.meshes[m];
    const std::string label = where + ": mesh #" + std::to_string(m) + " '" + mesh.name + "'";
    if (mesh.indices.size() % 3 != 0) {
      throw LevelError(label + " has " + std::to_string(mesh.indices.size()) +
                       " indices, not a multiple of 3; give 3 indices per triangle");
    }
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      if (!mesh.positions[v].allFinite()) {
        throw LevelError(label + " vertex " + std::to_string(v) +
                         " is not finite; fix the level data");
      }
    }
    remap.assign(mesh.positions.size(), -1);
    const std::uint32_t triangles = static_cast<std::uint32_t>(mesh.indices.size() / 3);
    for (std::uint32_t t = 0; t < triangles; ++t) {
      if (chunk->triangles() >= kMaxTrianglesPerShape) {
        flush();
        std::fill(remap.begin(), remap.end(), -1);
      }
      if (chunk->segMesh.empty() || chunk->segMesh.back() != m) {
        chunk->segStart.push_back(chunk->triangles());
        chunk->segMesh.push_back(static_cast<std::uint32_t>(m));
        chunk->segMeshTriangle.push_back(t);
      }
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t index = mesh.indices[3 * t + k];
        if (index >= mesh.positions.size()) {
          throw LevelError(label + " triangle " + std::to_string(t) + " uses vertex " +
                           std::to_string(index) + ", out of range (" +
                           std::to_string(mesh.positions.size()) + " vertices); fix the indices");
        }
        if (remap[index] < 0) {
          remap[index] = static_cast<int>(chunk->vertices.size() / 3);
          const Eigen::Vector3f& p = mesh.positions[index];
          chunk->vertices.insert(chunk->vertices.end(), {p.x(), p.y(), p.z()});
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        chunk->indices.push_back(remap[index]);
      }
    }
    impl_->triangleCount += triangles;
  }
  flush();
  if (impl_->triangleCount > 0) {
    impl_->boundsMin = lo;
    impl_->boundsMax = hi;
  }
  if (groundHeight) {
    impl_->ground = *groundHeight;
    impl_->groundShape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), *groundHeight);
    impl_->groundObject = std::make_unique<btCollisionObject>();
    impl_->groundObject->setCollisionShape(impl_->groundShape.get());
    impl_->groundObject->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    impl_->groundObject->setWorldTransform(btTransform::getIdentity());
    impl_->world.addCollisionObject(impl_->groundObject.get(), btBroadphaseProxy::StaticFilter,
                                    btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }
}

CollisionWorld::~CollisionWorld() = default;

btCollisionWorld& CollisionWorld::bulletWorld() { return impl_->world; }
const btCollisionWorld& CollisionWorld::bulletWorld() const { return impl_->world; }

std::optional<float> CollisionWorld::rayCast(const Eigen::Vector3f& origin,
                                             const Eigen::Vector3f& unitDir, float maxT) const {
  if (!(maxT > 0) || !std::isfinite(maxT) || !origin.allFinite() || !unitDir.allFinite() ||
      unitDir.squaredNorm() == 0) {
    return std::nullopt;
  }
  const double t = impl_->closestRay(ToD(origin), ToD(unitDir), maxT);
  if (!std::isfinite(t)) return std::nullopt;
  return static_cast<float>(t);
}

SphereContacts CollisionWorld::sphereContacts(const Eigen::Vector3f& center, float radius) const {
  SphereContacts out;
  sphereContacts(center, radius, out);
  return out;
}

void CollisionWorld::sphereContacts(const Eigen::Vector3f& center, float radius,
                                    SphereContacts& out) const {
  out.triangles.clear();
  out.count = 0;
  out.avgPoint = center;
  out.minDistance = radius;
  if (!(radius > 0) || !std::isfinite(radius) || !center.allFinite()) return;
  const Vec3d c = ToD(center);
  const double r = radius;
  const btVector3 lo = ToBt(c - Vec3d::Constant(r)), hi = ToBt(c + Vec3d::Constant(r));
  impl_->forOverlapping(lo, hi, [&](const Chunk& chunk) {
    ContactCallback callback(c, r, chunk, out);
    chunk.shape->processAllTriangles(&callback, lo, hi);
  });
  const double g = impl_->groundDistance(c);
  if (g <= r) {
    TriangleContact contact;
    contact.point = Eigen::Vector3f(center.x(), static_cast<float>(*impl_->ground), center.z());
    contact.distance = static_cast<float>(g);
    contact.meshIndex = kGroundMesh;
    out.triangles.push_back(contact);
  }
  if (out.triangles.empty()) return;
  std::sort(out.triangles.begin(), out.triangles.end(),
            [](const TriangleContact& a, const TriangleContact& b) {
              return a.meshIndex != b.meshIndex ? a.meshIndex < b.meshIndex
                                                : a.triangleIndex < b.triangleIndex;
            });
  Vec3d sum = Vec3d::Zero();
  float nearest = radius;
  for (const TriangleContact& contact : out.triangles) {
    sum += contact.point.cast<double>();
    nearest = std::min(nearest, contact.distance);
  }
  out.count = static_cast<int>(out.triangles.size());
  out.avgPoint = (sum / out.count).cast<float>();
  out.minDistance = nearest;
}

SphereContactAlong CollisionWorld::firstContactAlong(const Eigen::Vector3f& from,
                                                     const Eigen::Vector3f& to,
                                                     float radius) const {
  SphereContactAlong result;
  if (!(radius > 0) || !std::isfinite(radius) || !from.allFinite() || !to.allFinite()) {
    return result;
  }
  constexpr int kMaxSubsteps = 4096;
  const Vec3d a = ToD(from), b = ToD(to);
  const double length = (b - a).norm();
  const int n = static_cast<int>(
      std::clamp(std::ceil(length / radius), 1.0, static_cast<double>(kMaxSubsteps)));
  result.substepCount = n;
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector3f p =
        k == n ? to : Eigen::Vector3f((a + (b - a) * (static_cast<double>(k) / n)).cast<float>());
    sphereContacts(p, radius, result.contacts);
    if (result.contacts.count > 0) {
      result.found = true;
      result.substepPosition = p;
      result.substepIndex = k;
      return result;
    }
  }
  result.substepPosition = to;
  return result;
}

bool CollisionWorld::segmentBlocked(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
  if (!a.allFinite() || !b.allFinite() || a == b) return false;
  const Vec3d o = ToD(a);
  return std::isfinite(impl_->closestRay(o, ToD(b) - o, 1.0));
}

bool CollisionWorld::isInside(const Eigen::Vector3f& point) const {
  if (!point.allFinite()) return false;
  if (impl_->ground && point.y() < *impl_->ground) return true;  // in the ground
  if (impl_->triangleCount == 0) return false;
  const float eps = 1e-4f;
  if ((point.array() < impl_->boundsMin.array() - eps).any() ||
      (point.array() > impl_->boundsMax.array() + eps).any()) {
    return false;
  }
  // Three fixed, "generic" directions (no axis alignment, no common plane with the level's
  // axis-aligned edges), so a ray through an edge or vertex is practically impossible.
  static const std::array<Vec3d, 3> kDirections = {Vec3d(0.3141, 0.8923, 0.3244).normalized(),
                                                   Vec3d(-0.7071, -0.1732, 0.6853).normalized(),
                                                   Vec3d(0.4142, -0.6180, -0.6667).normalized()};
  const Vec3d o = ToD(point);
  const double length = 2.0 * (impl_->boundsMax - impl_->boundsMin).cast<double>().norm() + 1.0;
  int insideVotes = 0;
  for (const Vec3d& direction : kDirections) {
    const Vec3d d = direction * length;
    WindingRayCallback callback(o, d);
    const Vec3d end = o + d;
    const btVector3 lo = ToBt(o.cwiseMin(end)), hi = ToBt(o.cwiseMax(end));
    impl_->forOverlapping(lo, hi, [&](const Chunk& chunk) {
      chunk.shape->performRaycast(&callback, ToBt(o), ToBt(end));
    });
    if (callback.winding > 0) ++insideVotes;
  }
  return insideVotes >= 2;
}

float CollisionWorld::distanceToSurface(const Eigen::Vector3f& point) const {
  if (!point.allFinite()) return std::numeric_limits<float>::infinity();
  const Vec3d p = ToD(point);
  const double ground = impl_->groundDistance(p);
  if (impl_->triangleCount == 0) return static_cast<float>(ground);
  // Every triangle lies within the distance to the farthest bounds corner; nothing farther than
  // the ground counts (nearestWithin finds the ground within that).
  const Vec3d lo = impl_->boundsMin.cast<double>(), hi = impl_->boundsMax.cast<double>();
  const Vec3d far = (p - lo).cwiseAbs().cwiseMax((p - hi).cwiseAbs());
  const double limit = std::min(far.norm() + 1e-3, ground);
  double r = 0.25;
  for (;;) {
    r = std::min(r, limit);
    double d2 = 0;
    if (impl_->nearestWithin(p, r, &d2)) return static_cast<float>(std::sqrt(d2));
    if (r >= limit) return std::numeric_limits<float>::infinity();
    r *= 4;
  }
}

float CollisionWorld::penetrationDepth(const Eigen::Vector3f& center, float radius) const {
  if (!(radius > 0) || !std::isfinite(radius) || !center.allFinite()) return 0.0f;
  if (isInside(center)) return radius + distanceToSurface(center);
  double d2 = 0;
  if (!impl_->nearestWithin(ToD(center), radius, &d2)) return 0.0f;
  const double d = std::sqrt(d2);
  return d < radius ? static_cast<float>(radius - d) : 0.0f;
}

std::size_t CollisionWorld::triangleCount() const { return impl_->triangleCount; }
std::optional<float> CollisionWorld::groundHeight() const {
  if (!impl_->ground) return std::nullopt;
  return static_cast<float>(*impl_->ground);
}
Eigen::Vector3f CollisionWorld::boundsMin() const { return impl_->boundsMin; }
Eigen::Vector3f CollisionWorld::boundsMax() const { return impl_->boundsMax; }

}  // namespace gamecam::game
