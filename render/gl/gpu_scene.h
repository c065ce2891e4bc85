// The uploaded level: one static VAO/VBO/IBO per texture (all untextured
// materials share one) and the textures (private to gamecam_render).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <glad/gl.h>

#include <gamecam/render/scene_data.h>

namespace gamecam::render::detail {

/// A run of one batch's index buffer whose triangles lie in one cell of a
/// horizontal grid over the scene, with their bounds, for frustum culling.
struct Chunk {
  GLsizei firstIndex = 0;
  GLsizei indexCount = 0;
  Eigen::Vector3f boundsMin{0.0f, 0.0f, 0.0f};  ///< metres
  Eigen::Vector3f boundsMax{0.0f, 0.0f, 0.0f};  ///< metres
};

/// Every mesh of the materials that share one texture (or have none), merged
/// into one vertex and index buffer whose triangles are grouped by chunk (each
/// chunk keeps the scene's triangle order, materials in scene order). Vertices
/// are ColoredSurfaceVertex carrying their material's base colour, so the whole
/// batch is one draw call and its chunks can be drawn nearest first across
/// materials.
struct MaterialBatch {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  GLsizei indexCount = 0;
  std::vector<Chunk> chunks;  ///< cover [0, indexCount) in order
  int textureIndex = -1;      ///< into GpuScene's textures, -1: none
  /// Its texture is a cut-out (isAlphaCutout): drawn with the alpha test, after the depth
  /// pre-pass and writing depth itself, so what its holes show stays visible.
  bool alphaTest = false;
};

/// Triangles a chunk aims for: small enough to cull usefully, large enough to
/// keep draw calls few.
constexpr std::size_t kChunkTriangles = 512;

/// Throws SceneDataError naming the first inconsistency in `scene`.
void validateScene(const SceneData& scene);

/// A SceneData on the GPU. Needs its context current; free before the context goes.
class GpuScene {
 public:
  GpuScene() = default;
  ~GpuScene() { clear(); }
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;

  /// Validates and uploads; replaces what was there.
  void upload(const SceneData& scene);
  void clear();
  /// Forgets everything without GL calls (the context is gone with the objects).
  void abandon() {
    batches_.clear();
    textures_.clear();
    triangles_ = 0;
  }

  const std::vector<MaterialBatch>& batches() const { return batches_; }
  /// GL texture names, by SceneData texture index.
  const std::vector<GLuint>& textures() const { return textures_; }
  std::size_t triangles() const { return triangles_; }

 private:
  std::vector<MaterialBatch> batches_;
  std::vector<GLuint> textures_;
  std::size_t triangles_ = 0;
};

}  // namespace gamecam::render::detail
