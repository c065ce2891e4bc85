// GpuScene: SceneData validation, per-material merging and upload.
#include "gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include <gamecam/render/renderer.h>

#include "alpha_cutout.h"
#include "vertex_formats.h"

namespace gamecam::render::detail {
namespace {

std::string meshLabel(const SceneData& scene, std::size_t i) {
  return "SceneData mesh #" + std::to_string(i) + " '" + scene.meshes[i].name + "'";
}

GLuint uploadTexture(const Image& image) {
  // Rows are stored top first; uv (0, 0) is the image's bottom-left corner (OpenGL's
  // and assimp's default convention), so the bottom row goes first.
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 4;
  std::vector<std::uint8_t> flipped(image.rgba.size());
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(flipped.data() + rowBytes * static_cast<std::size_t>(y),
                image.rgba.data() + rowBytes * static_cast<std::size_t>(image.height - 1 - y),
                rowBytes);
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image.width, image.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, flipped.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

/// Reorders `indices` so the triangles of each cell of a horizontal grid are
/// contiguous (cells in row order, triangles in their original order), and
/// describes each cell's run and bounds.
void groupIntoChunks(const std::vector<ColoredSurfaceVertex>& vertices,
                     std::vector<std::uint32_t>& indices, std::vector<Chunk>& chunks) {
  const std::size_t triangles = indices.size() / 3;
  auto position = [&](std::uint32_t i) {
    return Eigen::Vector3f(vertices[i].position[0], vertices[i].position[1],
                           vertices[i].position[2]);
  };
  Eigen::Vector3f lo = position(indices[0]), hi = lo;
  for (std::uint32_t i : indices) {
    lo = lo.cwiseMin(position(i));
    hi = hi.cwiseMax(position(i));
  }
  const int cells = std::max(
      1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(triangles) / kChunkTriangles))));
  const float sx = hi.x() > lo.x() ? static_cast<float>(cells) / (hi.x() - lo.x()) : 0.0f;
  const float sz = hi.z() > lo.z() ? static_cast<float>(cells) / (hi.z() - lo.z()) : 0.0f;
  std::vector<int> cellOf(triangles);
  std::vector<std::size_t> perCell(static_cast<std::size_t>(cells * cells) + 1, 0);
  for (std::size_t t = 0; t < triangles; ++t) {
    const Eigen::Vector3f c =
        (position(indices[3 * t]) + position(indices[3 * t + 1]) + position(indices[3 * t + 2])) /
        3.0f;
    const int cx = std::clamp(static_cast<int>((c.x() - lo.x()) * sx), 0, cells - 1);
    const int cz = std::clamp(static_cast<int>((c.z() - lo.z()) * sz), 0, cells - 1);
    cellOf[t] = cz * cells + cx;
    ++perCell[static_cast<std::size_t>(cellOf[t]) + 1];
  }
  for (std::size_t k = 1; k < perCell.size(); ++k) perCell[k] += perCell[k - 1];
  std::vector<std::uint32_t> sorted(indices.size());
  std::vector<std::size_t> next(perCell.begin(), perCell.end() - 1);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::size_t slot = next[static_cast<std::size_t>(cellOf[t])]++;
    for (int k = 0; k < 3; ++k) sorted[3 * slot + k] = indices[3 * t + k];
  }
  indices.swap(sorted);
  for (int cell = 0; cell < cells * cells; ++cell) {
    const std::size_t first = perCell[static_cast<std::size_t>(cell)];
    const std::size_t end = perCell[static_cast<std::size_t>(cell) + 1];
    if (first == end) continue;
    Chunk chunk;
    chunk.firstIndex = static_cast<GLsizei>(3 * first);
    chunk.indexCount = static_cast<GLsizei>(3 * (end - first));
    chunk.boundsMin = chunk.boundsMax = position(indices[3 * first]);
    for (std::size_t k = 3 * first; k < 3 * end; ++k) {
      chunk.boundsMin = chunk.boundsMin.cwiseMin(position(indices[k]));
      chunk.boundsMax = chunk.boundsMax.cwiseMax(position(indices[k]));
    }
    chunks.push_back(chunk);
  }
}

}  // namespace

