// Render-ready scene data: meshes, materials and textures in world space
// (metres, +Y up), produced by the level loader and consumed by the renderer.
// Plain data, no GL: the game and its tests use it without a GL context.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gamecam::render {

/// An RGBA8 image, rows top to bottom, 4 bytes per pixel.
struct Image {
  int width = 0;                   ///< pixels
  int height = 0;                  ///< pixels
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes
  std::string source;              ///< a file path, or "*N" for the model's N-th embedded image
};

/// A surface's look: a base colour, optionally modulated by a texture.
struct Material {
  std::string name;
  Eigen::Vector4f baseColor{1.0f, 1.0f, 1.0f, 1.0f};  ///< linear RGBA in [0, 1]
  int textureIndex = -1;                              ///< into SceneData::textures, -1: none
};

/// One triangle mesh, already transformed to world space.
struct MeshData {
  std::string name;
  std::vector<Eigen::Vector3f> positions;  ///< metres, world space
  std::vector<Eigen::Vector3f> normals;    ///< unit length, same count as positions
  std::vector<Eigen::Vector2f> uvs;        ///< empty, or same count as positions
  std::vector<std::uint32_t> indices;      ///< 3 per triangle, each < positions.size()
  int materialIndex = 0;                   ///< into SceneData::materials
};

/// Everything static the renderer draws for a level.
struct SceneData {
  std::vector<MeshData> meshes;
  std::vector<Material> materials;
  std::vector<Image> textures;
  Eigen::Vector3f boundsMin{0, 0, 0};  ///< metres, axis-aligned bounds of all meshes
  Eigen::Vector3f boundsMax{0, 0, 0};  ///< metres
  std::string source;  ///< the file the scene was loaded from; empty when built in code

  std::size_t triangleCount() const {
    std::size_t n = 0;
    for (const auto& m : meshes) n += m.indices.size() / 3;
    return n;
  }
};

}  // namespace gamecam::render
