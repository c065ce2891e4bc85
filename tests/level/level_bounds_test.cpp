// Tests of the level bounds: triangles counted per node instance on assimp's scene, the
// documented bound accepted, one triangle more refused by LoadLevel before anything is built.
#include <filesystem>
#include <memory>
#include <random>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <gamecam/game/level_bounds.h>
#include <gamecam/game/level_loader.h>

#include "instanced_gltf.h"

namespace gamecam::game {
namespace {

// A fresh folder under the system temp folder, removed on destruction.
class TempFolder {
 public:
  TempFolder() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("gamecam_level_bounds_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A mesh with faces of the given sizes (indices all 0: only the counts matter here).
aiMesh* MeshWithFaces(std::initializer_list<unsigned> sizes) {
  auto* mesh = new aiMesh;
  mesh->mNumFaces = static_cast<unsigned>(sizes.size());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  unsigned f = 0;
  for (const unsigned n : sizes) {
    mesh->mFaces[f].mNumIndices = n;
    mesh->mFaces[f].mIndices = new unsigned[n]();
    ++f;
  }
  return mesh;
}

aiNode* NodeWithMeshes(std::initializer_list<unsigned> meshes) {
  auto* node = new aiNode;
  node->mNumMeshes = static_cast<unsigned>(meshes.size());
  node->mMeshes = new unsigned[node->mNumMeshes];
  unsigned i = 0;
  for (const unsigned m : meshes) node->mMeshes[i++] = m;
  return node;
}

// root (mesh 0) -> child (mesh 0, mesh 1, mesh 7 which does not exist) -> grandchild (mesh 1).
std::unique_ptr<aiScene> HandMadeScene() {
  auto scene = std::make_unique<aiScene>();
  scene->mNumMeshes = 2;
  scene->mMeshes = new aiMesh*[2];
  scene->mMeshes[0] = MeshWithFaces({3, 4, 2, 1});  // 1 + 2 triangles; a line and a point
  scene->mMeshes[1] = MeshWithFaces({5});           // a pentagon: 3 triangles
  scene->mRootNode = NodeWithMeshes({0});
  aiNode* child = NodeWithMeshes({0, 1, 7});
  child->addChildren(1, std::vector<aiNode*>{NodeWithMeshes({1})}.data());
  scene->mRootNode->addChildren(1, &child);
  return scene;
}

TEST(LevelBounds, CountsEveryNodesMeshesPolygonsAsTheirTriangles) {
  const auto scene = HandMadeScene();
  // root 3, child 3 + 3 (+ the missing mesh: nothing), grandchild 3.
  EXPECT_EQ(CountLevelTriangles(*scene), 12u);
  // Stops once past the limit: the root's 3 pass 2, the rest is not visited.
  EXPECT_EQ(CountLevelTriangles(*scene, 2), 3u);
  EXPECT_NO_THROW(CheckLevelBounds(*scene, "hand.gltf"));
}

TEST(LevelBounds, AnEmptySceneHasNoTriangles) {
  const aiScene scene;
  EXPECT_EQ(CountLevelTriangles(scene), 0u);
}

// Imports `path` as LoadLevel does and counts.
std::uint64_t ImportedTriangles(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  if (!scene) return 0;
  EXPECT_NO_THROW(CheckLevelBounds(*scene, path));
  return CountLevelTriangles(*scene);
}

TEST(LevelBounds, TheDocumentedBoundIsAccepted) {
  TempFolder dir;
  ASSERT_EQ(kMaxLevelTriangles % 1000, 0u);
  const auto path = test::WriteInstancedGltf(dir.path(), 1000,
                                             static_cast<std::uint32_t>(kMaxLevelTriangles / 1000));
  EXPECT_EQ(ImportedTriangles(path.string()), kMaxLevelTriangles);
}

TEST(LevelBounds, LoadLevelRefusesOneMeshMoreBeforeBuildingIt) {
  TempFolder dir;
  const auto path = test::WriteInstancedGltf(
      dir.path(), 1000, static_cast<std::uint32_t>(kMaxLevelTriangles / 1000) + 1);
  try {
    LoadLevel(path.string());
    FAIL() << "a level of " << kMaxLevelTriangles + 1000 << " triangles loaded";
  } catch (const LevelError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() +
                  ": the level has at least 2001000 triangles (each mesh counted once per node "
                  "placing it), more than the 2000000 gamecam loads; simplify the level "
                  "(decimate it, or drop detail the camera never sees) or split it")
        << e.what();
  }
}

TEST(LevelBounds, ASmallInstancedLevelLoadsWithEveryInstance) {
  TempFolder dir;
  const auto path = test::WriteInstancedGltf(dir.path(), 10, 3);
  const render::SceneData scene = LoadLevel(path.string());
  std::size_t triangles = 0;
  for (const auto& mesh : scene.meshes) triangles += mesh.indices.size() / 3;
  EXPECT_EQ(triangles, 30u);
}

}  // namespace
}  // namespace gamecam::game