void validateScene(const SceneData& scene) {
  for (std::size_t t = 0; t < scene.textures.size(); ++t) {
    const Image& img = scene.textures[t];
    const std::size_t expected = static_cast<std::size_t>(img.width > 0 ? img.width : 0) *
                                 static_cast<std::size_t>(img.height > 0 ? img.height : 0) * 4;
    if (img.width <= 0 || img.height <= 0 || img.rgba.size() != expected) {
      throw SceneDataError("SceneData texture #" + std::to_string(t) + " is " +
                           std::to_string(img.width) + "x" + std::to_string(img.height) + " with " +
                           std::to_string(img.rgba.size()) + " bytes; expected " +
                           std::to_string(expected) + " RGBA8 bytes and a positive size");
    }
  }
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const Material& mat = scene.materials[m];
    if (mat.textureIndex < -1 || mat.textureIndex >= static_cast<int>(scene.textures.size())) {
      throw SceneDataError("SceneData material #" + std::to_string(m) + " '" + mat.name +
                           "': textureIndex " + std::to_string(mat.textureIndex) +
                           " is out of range (" + std::to_string(scene.textures.size()) +
                           " textures; -1 means none)");
    }
    if (!mat.baseColor.allFinite()) {
      throw SceneDataError("SceneData material #" + std::to_string(m) + " '" + mat.name +
                           "': baseColor is not finite");
    }
  }
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const MeshData& mesh = scene.meshes[i];
    const std::size_t n = mesh.positions.size();
    if (mesh.materialIndex < 0 || mesh.materialIndex >= static_cast<int>(scene.materials.size())) {
      throw SceneDataError(meshLabel(scene, i) + ": materialIndex " +
                           std::to_string(mesh.materialIndex) + " is out of range (" +
                           std::to_string(scene.materials.size()) + " materials)");
    }
    if (mesh.normals.size() != n) {
      throw SceneDataError(meshLabel(scene, i) + ": " + std::to_string(mesh.normals.size()) +
                           " normals for " + std::to_string(n) + " positions");
    }
    if (!mesh.uvs.empty() && mesh.uvs.size() != n) {
      throw SceneDataError(meshLabel(scene, i) + ": " + std::to_string(mesh.uvs.size()) +
                           " uvs for " + std::to_string(n) + " positions (use none or one each)");
    }
    if (mesh.indices.size() % 3 != 0) {
      throw SceneDataError(meshLabel(scene, i) + ": " + std::to_string(mesh.indices.size()) +
                           " indices is not a multiple of 3");
    }
    for (std::size_t k = 0; k < mesh.indices.size(); ++k) {
      if (mesh.indices[k] >= n) {
        throw SceneDataError(meshLabel(scene, i) + ": indices[" + std::to_string(k) +
                             "] = " + std::to_string(mesh.indices[k]) + " but there are " +
                             std::to_string(n) + " positions");
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (!mesh.positions[k].allFinite() || !mesh.normals[k].allFinite()) {
        throw SceneDataError(meshLabel(scene, i) + ": position or normal #" + std::to_string(k) +
                             " is not finite");
      }
    }
  }
}

void GpuScene::upload(const SceneData& scene) {
  validateScene(scene);
  clear();
  for (const Image& img : scene.textures) textures_.push_back(uploadTexture(img));
  // One batch per texture, untextured first; materials and meshes in scene order.
  for (int texture = -1; texture < static_cast<int>(scene.textures.size()); ++texture) {
    std::vector<ColoredSurfaceVertex> vertices;
    std::vector<std::uint32_t> indices;
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
      const Material& material = scene.materials[m];
      if (material.textureIndex != texture) continue;
      const Eigen::Vector4f& c = material.baseColor;
      for (const MeshData& mesh : scene.meshes) {
        if (mesh.materialIndex != static_cast<int>(m) || mesh.indices.empty()) continue;
        const auto base = static_cast<std::uint32_t>(vertices.size());
        for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
          const Eigen::Vector3f& p = mesh.positions[k];
          const Eigen::Vector3f& nrm = mesh.normals[k];
          const Eigen::Vector2f uv = mesh.uvs.empty() ? Eigen::Vector2f::Zero() : mesh.uvs[k];
          vertices.push_back({{p.x(), p.y(), p.z()},
                              {nrm.x(), nrm.y(), nrm.z()},
                              {uv.x(), uv.y()},
                              {c[0], c[1], c[2], c[3]}});
        }
        for (std::uint32_t idx : mesh.indices) indices.push_back(base + idx);
      }
    }
    if (indices.empty()) continue;
    MaterialBatch b;
    groupIntoChunks(vertices, indices, b.chunks);
    b.textureIndex = texture;
    b.alphaTest = texture >= 0 && isAlphaCutout(scene.textures[static_cast<std::size_t>(texture)]);
    b.indexCount = static_cast<GLsizei>(indices.size());
    glGenVertexArrays(1, &b.vao);
    glGenBuffers(1, &b.vbo);
    glGenBuffers(1, &b.ibo);
    glBindVertexArray(b.vao);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(vertices.size() * sizeof(ColoredSurfaceVertex)),
                 vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    const GLsizei stride = sizeof(ColoredSurfaceVertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(ColoredSurfaceVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(ColoredSurfaceVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(ColoredSurfaceVertex, uv)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(ColoredSurfaceVertex, color)));
    glBindVertexArray(0);
    triangles_ += indices.size() / 3;
    batches_.push_back(b);
  }
}

void GpuScene::clear() {
  for (MaterialBatch& b : batches_) {
    glDeleteVertexArrays(1, &b.vao);
    glDeleteBuffers(1, &b.vbo);
    glDeleteBuffers(1, &b.ibo);
  }
  batches_.clear();
  if (!textures_.empty()) {
    glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
  }
  textures_.clear();
  triangles_ = 0;
}

}  // namespace gamecam::render::detail
