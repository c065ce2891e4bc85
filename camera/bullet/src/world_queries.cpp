// World queries: broadphase candidates, exact double-precision triangle tests for concave
// shapes (rays, sphere contacts, sphere sweeps), Bullet's own algorithms for convex and
// compound ones.
#include <algorithm>
#include <btBulletCollisionCommon.h>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <gamecam/bullet/closest_point_on_triangle.h>
#include <gamecam/bullet/ray_triangle.h>
#include <gamecam/bullet/sphere_triangle_sweep.h>
#include <gamecam/bullet/world_queries.h>

namespace gamecam::bullet {
namespace {

using Vec3d = Eigen::Vector3d;

Vec3d ToD(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Vec3d ToD(const Eigen::Vector3f& v) { return v.cast<double>(); }
btVector3 ToBt(const Vec3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}

/// An object's placement in double precision; the identity (most static levels) is skipped so
/// its answers are exactly those of the untransformed triangles.
class Placement {
 public:
  explicit Placement(const btTransform& t)
      : identity_(t.getBasis() == btMatrix3x3::getIdentity() &&
                  t.getOrigin() == btVector3(0, 0, 0)) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) basis_(r, c) = t.getBasis()[r][c];
    }
    origin_ = ToD(t.getOrigin());
  }
  Vec3d toWorld(const btVector3& local) const {
    return identity_ ? ToD(local) : Vec3d(basis_ * ToD(local) + origin_);
  }
  Vec3d toLocal(const Vec3d& world) const {
    return identity_ ? world : Vec3d(basis_.transpose() * (world - origin_));
  }

 private:
  bool identity_;
  Eigen::Matrix3d basis_;
  Vec3d origin_;
};

/// Which way a concave object's triangle faces the outside: +1 counter-clockwise seen from
/// outside (a triangle mesh, as modelled), -1 mirrored by its scaling or placement, 0 when the
/// winding tells nothing (a static plane's or a height field's own triangles).
int Winding(const btCollisionObject& object) {
  const btCollisionShape* shape = object.getCollisionShape();
  const int type = shape->getShapeType();
  if (type != TRIANGLE_MESH_SHAPE_PROXYTYPE && type != SCALED_TRIANGLE_MESH_SHAPE_PROXYTYPE) {
    return 0;
  }
  const btVector3& k = shape->getLocalScaling();
  const double mirror = double(k.x()) * double(k.y()) * double(k.z()) *
                        double(object.getWorldTransform().getBasis().determinant());
  return mirror < 0.0 ? -1 : 1;
}

bool Passes(const btBroadphaseProxy& proxy, const QueryFilter& filter) {
  return (proxy.m_collisionFilterGroup & filter.mask) != 0 &&
         (filter.group & proxy.m_collisionFilterMask) != 0;
}

/// Calls visit(object) for every object whose broadphase box overlaps [lo, hi] and which the
/// filter lets through.
template <typename Visit>
void ForCandidates(const btCollisionWorld& world, const btVector3& lo, const btVector3& hi,
                   const QueryFilter& filter, Visit visit) {
  struct Callback : btBroadphaseAabbCallback {
    Callback(const QueryFilter& f, Visit& v) : filter(f), visit(v) {}
    bool process(const btBroadphaseProxy* proxy) override {
      if (Passes(*proxy, filter)) {
        visit(*static_cast<const btCollisionObject*>(proxy->m_clientObject));
      }
      return true;
    }
    const QueryFilter& filter;
    Visit& visit;
  } callback(filter, visit);
  // aabbTest only reads the broadphase; Bullet does not declare it const.
  const_cast<btBroadphaseInterface*>(world.getBroadphase())->aabbTest(lo, hi, callback);
}

/// Closest ray hit of o + t d, t in (0, maxT], over triangles given in an object's frame.
class TriangleRayCallback : public btTriangleCallback {
 public:
  TriangleRayCallback(const Vec3d& o, const Vec3d& d, double maxT, const Placement& placement,
                      double best)
      : o_(o), d_(d), maxT_(maxT), placement_(placement), best(best) {}
  void processTriangle(btVector3* tri, int, int) override {
    double t = 0, div = 0;
    if (IntersectRayTriangle(o_, d_, placement_.toWorld(tri[0]), placement_.toWorld(tri[1]),
                             placement_.toWorld(tri[2]), kRayEdgeSlack, &t, &div) &&
        t > 0 && t <= maxT_ && t < best) {
      best = t;
    }
  }

