// Renderer: draws a Frame - the level per material, the player glyph, the ground
// grid and the sky for the main view; the director's picture-in-picture with its
// debug primitives; the HUD over everything.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include <Eigen/Geometry>

#include <gamecam/render/renderer.h>

#include "coverage_pass.h"
#include "debug_geometry.h"
#include "director_picture.h"
#include "generated_meshes.h"
#include "gl_loader.h"
#include "gpu_scene.h"
#include "hud_text.h"
#include "shader_program.h"
#include "shaders.h"
#include "srgb.h"
#include "stream_buffer.h"
#include "vertex_formats.h"

namespace gamecam::render {
namespace {

using detail::ShaderProgram;
using detail::StreamBuffer;

/// A small static indexed mesh (player glyph, ground quad).
struct StaticMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei indexCount = 0;

  void upload(const detail::TriangleMesh& m) {
    release();
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ibo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(m.vertices.size() * sizeof(detail::SurfaceVertex)),
                 m.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);
    const GLsizei stride = sizeof(detail::SurfaceVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(detail::SurfaceVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(detail::SurfaceVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(detail::SurfaceVertex, uv)));
    glBindVertexArray(0);
    indexCount = static_cast<GLsizei>(m.indices.size());
  }

  void abandon() { vao = vbo = ibo = 0; }

  void release() {
    if (vao) glDeleteVertexArrays(1, &vao);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ibo) glDeleteBuffers(1, &ibo);
    vao = vbo = ibo = 0;
    indexCount = 0;
  }
};

/// A grid line's strength s darkens a surface to (1 - s) of its linear light; the shader
/// multiplies encoded values, where that is about (1 - s)^(1/2.2) (sRGB's curve as a power
/// law): the strength the shader is given.
float encodedStrength(float linear) {
  return 1.0f - std::pow(1.0f - std::clamp(linear, 0.0f, 1.0f), 1.0f / 2.2f);
}

void requireFinite(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("Frame: ") + what + " is not finite");
}

/// Which optional parts a surface program variant has (see shaders.h).
constexpr unsigned kTexture = 1, kGrid = 2, kVertexColor = 4, kModel = 8, kDepthOnly = 16,
                   kAlphaTest = 32;
constexpr unsigned kSurfaceVariants = 64;
/// The level: each vertex carries its material's base colour (constant per triangle).
constexpr unsigned kLevel = kVertexColor;

/// One compiled surface variant and its uniform locations (-1 where absent).
struct SurfaceProgram {
  ShaderProgram program;
  GLint viewProj, model, baseColor, texture, eye, toSun, sunColor, ambient, fogColor, fog, grid,
      gridSpacing, alphaScale;

