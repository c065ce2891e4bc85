// Level bounds: the scene's instanced triangles counted without building anything.
#include <vector>

#include <assimp/scene.h>

#include <gamecam/game/level_bounds.h>
#include <gamecam/game/level_error.h>

namespace gamecam::game {

namespace {

std::uint64_t MeshTriangles(const aiMesh& mesh) {
  std::uint64_t triangles = 0;
  if (!mesh.mFaces) return 0;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const unsigned n = mesh.mFaces[f].mNumIndices;
    if (n >= 3) triangles += n - 2;
  }
  return triangles;
}

}  // namespace

std::uint64_t CountLevelTriangles(const aiScene& scene, std::uint64_t stopAbove) {
  if (!scene.mRootNode || !scene.mMeshes) return 0;
  // Each mesh's faces once, then the nodes (iteratively: no recursion however deep).
  std::vector<std::uint64_t> perMesh(scene.mNumMeshes);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    perMesh[m] = scene.mMeshes[m] ? MeshTriangles(*scene.mMeshes[m]) : 0;
  }
  std::uint64_t total = 0;
  std::vector<const aiNode*> pending{scene.mRootNode};
  while (!pending.empty() && total <= stopAbove) {
    const aiNode* node = pending.back();
    pending.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes && node->mMeshes; ++i) {
      if (node->mMeshes[i] < scene.mNumMeshes) total += perMesh[node->mMeshes[i]];
    }
    for (unsigned c = 0; c < node->mNumChildren && node->mChildren; ++c) {
      if (node->mChildren[c]) pending.push_back(node->mChildren[c]);
    }
  }
  return total;
}

void CheckLevelBounds(const aiScene& scene, const std::string& path) {
  const std::uint64_t triangles = CountLevelTriangles(scene);
  if (triangles > kMaxLevelTriangles) {
    throw LevelError(path + ": the level has at least " + std::to_string(triangles) +
                     " triangles (each mesh counted once per node placing it), more than the " +
                     std::to_string(kMaxLevelTriangles) +
                     " gamecam loads; simplify the level (decimate it, or drop detail the "
                     "camera never sees) or split it");
  }
}

}  // namespace gamecam::game