 private:
  Vec3d o_, d_;
  double maxT_;
  const Placement& placement_;

 public:
  double best;
};

/// The closest hit (t in units of |d|) with `object`, below `best`; `best` when none.
double ClosestRayHit(const btCollisionObject& object, const Vec3d& o, const Vec3d& d, double maxT,
                     double best) {
  const btCollisionShape* shape = object.getCollisionShape();
  const Vec3d end = o + d * maxT;
  if (shape->isConcave()) {
    const Placement placement(object.getWorldTransform());
    TriangleRayCallback callback(o, d, maxT, placement, best);
    const Vec3d from = placement.toLocal(o), to = placement.toLocal(end);
    if (shape->getShapeType() == TRIANGLE_MESH_SHAPE_PROXYTYPE) {
      // performRaycast only walks the tree; Bullet does not declare it const.
      const_cast<btBvhTriangleMeshShape*>(static_cast<const btBvhTriangleMeshShape*>(shape))
          ->performRaycast(&callback, ToBt(from), ToBt(to));
    } else {
      static_cast<const btConcaveShape*>(shape)->processAllTriangles(
          &callback, ToBt(from.cwiseMin(to)), ToBt(from.cwiseMax(to)));
    }
    return callback.best;
  }
  btTransform from = btTransform::getIdentity(), to = btTransform::getIdentity();
  from.setOrigin(ToBt(o));
  to.setOrigin(ToBt(end));
  btCollisionWorld::ClosestRayResultCallback callback(from.getOrigin(), to.getOrigin());
  btCollisionWorld::rayTestSingle(from, to, const_cast<btCollisionObject*>(&object), shape,
                                  object.getWorldTransform(), callback);
  if (!callback.hasHit()) return best;
  const double t = static_cast<double>(callback.m_closestHitFraction) * maxT;
  return t > 0 && t <= maxT && t < best ? t : best;
}

double ClosestRay(const btCollisionWorld& world, const Vec3d& o, const Vec3d& d, double maxT,
                  const QueryFilter& filter) {
  double best = std::numeric_limits<double>::infinity();
  const Vec3d end = o + d * maxT;
  ForCandidates(
      world, ToBt(o.cwiseMin(end)), ToBt(o.cwiseMax(end)), filter,
      [&](const btCollisionObject& object) { best = ClosestRayHit(object, o, d, maxT, best); });
  return best;
}

/// The triangles of one concave object within r of c.
class TriangleContactCallback : public btTriangleCallback {
 public:
  TriangleContactCallback(const Vec3d& c, double r, const Placement& placement, int object,
                          int winding, std::vector<Contact>& out)
      : c_(c), r2_(r * r), placement_(placement), object_(object), winding_(winding), out_(out) {}
  void processTriangle(btVector3* tri, int part, int index) override {
    const Vec3d a = placement_.toWorld(tri[0]), b = placement_.toWorld(tri[1]),
                c = placement_.toWorld(tri[2]);
    const Vec3d q = ClosestPointOnTriangle(c_, a, b, c);
    const double d2 = (q - c_).squaredNorm();
    if (!(d2 <= r2_)) return;
    Contact contact;
    contact.behind = winding_ != 0 && winding_ * (c_ - a).dot((b - a).cross(c - a)) < 0.0;
    contact.point = q.cast<float>();
    contact.distance = static_cast<float>(std::sqrt(d2));
    contact.object = object_;
    contact.part = part;
    contact.index = index;
    out_.push_back(contact);
  }

 private:
  Vec3d c_;
  double r2_;
  const Placement& placement_;
  int object_;
  int winding_;
  std::vector<Contact>& out_;
};

/// The contact points Bullet finds between the query sphere and a convex or compound object.
struct ShapeContactCallback : btCollisionWorld::ContactResultCallback {
  ShapeContactCallback(const btCollisionObject& sphere, const Vec3d& c, double r, int object,
                       std::vector<Contact>& out)
      : sphere_(sphere), c_(c), r_(r), object_(object), out_(out) {}
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper* first, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    // The point on the other object: B's when the sphere is the first object, else A's.
    const btVector3& p = first->getCollisionObject() == &sphere_ ? point.m_positionWorldOnB
                                                                 : point.m_positionWorldOnA;
    const Vec3d q = ToD(p);
    const double distance = std::min((q - c_).norm(), r_);
    Contact contact;
    contact.point = q.cast<float>();
    contact.distance = static_cast<float>(distance);
    contact.object = object_;
    out_.push_back(contact);
    return 0;
  }

 private:
  const btCollisionObject& sphere_;
  Vec3d c_;
  double r_;
  int object_;
  std::vector<Contact>& out_;
};

