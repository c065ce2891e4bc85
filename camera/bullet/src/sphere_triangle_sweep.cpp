// SweepSphereTriangle: the face's plane first, then each edge's cylinder and vertex's sphere.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include <gamecam/bullet/closest_point_on_triangle.h>
#include <gamecam/bullet/sphere_triangle_sweep.h>

namespace gamecam::bullet {
namespace {

using Vec3d = Eigen::Vector3d;

/// The earliest t in [0, limit) with A t^2 + B t + C <= 0 (A > 0, C > 0: outside at t = 0).
bool EarliestRoot(double A, double B, double C, double limit, double& t) {
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return false;
  const double root = (-B - std::sqrt(disc)) / (2.0 * A);
  if (!(root >= 0.0 && root < limit)) return false;
  t = root;
  return true;
}

/// The latest t still wanted: before the best touch so far, else within the motion.
double Limit(const std::optional<TriangleTouch>& best) { return best ? best->t : 1.0 + 1e-12; }

/// Whether `p`, on the plane of (a, b, c) with normal n = (b - a) x (c - a), lies inside it.
bool InsideTriangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c,
                    const Vec3d& n) {
  return (b - a).cross(p - a).dot(n) >= 0.0 && (c - b).cross(p - b).dot(n) >= 0.0 &&
         (a - c).cross(p - c).dot(n) >= 0.0;
}

/// The face's first touch (only where the touched point lies inside the triangle).
std::optional<TriangleTouch> FaceTouch(const Vec3d& from, const Vec3d& motion, double r,
                                       const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d n = (b - a).cross(c - a);
  const double area2 = n.norm();
  if (!(area2 > 0.0)) return std::nullopt;
  const Vec3d unit = n / area2;
  const double s0 = unit.dot(from - a);  // the centre's signed distance from the plane
  const double sv = unit.dot(motion);
  double t = 0.0;
  if (std::abs(s0) > r) {
    if (s0 * sv >= 0.0) return std::nullopt;  // moving along or away
    t = (std::abs(s0) - r) / std::abs(sv);
    if (t > 1.0) return std::nullopt;
  }
  const Vec3d centre = from + motion * t;
  const Vec3d onPlane = centre - unit * unit.dot(centre - a);
  if (!InsideTriangle(onPlane, a, b, c, n)) return std::nullopt;
  return TriangleTouch{t, onPlane};
}

/// The edge p-q's first touch before `best`: where the centre's path comes within r of the
/// edge's line with its nearest point between p and q. A centre already within r of the line
/// (or moving along it) meets the segment first at an end: the vertices' tests find it.
void EdgeTouch(const Vec3d& from, const Vec3d& motion, double r, const Vec3d& p, const Vec3d& q,
               std::optional<TriangleTouch>& best) {
  const Vec3d e = q - p, d = from - p;
  const double E = e.squaredNorm();
  if (!(E > 0.0)) return;
  const double me = motion.dot(e), de = d.dot(e);
  // |w - (w.e / E) e|^2 = r^2 with w = d + t motion, multiplied by E
  const double A = E * motion.squaredNorm() - me * me;
  const double B = 2.0 * (E * motion.dot(d) - de * me);
  const double C = E * (d.squaredNorm() - r * r) - de * de;
  double t = 0.0;
  if (C <= 0.0) {  // within r of the line now
    const double f = de / E;
    if (f >= 0.0 && f <= 1.0 && Limit(best) > 0.0) best = TriangleTouch{0.0, p + e * f};
    return;
  }
  if (!(A > 1e-12 * E * motion.squaredNorm())) return;
  if (!EarliestRoot(A, B, C, Limit(best), t)) return;
  const double f = (de + t * me) / E;  // where along the edge
  if (f >= 0.0 && f <= 1.0) best = TriangleTouch{t, p + e * f};
}

/// The vertex p's first touch before `best`.
void VertexTouch(const Vec3d& from, const Vec3d& motion, double r, const Vec3d& p,
                 std::optional<TriangleTouch>& best) {
  const Vec3d d = from - p;
  const double C = d.squaredNorm() - r * r;
  if (C <= 0.0) {
    if (Limit(best) > 0.0) best = TriangleTouch{0.0, p};
    return;
  }
  const double A = motion.squaredNorm();
  double t = 0.0;
  if (A > 0.0 && EarliestRoot(A, 2.0 * motion.dot(d), C, Limit(best), t)) {
    best = TriangleTouch{t, p};
  }
}

}  // namespace

std::optional<TriangleTouch> SweepSphereTriangle(const Vec3d& from, const Vec3d& motion,
                                                 double radius, const Vec3d& a, const Vec3d& b,
                                                 const Vec3d& c) {
  if (!(radius > 0.0)) return std::nullopt;
  // a touch of the face's inside comes first of all; else the first of the edges and vertices
  if (std::optional<TriangleTouch> face = FaceTouch(from, motion, radius, a, b, c)) return face;
  std::optional<TriangleTouch> best;
  EdgeTouch(from, motion, radius, a, b, best);
  EdgeTouch(from, motion, radius, b, c, best);
  EdgeTouch(from, motion, radius, c, a, best);
  VertexTouch(from, motion, radius, a, best);
  VertexTouch(from, motion, radius, b, best);
  VertexTouch(from, motion, radius, c, best);
  if (best) best->t = std::min(best->t, 1.0);  // Limit() lets a root at 1 round past it
  // touching already: the feature found first need not be the nearest one
  if (best && best->t == 0.0) best->point = ClosestPointOnTriangle(from, a, b, c);
  return best;
}

}  // namespace gamecam::bullet