  explicit SurfaceProgram(unsigned features) {
    std::string defines = "#version 330 core\n";
    if (features & kTexture) defines += "#define TEXTURE 1\n";
    if (features & kGrid) defines += "#define GRID 1\n";
    if (features & kVertexColor) defines += "#define VERTEX_COLOR 1\n";
    if (features & kModel) defines += "#define MODEL 1\n";
    if (features & kDepthOnly) defines += "#define DEPTH_ONLY 1\n";
    if (features & kAlphaTest) defines += "#define ALPHA_TEST 1\n";
    if (features & kTexture) defines += "#define PIXEL_ENCODE 1\n";  // see shaders.cpp
    const std::string vs = defines + detail::shaders::kSurfaceVertex;
    const std::string fs = defines + detail::shaders::kSurfaceFragment;
    program = ShaderProgram("surface variant " + std::to_string(features), vs.c_str(), nullptr,
                            fs.c_str());
    viewProj = program.uniform("uViewProj");
    model = program.uniform("uModel");
    baseColor = program.uniform("uBaseColor");
    texture = program.uniform("uTexture");
    eye = program.uniform("uEye");
    toSun = program.uniform("uToSun");
    sunColor = program.uniform("uSunColor");
    ambient = program.uniform("uAmbient");
    fogColor = program.uniform("uFogColor");
    fog = program.uniform("uFog");
    grid = program.uniform("uGrid");
    gridSpacing = program.uniform("uGridSpacing");
    alphaScale = program.uniform("uAlphaScale");
    program.use();
    if (texture >= 0) glUniform1i(texture, 0);
  }
};

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<SurfaceProgram> surfaces[kSurfaceVariants];
  SurfaceProgram* su = nullptr;  // the bound variant
  ShaderProgram sky, line, screen;
  // What the bound view gives every surface variant (see beginView()).
  Eigen::Matrix4f viewProj = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  /// Metres from the eye to the near plane of the bound view; < 0: not a perspective view.
  float nearDistance = -1.0f;
  const Environment* env = nullptr;
  GLint skyViewProjRot = -1, skyZenith = -1, skyHorizon = -1, skyNadir = -1;
  GLint lineViewProj = -1, lineViewportSize = -1, lineHalfWidth = -1, lineAlphaScale = -1;
  GLint screenSize = -1;

  detail::GpuScene scene;
  StaticMesh capsule, marker, ground, skyDome, fullSkyDome;
  float capsuleRadius = -1.0f, capsuleHeight = -1.0f;
  StreamBuffer lines, boxes, overlay;
  std::unique_ptr<detail::CoveragePass> coverage;  // made on first use
  detail::DirectorPicture directorPicture;         // the last director's picture drawn

  /// Per batch, the [first index, count) runs to draw in the current view.
  std::vector<std::vector<std::pair<GLsizei, GLsizei>>> visibleRuns;
  std::vector<std::pair<float, std::size_t>> chunkOrder;  // (distance², chunk) scratch
  std::vector<GLsizei> drawCounts;                        // glMultiDrawElements scratch
  std::vector<const void*> drawOffsets;
  std::vector<detail::LineVertex> lineScratch;
  std::vector<detail::ColoredSurfaceVertex> boxScratch;
  std::vector<detail::ScreenVertex> screenScratch;
  RenderStats stats;

  int width = 0, height = 0;
  RendererSettings settings;

  Impl(int w, int h, const RendererSettings& s) : width(w), height(h), settings(s) {
    using namespace detail::shaders;
    // The variants every frame uses, compiled up front; others on first use.
    for (unsigned f : {kLevel, kLevel | kGrid, kModel, kModel | kGrid}) {
      surfaces[f] = std::make_unique<SurfaceProgram>(f);
    }
    sky = ShaderProgram("sky", kSkyVertex, nullptr, kSkyFragment);
    line = ShaderProgram("debug line", kLineVertex, kLineGeometry, kLineFragment);
    screen = ShaderProgram("screen", kScreenVertex, nullptr, kScreenFragment);

    skyViewProjRot = sky.uniform("uViewProjRotation");
    skyZenith = sky.uniform("uZenith");
    skyHorizon = sky.uniform("uHorizon");
    skyNadir = sky.uniform("uNadir");
    lineViewProj = line.uniform("uViewProj");
    lineViewportSize = line.uniform("uViewportSize");
    lineHalfWidth = line.uniform("uHalfWidth");
    lineAlphaScale = line.uniform("uAlphaScale");
    screenSize = screen.uniform("uScreenSize");
    glUseProgram(0);

    ground.upload(detail::groundDiscMesh());
    skyDome.upload(detail::skyDomeMesh(-3.0f));  // the ground covers what is below
    fullSkyDome.upload(detail::skyDomeMesh(-90.0f));
    const GLsizei lineStride = sizeof(detail::LineVertex);
    lines.attribute(0, 3, lineStride, offsetof(detail::LineVertex, position));
    lines.attribute(3, 4, lineStride, offsetof(detail::LineVertex, color));
    const GLsizei boxStride = sizeof(detail::ColoredSurfaceVertex);
    boxes.attribute(0, 3, boxStride, offsetof(detail::ColoredSurfaceVertex, position));
    boxes.attribute(1, 3, boxStride, offsetof(detail::ColoredSurfaceVertex, normal));
    boxes.attribute(2, 2, boxStride, offsetof(detail::ColoredSurfaceVertex, uv));
    boxes.attribute(3, 4, boxStride, offsetof(detail::ColoredSurfaceVertex, color));
    const GLsizei screenStride = sizeof(detail::ScreenVertex);
    overlay.attribute(0, 2, screenStride, offsetof(detail::ScreenVertex, pixel));
    overlay.attribute(3, 4, screenStride, offsetof(detail::ScreenVertex, color));
  }

  ~Impl() {
    scene.clear();
    capsule.release();
    marker.release();
    ground.release();
    skyDome.release();
    fullSkyDome.release();
  }

  /// After the backend shut down its context took every GL object along: forget
  /// them, so destruction makes no GL call (another context may be current).
  void abandonGl() {
    for (auto& s : surfaces) {
      if (s) s->program.abandon();
    }
    sky.abandon();
    line.abandon();
    screen.abandon();
    scene.abandon();
    for (StaticMesh* m : {&capsule, &marker, &ground, &skyDome, &fullSkyDome}) m->abandon();
    lines.abandon();
    boxes.abandon();
    overlay.abandon();
    if (coverage) coverage->abandon();
    directorPicture.abandon();
  }

  /// Top-left-origin pixel rectangle -> GL viewport / scissor (bottom-left origin).
  void setViewport(const PixelRect& r) const {
    glViewport(r.x, height - r.y - r.height, r.width, r.height);
  }
  void setScissor(const PixelRect& r) const {
    glScissor(r.x, height - r.y - r.height, r.width, r.height);
  }

  void drawCall(GLenum mode, GLsizei count, bool indexed, std::size_t trianglesPerCount) {
    if (count <= 0) return;
    if (indexed) {
      glDrawElements(mode, count, GL_UNSIGNED_INT, nullptr);
    } else {
      glDrawArrays(mode, 0, count);
    }
    ++stats.drawCalls;
    stats.triangles += static_cast<std::size_t>(count) / trianglesPerCount;
  }

  /// Sets the view every following useSurface() call hands its variant.
  void beginView(const View& v, const Environment& environment) {
    viewProj = v.projection * v.view;
    const Eigen::Matrix4f toWorld = v.view.inverse();
    eye = toWorld.topRightCorner<3, 1>() / toWorld(3, 3);
    // A GL perspective matrix has -1 in row 3, column 2 and gives the near plane as
    // P(2,3) / (P(2,2) - 1).
    const Eigen::Matrix4f& p = v.projection;
    nearDistance = (p(3, 2) == -1.0f && p(2, 2) != 1.0f) ? p(2, 3) / (p(2, 2) - 1.0f) : -1.0f;
    env = &environment;
  }

  /// Binds the surface variant with `features` (grid only if `grid` says so) and
  /// gives it the view, light, fog and grid; alpha scale 1.
  void useSurface(unsigned features, const Grid* grid = nullptr) {
    const bool gridOn =
        grid && grid->enabled && grid->spacing > 0.0f &&
        (grid->minorStrength > 0.0f || (grid->majorEvery > 0 && grid->majorStrength > 0.0f));
    if (gridOn) features |= kGrid;
    auto& slot = surfaces[features];
    if (!slot) slot = std::make_unique<SurfaceProgram>(features);
    su = slot.get();
    su->program.use();
    glUniformMatrix4fv(su->viewProj, 1, GL_FALSE, viewProj.data());
    glUniform3fv(su->eye, 1, eye.data());
    Eigen::Vector3f toSun = -env->light.sunDirection;
    toSun = toSun.norm() > 0.0f ? toSun.normalized() : Eigen::Vector3f::UnitY();
    glUniform3fv(su->toSun, 1, toSun.data());
    glUniform3fv(su->sunColor, 1, env->light.sunColor.data());
    glUniform3fv(su->ambient, 1, env->light.ambientColor.data());
    glUniform3fv(su->fogColor, 1, env->sky.horizonColor.data());
    const bool fog = env->fog.end > env->fog.start;
    glUniform2f(su->fog, env->fog.start, fog ? 1.0f / (env->fog.end - env->fog.start) : 0.0f);
    glUniform1f(su->alphaScale, 1.0f);
    if (gridOn) {
      const float major = grid->majorEvery > 0
                              ? 1.0f / (grid->spacing * static_cast<float>(grid->majorEvery))
                              : 1.0f;
      // Strengths for the values the variant multiplies: linear where it encodes per pixel.
      const bool linear = (features & kTexture) != 0;
      const float minor = linear ? grid->minorStrength : encodedStrength(grid->minorStrength);
      const float majorStrength =
          linear ? grid->majorStrength : encodedStrength(grid->majorStrength);
      glUniform4f(su->grid, 1.0f / grid->spacing, major, minor,
                  grid->majorEvery > 0 ? majorStrength : 0.0f);
      // The spacings themselves too: the shader multiplies instead of dividing per pixel.
      glUniform2f(
          su->gridSpacing, grid->spacing,
          grid->majorEvery > 0 ? grid->spacing * static_cast<float>(grid->majorEvery) : 1.0f);
    }
  }

  void setModel(const Eigen::Matrix4f& model) {
    glUniformMatrix4fv(su->model, 1, GL_FALSE, model.data());
  }

  void setColor(const Eigen::Vector3f& rgb) {
    glUniform4f(su->baseColor, rgb[0], rgb[1], rgb[2], 1.0f);
  }

  void drawPlayer(const PlayerGlyph& p) {
    const float radius = p.radius, height = std::max(p.height, 2.0f * p.radius);
    if (radius != capsuleRadius || height != capsuleHeight) {
      capsule.upload(detail::capsuleMesh(radius, height));
      marker.upload(detail::facingMarkerMesh(radius, height));
      capsuleRadius = radius;
      capsuleHeight = height;
    }
    useSurface(kModel);
    setModel(detail::playerGlyphModel(p.feetPosition, p.yawDeg));
    setColor(p.bodyColor);
    // The capsule is closed and wound counter-clockwise outwards: seen from outside,
    // further than the near plane, its back half is always hidden behind its front,
    // so culling it changes no pixel and halves the triangles llvmpipe sets up. From
    // inside (a camera pulled into the player) its inner side shows: no culling.
    const Eigen::Vector3f bottom = p.feetPosition + Eigen::Vector3f(0.0f, radius, 0.0f);
    const float axisLength = height - 2.0f * radius;
    const float along = std::clamp(eye.y() - bottom.y(), 0.0f, axisLength);
    const float eyeToAxis = (eye - (bottom + Eigen::Vector3f(0.0f, along, 0.0f))).norm();
    const bool cull = nearDistance >= 0.0f && eyeToAxis > 1.01f * radius + 2.0f * nearDistance;
    if (cull) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
    }
    glBindVertexArray(capsule.vao);
    drawCall(GL_TRIANGLES, capsule.indexCount, true, 3);
    glDisable(GL_CULL_FACE);
    setColor(p.markerColor);
    glBindVertexArray(marker.vao);
    drawCall(GL_TRIANGLES, marker.indexCount, true, 3);
  }

  /// Fills visibleRuns for `viewProj` seen from `eye`: the chunks whose bounds
  /// touch the frustum, nearest first (so llvmpipe's early depth test skips the
  /// shading of what lies behind), ties in chunk order; runs adjacent in the
  /// index buffer merged.
  void cullLevel(const Eigen::Matrix4f& viewProj, const Eigen::Vector3f& eyePos) {
    const auto& batches = scene.batches();
    visibleRuns.resize(batches.size());
    Eigen::Vector4f planes[6];
    for (int i = 0; i < 3; ++i) {
      planes[2 * i] = (viewProj.row(3) + viewProj.row(i)).transpose();
      planes[2 * i + 1] = (viewProj.row(3) - viewProj.row(i)).transpose();
    }
    for (std::size_t b = 0; b < batches.size(); ++b) {
      auto& runs = visibleRuns[b];
      runs.clear();
      chunkOrder.clear();
      for (std::size_t k = 0; k < batches[b].chunks.size(); ++k) {
        const detail::Chunk& c = batches[b].chunks[k];
        bool visible = true;
        if (settings.frustumCulling) {
          // Grown a little so rounding never culls a chunk that touches the view.
          const Eigen::Vector3f pad =
              1e-4f * (c.boundsMax - c.boundsMin).cwiseAbs() + Eigen::Vector3f::Constant(1e-4f);
          const Eigen::Vector3f lo = c.boundsMin - pad, hi = c.boundsMax + pad;
          for (const Eigen::Vector4f& p : planes) {
            const Eigen::Vector3f far(p.x() >= 0 ? hi.x() : lo.x(), p.y() >= 0 ? hi.y() : lo.y(),
                                      p.z() >= 0 ? hi.z() : lo.z());
            if (p.head<3>().dot(far) + p.w() < 0.0f) {
              visible = false;
              break;
            }
          }
        }
        if (!visible) continue;
        const Eigen::Vector3f nearest = eyePos.cwiseMax(c.boundsMin).cwiseMin(c.boundsMax);
        chunkOrder.emplace_back(settings.frontToBack ? (nearest - eyePos).squaredNorm() : 0.0f, k);
      }
      std::sort(chunkOrder.begin(), chunkOrder.end());
      for (const auto& [distance, k] : chunkOrder) {
        const detail::Chunk& c = batches[b].chunks[k];
        if (!runs.empty() && runs.back().first + runs.back().second == c.firstIndex) {
          runs.back().second += c.indexCount;
        } else {
          runs.emplace_back(c.firstIndex, c.indexCount);
        }
      }
    }
  }

  void drawLevelBatch(std::size_t b) {
    if (visibleRuns[b].empty()) return;
    glBindVertexArray(scene.batches()[b].vao);
    drawCounts.clear();
    drawOffsets.clear();
    for (const auto& [first, count] : visibleRuns[b]) {
      drawCounts.push_back(count);
      drawOffsets.push_back(reinterpret_cast<const void*>(static_cast<std::size_t>(first) * 4));
      stats.triangles += static_cast<std::size_t>(count) / 3;
    }
    glMultiDrawElements(GL_TRIANGLES, drawCounts.data(), GL_UNSIGNED_INT, drawOffsets.data(),
                        static_cast<GLsizei>(drawCounts.size()));
    ++stats.drawCalls;
  }

  /// The 3D scene of one view into `rect`: level, player, ground, sky.
  void drawScene(const View& v, const PixelRect& rect, const Frame& frame, bool showPlayer,
                 bool prepass) {
    const Environment& env = frame.environment;
    setViewport(rect);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);

    beginView(v, env);
    const Grid* levelGrid = env.grid.onLevel ? &env.grid : nullptr;
    cullLevel(viewProj, eye);
    // The player first: the view's nearest object as a rule, so the early depth test
    // skips the shading of the level behind it.
    if (showPlayer) drawPlayer(frame.player);
    if (prepass && !scene.batches().empty()) {
      // Level depth first, so each level pixel is shaded once, and the ground and
      // the sky are rejected early where the level covers them. Not the cut-outs: their
      // holes would block what lies behind them; they write their own depth below.
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      useSurface(kDepthOnly);
      for (std::size_t b = 0; b < scene.batches().size(); ++b) {
        if (!scene.batches()[b].alphaTest) drawLevelBatch(b);
      }
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthMask(GL_FALSE);
    }
    // LEQUAL: where level surfaces tie in depth the last one drawn wins, with or
    // without the pre-pass, so both give the same pixels.
    glDepthFunc(GL_LEQUAL);
    for (std::size_t i = 0; i < scene.batches().size(); ++i) {
      const detail::MaterialBatch& b = scene.batches()[i];
      if (visibleRuns[i].empty()) continue;
      const bool textured = b.textureIndex >= 0;
      useSurface(textured ? kLevel | kTexture | (b.alphaTest ? kAlphaTest : 0u) : kLevel,
                 levelGrid);
      glUniform4f(su->baseColor, 1.0f, 1.0f, 1.0f, 1.0f);  // the vertices carry the material's
      if (textured) {
        glBindTexture(GL_TEXTURE_2D, scene.textures()[static_cast<std::size_t>(b.textureIndex)]);
      }
      if (prepass && b.alphaTest) glDepthMask(GL_TRUE);  // not in the pre-pass: its own depth
      drawLevelBatch(i);
      if (prepass && b.alphaTest) glDepthMask(GL_FALSE);
    }
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    if (env.ground.enabled && env.ground.radius > 0.0f) {
      useSurface(kModel, &env.grid);
      setModel(detail::groundDiscModel(eye, env.ground.height, env.ground.radius));
      setColor(env.ground.color);
      // Coplanar level floors win over the ground.
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.0f, 4.0f);
      glBindVertexArray(ground.vao);
      drawCall(GL_TRIANGLES, ground.indexCount, true, 3);
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    // Sky last, on the far plane: shaded only where nothing else is.
    Eigen::Matrix4f rotation = Eigen::Matrix4f::Identity();
    rotation.topLeftCorner<3, 3>() = v.view.topLeftCorner<3, 3>();
    const Eigen::Matrix4f viewProjRot = v.projection * rotation;
    sky.use();
    glUniformMatrix4fv(skyViewProjRot, 1, GL_FALSE, viewProjRot.data());
    glUniform3fv(skyZenith, 1, env.sky.zenithColor.data());
    glUniform3fv(skyHorizon, 1, env.sky.horizonColor.data());
    glUniform3fv(skyNadir, 1, env.sky.nadirColor.data());
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    // With the ground on, the sky below -3 degrees is hidden: leave it out, so the
    // sky costs nothing where the ground is (uncovered pixels keep the clear colour,
    // the horizon colour, which is what the fog gives there too).
    const StaticMesh& dome = env.ground.enabled ? skyDome : fullSkyDome;
    glBindVertexArray(dome.vao);
    drawCall(GL_TRIANGLES, dome.indexCount, true, 3);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }

  /// Debug primitives in the director's view; hidden parts faded.
  void drawDebug(const View& v, const PixelRect& rect, const Frame& frame) {
    const DebugPrimitives& debug = frame.director.debug;
    lineScratch.clear();
    boxScratch.clear();
    stats.debugSegments = detail::appendDebugSegments(debug, lineScratch);
    detail::appendSolidBoxes(debug, boxScratch);
    if (lineScratch.empty() && boxScratch.empty()) return;

    beginView(v, frame.environment);
    if (!boxScratch.empty()) {
      boxes.upload(boxScratch.data(), boxScratch.size() * sizeof(detail::ColoredSurfaceVertex));
    }
    if (!lineScratch.empty()) {
      lines.upload(lineScratch.data(), lineScratch.size() * sizeof(detail::LineVertex));
    }
    setViewport(rect);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
    const float hidden = std::clamp(debug.hiddenAlpha, 0.0f, 1.0f);
    for (int pass = 0; pass < 2; ++pass) {
      const bool hiddenPass = pass == 0;
      if (hiddenPass && hidden <= 0.0f) continue;
      const float alphaScale = hiddenPass ? hidden : 1.0f;
      glDepthFunc(hiddenPass ? GL_GREATER : GL_LEQUAL);
      if (!boxScratch.empty()) {
        useSurface(kVertexColor);
        glUniform4f(su->baseColor, 1.0f, 1.0f, 1.0f, 1.0f);
        glUniform1f(su->alphaScale, alphaScale);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        boxes.bind();
        drawCall(GL_TRIANGLES, static_cast<GLsizei>(boxScratch.size()), false, 3);
        glDisable(GL_CULL_FACE);
      }
      if (!lineScratch.empty()) {
        line.use();
        glUniformMatrix4fv(lineViewProj, 1, GL_FALSE, viewProj.data());
        glUniform2f(lineViewportSize, static_cast<float>(rect.width),
                    static_cast<float>(rect.height));
        glUniform1f(lineHalfWidth, 0.5f * std::max(debug.lineWidth, 1.0f));
        glUniform1f(lineAlphaScale, alphaScale);
        lines.bind();
        drawCall(GL_LINES, static_cast<GLsizei>(lineScratch.size()), false, 1);
      }
    }
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  /// Screen-space triangles in screenScratch over the whole framebuffer, blended in
  /// display space (their colours are sRGB-encoded already, as the framebuffer's are).
  void drawScreen() {
    if (screenScratch.empty()) return;
    setViewport({0, 0, width, height});
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // alpha stays 1
    screen.use();
    glUniform2f(screenSize, static_cast<float>(width), static_cast<float>(height));
    overlay.upload(screenScratch.data(), screenScratch.size() * sizeof(detail::ScreenVertex));
    overlay.bind();
    drawCall(GL_TRIANGLES, static_cast<GLsizei>(screenScratch.size()), false, 3);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
  }

  /// The director's picture with its border around it.
  PixelRect directorOuterRect(const DirectorView& director) const {
    const PixelRect rect = directorViewport(director, width, height);
    const int border = std::max(0, director.borderWidth);
    return {rect.x - border, rect.y - border, rect.width + 2 * border, rect.height + 2 * border};
  }

  void draw(const Frame& frame) {
    stats = {};
    const PixelRect full{0, 0, width, height};
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    setViewport(full);
    // The framebuffer holds encoded values (see shaders.cpp): so do the clear colours.
    const Eigen::Vector3f clear = detail::srgbEncode(frame.environment.sky.horizonColor);
    glClearColor(clear[0], clear[1], clear[2], 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    const PlayerGlyph& player = frame.player;
    const PixelRect mainRect = frame.main.viewport.empty() ? full : frame.main.viewport;
    const DirectorView& director = frame.director;
    if (director.enabled) {
      // The director's picture and border overwrite the main view there: depth 0 under them
      // lets llvmpipe's early depth test skip shading those pixels (callgrind: -5.7 M, -2 %, of
      // a 720p tour frame with the overlay).
      glEnable(GL_SCISSOR_TEST);
      setScissor(directorOuterRect(director));
      glClearDepth(0.0);
      glClear(GL_DEPTH_BUFFER_BIT);
      glClearDepth(1.0);
      glDisable(GL_SCISSOR_TEST);
    }
    drawScene(frame.main, mainRect, frame, player.visible && player.inMainView,
              settings.depthPrepass);

    if (director.enabled) {
      const PixelRect rect = directorViewport(director, width, height);
      glEnable(GL_SCISSOR_TEST);
      setScissor(directorOuterRect(director));
      const Eigen::Vector4f& bc = director.borderColor;
      const Eigen::Vector3f edge = detail::srgbEncode(Eigen::Vector3f(bc.head<3>()));
      glClearColor(edge[0], edge[1], edge[2], 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      if (!director.redraw && directorPicture.holds(rect)) {
        directorPicture.show(rect, height);
      } else {
        setScissor(rect);
        glClear(GL_DEPTH_BUFFER_BIT);
        // No pre-pass in the small picture: its shading is cheap, its vertices are not.
        drawScene(director.view, rect, frame, player.visible && director.showPlayer, false);
        drawDebug(director.view, rect, frame);
        directorPicture.keep(rect, height);  // before the title, which is drawn every frame
        stats.directorDrawn = true;
      }
      setScissor(rect);
      if (!director.title.empty()) {
        screenScratch.clear();
        const int s = std::max(1, (layoutHud(frame.hud, width, height).scale + 1) / 2);
        const PixelRect box{rect.x, rect.y, fontTextWidth(director.title) * s + 3 * s,
                            (kFontInkUnits + 3) * s};
        detail::appendRect(box, Eigen::Vector4f(0.0f, 0.0f, 0.0f, 0.55f), screenScratch);
        stats.hudQuads += detail::appendText(director.title, rect.x + 2 * s, rect.y + 2 * s, s, bc,
                                             screenScratch);
        drawScreen();
      }
      glDisable(GL_SCISSOR_TEST);
    }

    screenScratch.clear();
    stats.hudQuads += detail::appendHud(frame.hud, width, height, screenScratch);
    drawScreen();
    glBindVertexArray(0);
    glUseProgram(0);
  }
};

Renderer::Renderer(Backend& backend, const RendererSettings& settings) : backend_(backend) {
  backend_.makeCurrent();
  impl_ = std::make_unique<Impl>(backend.width(), backend.height(), settings);
  if (glGetError() != GL_NO_ERROR) throw BackendError("GL error while creating the renderer");
}

Renderer::~Renderer() {
  try {
    backend_.makeCurrent();
  } catch (const BackendError&) {
    impl_->abandonGl();  // the backend was shut down first
  }
  impl_.reset();
}

void Renderer::upload(const SceneData& scene) {
  detail::validateScene(scene);
  backend_.makeCurrent();
  impl_->scene.upload(scene);
}

namespace {

void requireSoundPlayer(const PlayerGlyph& player) {
  requireFinite(player.feetPosition.allFinite() && std::isfinite(player.yawDeg) &&
                    std::isfinite(player.radius) && std::isfinite(player.height),
                "player");
  if (!(player.radius > 0.0f)) {
    throw std::invalid_argument("Frame: player.radius must be > 0 metres");
  }
}

}  // namespace

void Renderer::draw(const Frame& frame) {
  requireFinite(frame.main.view.allFinite(), "main.view");
  requireFinite(frame.main.projection.allFinite(), "main.projection");
  if (frame.player.visible) requireSoundPlayer(frame.player);
  if (frame.director.enabled) {
    requireFinite(frame.director.view.view.allFinite(), "director.view.view");
    requireFinite(frame.director.view.projection.allFinite(), "director.view.projection");
  }
  backend_.makeCurrent();
  impl_->draw(frame);
}

void Renderer::render(const Frame& frame, Image& out) {
  draw(frame);
  backend_.readPixels(out);
}

PlayerCoverage Renderer::playerCoverage(const Frame& frame, Image* mask) {
  requireFinite(frame.main.view.allFinite(), "main.view");
  requireFinite(frame.main.projection.allFinite(), "main.projection");
  requireSoundPlayer(frame.player);
  backend_.makeCurrent();
  if (!impl_->coverage) impl_->coverage = std::make_unique<detail::CoveragePass>();
  const PixelRect full{0, 0, backend_.width(), backend_.height()};
  const PixelRect rect = frame.main.viewport.empty() ? full : frame.main.viewport;
  const PlayerCoverage c = impl_->coverage->count(impl_->scene, frame.main, rect, frame.player,
                                                  backend_.height(), mask != nullptr);
  if (mask) backend_.readPixels(*mask);
  return c;
}

std::size_t Renderer::sceneTriangles() const { return impl_->scene.triangles(); }

const RenderStats& Renderer::stats() const { return impl_->stats; }

}  // namespace gamecam::render