void ObjectContacts(const btCollisionWorld& world, const btCollisionObject& object, const Vec3d& c,
                    double r, float radius, std::vector<Contact>& out) {
  const btCollisionShape* shape = object.getCollisionShape();
  const int index = object.getWorldArrayIndex();
  if (shape->isConcave()) {
    const Placement placement(object.getWorldTransform());
    const Vec3d local = placement.toLocal(c);
    TriangleContactCallback callback(c, r, placement, index, Winding(object), out);
    static_cast<const btConcaveShape*>(shape)->processAllTriangles(
        &callback, ToBt(local - Vec3d::Constant(r)), ToBt(local + Vec3d::Constant(r)));
    return;
  }
  btSphereShape sphereShape(radius);
  btCollisionObject sphere;
  sphere.setCollisionShape(&sphereShape);
  btTransform at = btTransform::getIdentity();
  at.setOrigin(ToBt(c));
  sphere.setWorldTransform(at);
  ShapeContactCallback callback(sphere, c, r, index, out);
  // contactPairTest only reads the world (its dispatcher makes a temporary algorithm).
  const_cast<btCollisionWorld&>(world).contactPairTest(
      &sphere, const_cast<btCollisionObject*>(&object), callback);
}

/// The first touch of a sphere swept along from + t * motion with the objects tested so far.
struct SweepTouch {
  double t = std::numeric_limits<double>::infinity();  ///< of the motion, in [0, 1]
  Vec3d normal = Vec3d::Zero();                        ///< at the touch, facing the sphere
};

/// The triangles of one concave object, each swept exactly (SweepSphereTriangle).
class TriangleSweepCallback : public btTriangleCallback {
 public:
  TriangleSweepCallback(const Vec3d& from, const Vec3d& motion, double r,
                        const Placement& placement, int frontOnly, SweepTouch& best)
      : from_(from),
        motion_(motion),
        r_(r),
        placement_(placement),
        frontOnly_(frontOnly),
        best_(best) {}
  void processTriangle(btVector3* tri, int, int) override {
    const Vec3d a = placement_.toWorld(tri[0]), b = placement_.toWorld(tri[1]),
                c = placement_.toWorld(tri[2]);
    if (frontOnly_ * (from_ - a).dot((b - a).cross(c - a)) < 0.0) return;  // from behind
    const std::optional<TriangleTouch> touch = SweepSphereTriangle(from_, motion_, r_, a, b, c);
    if (!touch || !(touch->t < best_.t)) return;
    best_.t = touch->t;
    const Vec3d away = from_ + motion_ * touch->t - touch->point;
    best_.normal = away.norm() > 1e-9 ? Vec3d(away.normalized()) : Vec3d::Zero();
  }

 private:
  Vec3d from_, motion_;
  double r_;
  const Placement& placement_;
  int frontOnly_;  // the winding (Winding()) of triangles met from the front only; 0: all
  SweepTouch& best_;
};

