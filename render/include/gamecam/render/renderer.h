// The scene renderer: uploads a level's SceneData once, then draws Frames the
// game hands over (scene, player, sky, grid, HUD, director's view) into a Backend.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>

#include <gamecam/render/backend.h>
#include <gamecam/render/frame.h>
#include <gamecam/render/player_coverage.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// Thrown by Renderer::upload() for inconsistent SceneData; the message names
/// the mesh (index and name), the field and the bad value.
class SceneDataError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Counts of the last draw(), for benchmarks and tests.
struct RenderStats {
  std::size_t drawCalls = 0;      ///< glDraw* calls
  std::size_t triangles = 0;      ///< triangles submitted (all views, overlay included)
  std::size_t hudQuads = 0;       ///< stb_easy_font quads
  std::size_t debugSegments = 0;  ///< debug line segments
  bool directorDrawn = false;     ///< the director's picture was drawn, not shown again
};

/// How the renderer works (not what it draws: that is the Frame).
struct RendererSettings {
  /// Lay down the level's depth first, so every visible level pixel is shaded
  /// once. Costs a second vertex and rasterisation pass of the level, which with
  /// this renderer's cheap fragment shading llvmpipe does not win back (measured
  /// by bench_render --prepass); the pixels are the same either way.
  bool depthPrepass = false;
  /// Skip the level's chunks (about 512 triangles each, grouped on a horizontal
  /// grid at upload) whose bounds lie outside a view's frustum. The pixels are the
  /// same either way.
  bool frustumCulling = true;
  /// Draw each material's visible chunks nearest first, so llvmpipe's early depth
  /// test skips shading what lies behind. Only where two surfaces tie exactly in
  /// depth can the pixel differ from chunk order (deterministic either way).
  bool frontToBack = true;
};

/// Draws Frames into `backend`'s framebuffer. Deterministic: the same SceneData
/// and Frame give bit-identical pixels on every run, process and backend (with
/// Mesa's llvmpipe): no time-based effects, every pixel written every frame. The one
/// thing kept from frame to frame is the director's picture, shown again where a Frame's
/// director.redraw is false.
///
/// Keeps GL objects in the backend's context and a reference to the backend: the
/// Backend object must outlive the Renderer (destroying the Renderer after
/// Backend::shutdown() is fine: it then makes no GL call). One thread.
class Renderer {
 public:
  /// Compiles the shaders in `backend`'s context. Throws BackendError if they fail.
  explicit Renderer(Backend& backend, const RendererSettings& settings = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Validates `scene` and uploads it: one static vertex and index buffer per
  /// material (meshes sharing a material are merged), textures with mipmaps
  /// (sRGB, sampled as encoded values). Replaces any previous scene. Throws SceneDataError.
  void upload(const SceneData& scene);

  /// Draws `frame` into the backend's framebuffer (read it with
  /// Backend::readPixels()). Throws std::invalid_argument for a bad Frame.
  void draw(const Frame& frame);

  /// draw(frame), then backend.readPixels(out).
  void render(const Frame& frame, Image& out);

  /// Counts the player's pixels in `frame`'s main view: its capsule against the level's depth
  /// and alone, on and off the picture (player_coverage.h). Draws the capsule whether or not
  /// frame.player is visible or in the main view (its feet, yaw, radius and height count), with
  /// occlusion queries into the backend's framebuffer at the main view's pixel size. Leaves the
  /// colour buffer as it was (call it after render(), or before draw()) unless `mask` is given:
  /// then `mask` receives the count's picture (the level dark grey, the visible capsule white,
  /// black elsewhere; the framebuffer keeps it). Throws std::invalid_argument for a bad Frame.
  PlayerCoverage playerCoverage(const Frame& frame, Image* mask = nullptr);

  /// Triangles of the uploaded scene.
  std::size_t sceneTriangles() const;

  /// What the last draw() submitted.
  const RenderStats& stats() const;

  Backend& backend() { return backend_; }

 private:
  struct Impl;
  Backend& backend_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gamecam::render
