// Debug primitive expansion: polylines, wire spheres, boxes and frustum glyphs.
#include "debug_geometry.h"

#include <cmath>

#include <Eigen/Geometry>

namespace gamecam::render::detail {
namespace {

constexpr float kPi = 3.14159265358979323846f;

void segment(std::vector<LineVertex>& out, const Eigen::Vector3f& a, const Eigen::Vector4f& ca,
             const Eigen::Vector3f& b, const Eigen::Vector4f& cb) {
  out.push_back({{a.x(), a.y(), a.z()}, {ca[0], ca[1], ca[2], ca[3]}});
  out.push_back({{b.x(), b.y(), b.z()}, {cb[0], cb[1], cb[2], cb[3]}});
}

bool finite(const Eigen::Vector3f& v) { return v.allFinite(); }

}  // namespace

std::size_t appendDebugSegments(const DebugPrimitives& debug, std::vector<LineVertex>& out) {
  const std::size_t before = out.size();
  for (const DebugPolyline& line : debug.lines) {
    const std::size_t n = line.points.size();
    if (n < 2) continue;
    const bool perPoint = line.colors.size() == n;
    auto colorAt = [&](std::size_t i) { return perPoint ? line.colors[i] : line.color; };
    const std::size_t count = line.closed && n > 2 ? n : n - 1;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t j = (i + 1) % n;
      if (!finite(line.points[i]) || !finite(line.points[j])) continue;
      segment(out, line.points[i], colorAt(i), line.points[j], colorAt(j));
    }
  }
  for (const DebugSphere& s : debug.spheres) {
    if (!finite(s.center) || !(s.radius > 0.0f)) continue;
    for (int axis = 0; axis < 3; ++axis) {
      auto point = [&](int k) {
        const float t = 2.0f * kPi * static_cast<float>(k) / kSphereCircleSegments;
        Eigen::Vector3f p = Eigen::Vector3f::Zero();
        p[(axis + 1) % 3] = s.radius * std::cos(t);
        p[(axis + 2) % 3] = s.radius * std::sin(t);
        return Eigen::Vector3f(s.center + p);
      };
      for (int k = 0; k < kSphereCircleSegments; ++k) {
        segment(out, point(k), s.color, point(k + 1), s.color);
      }
    }
  }
  for (const DebugBox& b : debug.boxes) {
    if (b.solid || !finite(b.center) || !finite(b.halfExtents)) continue;
    auto corner = [&](int i) {
      return Eigen::Vector3f(b.center + Eigen::Vector3f((i & 1) ? 1.0f : -1.0f,
                                                        (i & 2) ? 1.0f : -1.0f,
                                                        (i & 4) ? 1.0f : -1.0f)
                                            .cwiseProduct(b.halfExtents));
    };
    for (int i = 0; i < 8; ++i) {
      for (int bit = 1; bit < 8; bit <<= 1) {
        if (!(i & bit)) segment(out, corner(i), b.color, corner(i | bit), b.color);
      }
    }
  }
  for (const DebugFrustum& f : debug.frustums) {
    if (!f.view.allFinite() || !(f.length > 0.0f) || !(f.aspect > 0.0f)) continue;
    // Camera-to-world rotation and the eye from the world-to-eye matrix.
    const Eigen::Matrix3f toWorld = f.view.topLeftCorner<3, 3>().transpose();
    const Eigen::Vector3f eye = -toWorld * f.view.topRightCorner<3, 1>();
    const Eigen::Vector3f right = toWorld.col(0), up = toWorld.col(1), fwd = -toWorld.col(2);
    const float h = f.length * std::tan(0.5f * f.fovYDeg * kPi / 180.0f), w = h * f.aspect;
    const Eigen::Vector3f center = eye + f.length * fwd;
    const Eigen::Vector3f c[4] = {center - w * right - h * up, center + w * right - h * up,
                                  center + w * right + h * up, center - w * right + h * up};
    for (int i = 0; i < 4; ++i) {
      segment(out, eye, f.color, c[i], f.color);
      segment(out, c[i], f.color, c[(i + 1) % 4], f.color);
    }
    // "Up" triangle on the top edge, so the glyph shows which way is up.
    const Eigen::Vector3f t0 = center - 0.5f * w * right + h * up;
    const Eigen::Vector3f t1 = center + 0.5f * w * right + h * up;
    const Eigen::Vector3f apex = center + 1.6f * h * up;
    segment(out, t0, f.color, apex, f.color);
    segment(out, apex, f.color, t1, f.color);
  }
  return (out.size() - before) / 2;
}

void appendSolidBoxes(const DebugPrimitives& debug, std::vector<ColoredSurfaceVertex>& out) {
  for (const DebugBox& b : debug.boxes) {
    if (!b.solid || !finite(b.center) || !finite(b.halfExtents)) continue;
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign = -1; sign <= 1; sign += 2) {
        Eigen::Vector3f n = Eigen::Vector3f::Zero();
        n[axis] = static_cast<float>(sign);
        // Two tangents with u x v = n, so the face winds counter-clockwise outside.
        Eigen::Vector3f u = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
        u[(axis + 1) % 3] = 1.0f;
        v[(axis + 2) % 3] = static_cast<float>(sign);
        auto p = [&](float su, float sv) {
          return Eigen::Vector3f(b.center + (n + su * u + sv * v).cwiseProduct(b.halfExtents));
        };
        const Eigen::Vector3f q[4] = {p(-1, -1), p(1, -1), p(1, 1), p(-1, 1)};
        for (int k : {0, 1, 2, 0, 2, 3}) {
          out.push_back({{q[k].x(), q[k].y(), q[k].z()},
                         {n.x(), n.y(), n.z()},
                         {0.0f, 0.0f},
                         {b.color[0], b.color[1], b.color[2], b.color[3]}});
        }
      }
    }
  }
}

}  // namespace gamecam::render::detail