/// Sweeps the sphere against one object: concave shapes triangle by triangle (the triangles
/// near the swept box), convex and compound ones by Bullet's objectQuerySingle.
void SweepObject(const btCollisionObject& object, const Vec3d& from, const Vec3d& motion,
                 float radius, bool frontOnly, SweepTouch& best) {
  const btCollisionShape* shape = object.getCollisionShape();
  const double r = radius;
  if (shape->isConcave()) {
    const Placement placement(object.getWorldTransform());
    TriangleSweepCallback callback(from, motion, r, placement, frontOnly ? Winding(object) : 0,
                                   best);
    const Vec3d a = placement.toLocal(from), b = placement.toLocal(from + motion);
    if (shape->getShapeType() == TRIANGLE_MESH_SHAPE_PROXYTYPE) {
      // performConvexcast only walks the tree; Bullet does not declare it const.
      const btVector3 half(static_cast<btScalar>(r), static_cast<btScalar>(r),
                           static_cast<btScalar>(r));
      const_cast<btBvhTriangleMeshShape*>(static_cast<const btBvhTriangleMeshShape*>(shape))
          ->performConvexcast(&callback, ToBt(a), ToBt(b), -half, half);
    } else {
      static_cast<const btConcaveShape*>(shape)->processAllTriangles(
          &callback, ToBt(a.cwiseMin(b) - Vec3d::Constant(r)),
          ToBt(a.cwiseMax(b) + Vec3d::Constant(r)));
    }
    return;
  }
  btTransform start = btTransform::getIdentity(), end = btTransform::getIdentity();
  start.setOrigin(ToBt(from));
  end.setOrigin(ToBt(from + motion));
  btSphereShape sphere(radius);
  btCollisionWorld::ClosestConvexResultCallback callback(start.getOrigin(), end.getOrigin());
  btCollisionWorld::objectQuerySingle(&sphere, start, end, const_cast<btCollisionObject*>(&object),
                                      shape, object.getWorldTransform(), callback, 0);
  if (!callback.hasHit()) return;
  const double t = std::clamp(static_cast<double>(callback.m_closestHitFraction), 0.0, 1.0);
  if (!(t < best.t)) return;
  best.t = t;
  Vec3d normal = ToD(callback.m_hitNormalWorld);
  if (motion.dot(normal) > 0.0) normal = -normal;  // facing the sphere
  best.normal = normal.norm() > 1e-9 ? Vec3d(normal.normalized()) : Vec3d::Zero();
}

/// The first touch of the sphere swept from `from` to `to` with anything the filter sees.
SweepTouch SweepWorld(const btCollisionWorld& world, const Eigen::Vector3f& from,
                      const Eigen::Vector3f& to, float radius, const QueryFilter& filter,
                      bool frontOnly = false) {
  const Vec3d a = ToD(from), b = ToD(to), grow = Vec3d::Constant(radius);
  SweepTouch best;
  ForCandidates(world, ToBt(a.cwiseMin(b) - grow), ToBt(a.cwiseMax(b) + grow), filter,
                [&](const btCollisionObject& object) {
                  SweepObject(object, a, b - a, radius, frontOnly, best);
                });
  return best;
}

float TouchDistance(const SweepTouch& touch, const Eigen::Vector3f& from,
                    const Eigen::Vector3f& to) {
  return static_cast<float>(touch.t) * (to - from).norm();
}

bool TouchesAt(const btCollisionWorld& world, const Eigen::Vector3f& center, float radius,
               const QueryFilter& filter, SphereContacts& scratch) {
  sphereContacts(world, center, radius, scratch, filter);
  return scratch.count > 0;
}

}  // namespace

bool validSweep(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float radius) {
  return from.allFinite() && to.allFinite() && std::isfinite(radius) && radius > 0.0f &&
         (to - from).norm() > 0.0f;
}

std::optional<float> rayCast(const btCollisionWorld& world, const Eigen::Vector3f& origin,
                             const Eigen::Vector3f& unitDir, float maxT,
                             const QueryFilter& filter) {
  if (!(maxT > 0) || !std::isfinite(maxT) || !origin.allFinite() || !unitDir.allFinite() ||
      unitDir.squaredNorm() == 0) {
    return std::nullopt;
  }
  const double t = ClosestRay(world, ToD(origin), ToD(unitDir), maxT, filter);
  if (!std::isfinite(t)) return std::nullopt;
  return static_cast<float>(t);
}

bool segmentBlocked(const btCollisionWorld& world, const Eigen::Vector3f& a,
                    const Eigen::Vector3f& b, const QueryFilter& filter) {
  if (!a.allFinite() || !b.allFinite() || a == b) return false;
  const Vec3d o = ToD(a);
  return std::isfinite(ClosestRay(world, o, ToD(b) - o, 1.0, filter));
}

void sphereContacts(const btCollisionWorld& world, const Eigen::Vector3f& center, float radius,
                    SphereContacts& out, const QueryFilter& filter) {
  out.contacts.clear();
  out.count = 0;
  out.avgPoint = center;
  out.minDistance = radius;
  if (!(radius > 0) || !std::isfinite(radius) || !center.allFinite()) return;
  const Vec3d c = ToD(center);
  const double r = radius;
  ForCandidates(world, ToBt(c - Vec3d::Constant(r)), ToBt(c + Vec3d::Constant(r)), filter,
                [&](const btCollisionObject& object) {
                  ObjectContacts(world, object, c, r, radius, out.contacts);
                });
  if (out.contacts.empty()) return;
  std::stable_sort(out.contacts.begin(), out.contacts.end(),
                   [](const Contact& a, const Contact& b) {
                     if (a.object != b.object) return a.object < b.object;
                     return a.part != b.part ? a.part < b.part : a.index < b.index;
                   });
  Vec3d sum = Vec3d::Zero();
  float nearest = radius;
  for (const Contact& contact : out.contacts) {
    sum += contact.point.cast<double>();
    nearest = std::min(nearest, contact.distance);
  }
  out.count = static_cast<int>(out.contacts.size());
  out.avgPoint = (sum / out.count).cast<float>();
  out.minDistance = nearest;
}

