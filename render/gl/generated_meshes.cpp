// Mesh generation: the player glyph's capsule and facing marker, the sky dome,
// the ground disc.
#include "generated_meshes.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gamecam::render::detail {
namespace {

constexpr float kPi = 3.14159265358979323846f;

void addVertex(TriangleMesh& m, float x, float y, float z, float nx, float ny, float nz) {
  m.vertices.push_back({{x, y, z}, {nx, ny, nz}, {0.0f, 0.0f}});
}

void addQuad(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

TriangleMesh capsuleMesh(float radius, float height, int segments, int rings) {
  TriangleMesh m;
  height = std::max(height, 2.0f * radius);
  const int columns = segments + 1;
  // Rows 0..rings: top hemisphere from the pole to the equator; rows rings+1 ..
  // 2 rings+1: bottom hemisphere from the equator to the pole. The band between
  // the two equators is the cylinder.
  for (int row = 0; row <= 2 * rings + 1; ++row) {
    const bool top = row <= rings;
    const float phi =
        top ? 0.5f * kPi * static_cast<float>(row) / static_cast<float>(rings)
            : 0.5f * kPi * (1.0f + static_cast<float>(row - rings - 1) / static_cast<float>(rings));
    const float centerY = top ? height - radius : radius;
    const float ny = std::cos(phi);
    const float ring = std::sin(phi);
    for (int col = 0; col < columns; ++col) {
      const float theta = 2.0f * kPi * static_cast<float>(col) / static_cast<float>(segments);
      const float nx = ring * std::cos(theta);
      const float nz = ring * std::sin(theta);
      addVertex(m, radius * nx, centerY + radius * ny, radius * nz, nx, ny, nz);
    }
  }
  for (int row = 0; row < 2 * rings + 1; ++row) {
    for (int col = 0; col < segments; ++col) {
      const auto a = static_cast<std::uint32_t>(row * columns + col);
      const auto b = a + static_cast<std::uint32_t>(columns);
      addQuad(m, a, a + 1, b + 1, b);
    }
  }
  return m;
}

TriangleMesh facingMarkerMesh(float radius, float height, int segments) {
  TriangleMesh m;
  height = std::max(height, 2.0f * radius);
  // Nose: a cone along +X from inside the capsule to 0.7 radius beyond it.
  const float eyeY = height - radius;
  const float baseX = 0.5f * radius, tipX = 1.7f * radius, coneR = 0.35f * radius;
  const float slope = coneR / (tipX - baseX);  // normal tilt towards +X
  const float nLen = std::sqrt(1.0f + slope * slope);
  for (int i = 0; i <= segments; ++i) {
    const float t = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    const float c = std::cos(t), s = std::sin(t);
    addVertex(m, baseX, eyeY + coneR * c, coneR * s, slope / nLen, c / nLen, s / nLen);
    addVertex(m, tipX, eyeY, 0.0f, slope / nLen, c / nLen, s / nLen);
  }
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i);
    m.indices.insert(m.indices.end(), {a, a + 1, a + 2});
  }
  // Ground arrow: a shaft and a head, flat, 3 cm above the feet.
  const float y = 0.03f;
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  const float shaft0 = 1.1f * radius, shaft1 = 1.9f * radius, shaftW = 0.22f * radius;
  const float headW = 0.65f * radius, tip = 3.0f * radius;
  addVertex(m, shaft0, y, -shaftW, 0, 1, 0);
  addVertex(m, shaft1, y, -shaftW, 0, 1, 0);
  addVertex(m, shaft1, y, shaftW, 0, 1, 0);
  addVertex(m, shaft0, y, shaftW, 0, 1, 0);
  addQuad(m, base, base + 1, base + 2, base + 3);
  addVertex(m, shaft1, y, -headW, 0, 1, 0);
  addVertex(m, tip, y, 0.0f, 0, 1, 0);
  addVertex(m, shaft1, y, headW, 0, 1, 0);
  m.indices.insert(m.indices.end(), {base + 4, base + 5, base + 6});
  return m;
}

TriangleMesh skyDomeMesh(float fromElevationDeg, int segments) {
  TriangleMesh m;
  const float all[] = {-90, -45, -20, -8, -3, 0, 1, 3, 6, 10, 16, 24, 34, 46, 60, 75, 90};
  std::vector<float> elevationsDeg;
  for (float e : all) {
    if (e > fromElevationDeg) {
      if (elevationsDeg.empty()) elevationsDeg.push_back(fromElevationDeg);
      elevationsDeg.push_back(e);
    }
  }
  const int rings = static_cast<int>(elevationsDeg.size());
  const int columns = segments + 1;
  for (int r = 0; r < rings; ++r) {
    const float e = elevationsDeg[static_cast<std::size_t>(r)] * kPi / 180.0f;
    for (int c = 0; c < columns; ++c) {
      const float a = 2.0f * kPi * static_cast<float>(c) / static_cast<float>(segments);
      const float x = std::cos(e) * std::cos(a), y = std::sin(e), z = std::cos(e) * std::sin(a);
      addVertex(m, x, y, z, x, y, z);
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int c = 0; c < segments; ++c) {
      const auto a = static_cast<std::uint32_t>(r * columns + c);
      const auto b = a + static_cast<std::uint32_t>(columns);
      addQuad(m, a, b, b + 1, a + 1);
    }
  }
  return m;
}

TriangleMesh groundDiscMesh(int segments) {
  TriangleMesh m;
  const float radii[] = {0.002f, 0.005f, 0.01f, 0.02f, 0.04f, 0.08f, 0.16f, 0.3f, 0.55f, 1.0f};
  addVertex(m, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f);  // the centre
  for (float r : radii) {
    for (int c = 0; c < segments; ++c) {
      const float a = 2.0f * kPi * static_cast<float>(c) / static_cast<float>(segments);
      addVertex(m, r * std::cos(a), 0.0f, r * std::sin(a), 0.0f, 1.0f, 0.0f);
    }
  }
  const auto seg = static_cast<std::uint32_t>(segments);
  for (std::uint32_t c = 0; c < seg; ++c) {
    m.indices.insert(m.indices.end(), {0, 1 + (c + 1) % seg, 1 + c});
  }
  const auto rings = static_cast<std::uint32_t>(sizeof radii / sizeof radii[0]);
  for (std::uint32_t r = 0; r + 1 < rings; ++r) {
    for (std::uint32_t c = 0; c < seg; ++c) {
      const std::uint32_t a = 1 + r * seg + c, b = 1 + r * seg + (c + 1) % seg;
      addQuad(m, a, b, b + seg, a + seg);
    }
  }
  return m;
}

Eigen::Matrix4f playerGlyphModel(const Eigen::Vector3f& feet, float yawDeg) {
  const float yaw = yawDeg * kPi / 180.0f;
  const float c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model(0, 0) = c;
  model(0, 2) = -s;
  model(2, 0) = s;
  model(2, 2) = c;
  model.topRightCorner<3, 1>() = feet;
  return model;
}

Eigen::Matrix4f groundDiscModel(const Eigen::Vector3f& eye, float height, float radius) {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.topLeftCorner<3, 3>() *= radius;
  model.topRightCorner<3, 1>() = Eigen::Vector3f(eye.x(), height, eye.z());
  return model;
}

}  // namespace gamecam::render::detail
