// The coverage pass: occlusion queries of the player's capsule against the level's depth and
// alone, in picture-sized tiles around the picture.
#include "coverage_pass.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "generated_meshes.h"
#include "srgb.h"

namespace gamecam::render::detail {
namespace {

const char* const kVertex = R"(#version 330 core
invariant gl_Position;
layout(location = 0) in vec3 aPosition;
uniform mat4 uMvp;
void main() { gl_Position = uMvp * vec4(aPosition, 1.0); }
)";

const char* const kFragment = R"(#version 330 core
uniform vec4 uColor;
out vec4 oColor;
void main() { oColor = uColor; }
)";

/// The clip-space shift that moves tile (i, j) onto the picture: NDC x - 2i, y - 2j.
Eigen::Matrix4f tileShift(int i, int j) {
  Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
  t(0, 3) = -2.0f * float(i);
  t(1, 3) = -2.0f * float(j);
  return t;
}

/// The tile index whose NDC span [2k - 1, 2k + 1] holds v, clamped to the counted tiles.
int tileOf(float v) {
  const float k = std::floor((v + 1.0f) / 2.0f);
  return int(std::clamp(k, float(-kMaxCoverageTiles), float(kMaxCoverageTiles)));
}

}  // namespace

TileRange coverageTiles(const Eigen::Matrix4f& viewProj, const Eigen::Vector3f& lo,
                        const Eigen::Vector3f& hi) {
  // The box clipped by the near plane (z >= -w in clip space) is the convex hull of the
  // corners in front of it and of the edges' crossings; its picture's bounds are theirs.
  Eigen::Vector4f corner[8];
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f p((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                            (k & 4) ? hi.z() : lo.z());
    corner[k] = viewProj * p.homogeneous();
  }
  std::vector<Eigen::Vector4f> hull;
  auto front = [](const Eigen::Vector4f& c) { return c.z() + c.w(); };  // >= 0: in front
  for (int a = 0; a < 8; ++a) {
    if (front(corner[a]) >= 0.0f) hull.push_back(corner[a]);
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int b = a | bit;
      if (b == a) continue;  // each edge once, from its lower corner
      const float fa = front(corner[a]), fb = front(corner[b]);
      if ((fa < 0.0f) != (fb < 0.0f))
        hull.push_back(corner[a] + (corner[b] - corner[a]) * (fa / (fa - fb)));
    }
  }
  TileRange r;
  float x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Eigen::Vector4f& c : hull) {
    if (!(c.w() > 0.0f)) continue;  // on the eye plane: the near plane keeps it out anyway
    x0 = std::min(x0, c.x() / c.w());
    x1 = std::max(x1, c.x() / c.w());
    y0 = std::min(y0, c.y() / c.w());
    y1 = std::max(y1, c.y() / c.w());
  }
  if (x0 > x1 || y0 > y1) return r;
  r.firstX = tileOf(x0);
  r.lastX = tileOf(x1);
  r.firstY = tileOf(y0);
  r.lastY = tileOf(y1);
  return r;
}

CoveragePass::CoveragePass() {
  program_ = ShaderProgram("player coverage", kVertex, nullptr, kFragment);
  mvp_ = program_.uniform("uMvp");
  color_ = program_.uniform("uColor");
  capsule_.attribute(0, 3, sizeof(SurfaceVertex), offsetof(SurfaceVertex, position));
  glGenQueries(1, &query_);
}

CoveragePass::~CoveragePass() {
  if (query_) glDeleteQueries(1, &query_);
}

void CoveragePass::abandon() {
  program_.abandon();
  capsule_.abandon();
  query_ = 0;
}

void CoveragePass::useCapsule(float radius, float height) {
  if (radius == radius_ && height == height_) return;
  const TriangleMesh m = capsuleMesh(radius, height);  // the glyph's own capsule
  capsule_.upload(m.vertices.data(), m.vertices.size() * sizeof(SurfaceVertex));
  capsule_.uploadIndices(m.indices.data(), m.indices.size() * sizeof(std::uint32_t));
  capsuleIndices_ = GLsizei(m.indices.size());
  radius_ = radius;
  height_ = height;
}

void CoveragePass::drawCapsule(const Eigen::Matrix4f& mvp) {
  glUniformMatrix4fv(mvp_, 1, GL_FALSE, mvp.data());
  capsule_.bind();
  glDrawElements(GL_TRIANGLES, capsuleIndices_, GL_UNSIGNED_INT, nullptr);
}

PlayerCoverage CoveragePass::count(const GpuScene& scene, const View& view, const PixelRect& rect,
                                   const PlayerGlyph& player, int fbHeight, bool paint) {
  const float height = std::max(player.height, 2.0f * player.radius);
  useCapsule(player.radius, height);
  const Eigen::Matrix4f viewProj = view.projection * view.view;
  const Eigen::Matrix4f mvp = viewProj * playerGlyphModel(player.feetPosition, player.yawDeg);
  PlayerCoverage c;
  GLuint64 samples = 0;

  glViewport(rect.x, fbHeight - rect.y - rect.height, rect.width, rect.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x, fbHeight - rect.y - rect.height, rect.width, rect.height);
  glDisable(GL_BLEND);
  glColorMask(paint, paint, paint, paint);
  glDepthMask(GL_TRUE);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_DEPTH_BUFFER_BIT | (paint ? GL_COLOR_BUFFER_BIT : 0));
  program_.use();

  // The level's depth, both sides of every triangle.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glUniformMatrix4fv(mvp_, 1, GL_FALSE, viewProj.data());
  const float dark = srgbEncode(0.05f);  // the mask picture: linear 0.05 grey, encoded
  glUniform4f(color_, dark, dark, dark, 1.0f);
  for (const MaterialBatch& b : scene.batches()) {
    glBindVertexArray(b.vao);
    glDrawElements(GL_TRIANGLES, b.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  // The capsule is convex and wound counter-clockwise outwards: its front faces cover each of
  // its pixels once, and where the near plane cuts it open nothing is drawn.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDepthMask(GL_FALSE);
  glUniform4f(color_, 1.0f, 1.0f, 1.0f, 1.0f);
  glBeginQuery(GL_SAMPLES_PASSED, query_);
  drawCapsule(mvp);
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &samples);
  c.visible = long(samples);

  // Alone: every tile the capsule's box reaches, moved onto the picture, no depth test.
  glDisable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  const Eigen::Vector3f feet = player.feetPosition;
  const Eigen::Vector3f lo = feet - Eigen::Vector3f(player.radius, 0.0f, player.radius);
  const Eigen::Vector3f hi = feet + Eigen::Vector3f(player.radius, height, player.radius);
  const TileRange tiles = coverageTiles(viewProj, lo, hi);
  glBeginQuery(GL_SAMPLES_PASSED, query_);
  for (int j = tiles.firstY; j <= tiles.lastY; ++j) {
    for (int i = tiles.firstX; i <= tiles.lastX; ++i) drawCapsule(tileShift(i, j) * mvp);
  }
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &samples);
  c.alone = long(samples);

  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  glUseProgram(0);
  return c;
}

}  // namespace gamecam::render::detail