SphereContacts sphereContacts(const btCollisionWorld& world, const Eigen::Vector3f& center,
                              float radius, const QueryFilter& filter) {
  SphereContacts out;
  sphereContacts(world, center, radius, out, filter);
  return out;
}

SphereContactAlong firstContactAlong(const btCollisionWorld& world, const Eigen::Vector3f& from,
                                     const Eigen::Vector3f& to, float radius,
                                     const QueryFilter& filter) {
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
    sphereContacts(world, p, radius, result.contacts, filter);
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

std::optional<float> sphereSweepFromClearStart(const btCollisionWorld& world,
                                               const Eigen::Vector3f& from,
                                               const Eigen::Vector3f& to, float radius,
                                               const QueryFilter& filter) {
  if (!validSweep(from, to, radius)) return std::nullopt;
  const SweepTouch touch = SweepWorld(world, from, to, radius, filter);
  if (!std::isfinite(touch.t)) return std::nullopt;
  return TouchDistance(touch, from, to);
}

std::optional<float> sphereSweep(const btCollisionWorld& world, const Eigen::Vector3f& from,
                                 const Eigen::Vector3f& to, float radius,
                                 const QueryFilter& filter) {
  if (!validSweep(from, to, radius)) return std::nullopt;
  SphereContacts scratch;
  if (TouchesAt(world, from, radius, filter, scratch)) return 0.0f;
  return sphereSweepFromClearStart(world, from, to, radius, filter);
}

std::optional<SweepHit> sphereSweepHit(const btCollisionWorld& world, const Eigen::Vector3f& from,
                                       const Eigen::Vector3f& to, float radius,
                                       const QueryFilter& filter) {
  if (!validSweep(from, to, radius)) return std::nullopt;
  SphereContacts contacts;
  sphereContacts(world, from, radius, contacts, filter);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), deep = Eigen::Vector3d::Zero();
  int front = 0;
  for (const Contact& contact : contacts.contacts) {
    if (contact.behind) continue;
    sum += contact.point.cast<double>();
    ++front;
    // each contact's way out, weighted by how deep the sphere is into it
    const Eigen::Vector3d away = (from - contact.point).cast<double>();
    const double length = away.norm();
    if (length > 1e-9) deep += away * (std::max(0.0, double(radius) - length) / length);
  }
  if (front > 0) {
    // out along the depth-weighted ways out: a face only touched does not turn it from the one
    // the sphere is deep in (the mean point of the two sent a camera sunk 0.155 m into a block's
    // top, beside a wall it touched, along the wall: it sank on, 0.3 m into the block); equally
    // deep or only touching, away from the contacts' mean point
    Eigen::Vector3f away = deep.norm() > 1e-6 ? Eigen::Vector3f(deep.cast<float>())
                                              : Eigen::Vector3f(from - (sum / front).cast<float>());
    return SweepHit{
        0.0f, away.norm() > 1e-6f ? Eigen::Vector3f(away.normalized()) : Eigen::Vector3f::Zero()};
  }
  if (contacts.count > 0) {  // all seen from behind (inside): out through the nearest one
    const Contact* nearest = &contacts.contacts[0];
    for (const Contact& c : contacts.contacts) {
      if (c.distance < nearest->distance) nearest = &c;
    }
    const Eigen::Vector3f out = nearest->point - from;
    return SweepHit{
        0.0f, out.norm() > 1e-6f ? Eigen::Vector3f(out.normalized()) : Eigen::Vector3f::Zero()};
  }
  const SweepTouch touch = SweepWorld(world, from, to, radius, filter, true);
  if (!std::isfinite(touch.t)) return std::nullopt;
  return SweepHit{TouchDistance(touch, from, to), touch.normal.cast<float>()};
}

}  // namespace gamecam::bullet
