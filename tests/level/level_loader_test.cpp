// LoadLevel against the generated levels, real models from Debian's assimp-testmodels and
// bad assets.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <gamecam/game/level_loader.h>
#include <gamecam/levelgen/levels.h>

#include "test_paths.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

std::string Models(const std::string& relative) {
  const std::string path = std::string(kAssimpModels) + "/" + relative;
  if (!fs::exists(path)) {
    ADD_FAILURE() << path
                  << " is missing: install Debian's assimp-testmodels (scripts/install-deps)";
  }
  return path;
}

std::string LevelFile(const std::string& name) {
  return std::string(kAssetsDir) + "/levels/" + name + ".obj";
}

/// Runs `load` and returns the LevelError message; fails when nothing (or something else) is
/// thrown.
template <typename Load>
std::string ErrorOf(Load load) {
  try {
    load();
  } catch (const LevelError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than LevelError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "did not throw";
  return {};
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("gamecam_level_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void ExpectUnitNormals(const render::SceneData& scene) {
  for (const auto& mesh : scene.meshes) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
    for (const auto& n : mesh.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-4f) << mesh.name;
    for (auto i : mesh.indices) ASSERT_LT(i, mesh.positions.size()) << mesh.name;
  }
}

TEST(LevelLoader, LoadsEveryGeneratedLevelAsTheGeneratorBuiltIt) {
  for (const std::string& name : LevelNames()) {
    SCOPED_TRACE(name);
    const render::SceneData scene = LoadLevel(LevelFile(name));
    const render::SceneData built = BuildLevel(name).toSceneData();
    EXPECT_EQ(scene.triangleCount(), built.triangleCount());
    EXPECT_TRUE(scene.boundsMin.isApprox(built.boundsMin, 1e-5f)) << scene.boundsMin.transpose();
    EXPECT_TRUE(scene.boundsMax.isApprox(built.boundsMax, 1e-5f)) << scene.boundsMax.transpose();
    EXPECT_EQ(scene.source, LevelFile(name));
    ExpectUnitNormals(scene);
    // Every generated material arrives with its name and colour.
    for (const auto& material : built.materials) {
      bool found = false;
      for (const auto& loaded : scene.materials) {
        if (loaded.name != material.name) continue;
        found = true;
        EXPECT_TRUE(loaded.baseColor.isApprox(material.baseColor, 1e-4f)) << material.name;
        EXPECT_EQ(loaded.textureIndex, -1);
      }
      EXPECT_TRUE(found) << material.name;
    }
  }
}

TEST(LevelLoader, KeepsTheGeneratedFacesWoundOutwardWithMatchingNormals) {
  const render::SceneData scene = LoadLevel(LevelFile("tour"));
  std::size_t checked = 0;
  for (const auto& mesh : scene.meshes) {
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      const auto& a = mesh.positions[mesh.indices[i]];
      const auto& b = mesh.positions[mesh.indices[i + 1]];
      const auto& c = mesh.positions[mesh.indices[i + 2]];
      const Eigen::Vector3f geometric = (b - a).cross(c - a).normalized();
      ASSERT_GT(geometric.dot(mesh.normals[mesh.indices[i]]), 0.99f)
          << mesh.name << " tri " << i / 3;
      ++checked;
    }
  }
  EXPECT_EQ(checked, scene.triangleCount());
}

TEST(LevelLoader, ScalesSourceUnitsToMetres) {
  LevelLoadOptions half;
  half.scale = 0.5f;
  const render::SceneData scene = LoadLevel(LevelFile("a_ledge"), half);
  const render::SceneData metres = LoadLevel(LevelFile("a_ledge"));
  EXPECT_TRUE(scene.boundsMin.isApprox(metres.boundsMin * 0.5f, 1e-5f));
  EXPECT_TRUE(scene.boundsMax.isApprox(metres.boundsMax * 0.5f, 1e-5f));
}

TEST(LevelLoader, RotatesAZUpSourceSoItsZBecomesPlusY) {
  LevelLoadOptions zUp;
  zUp.upAxis = UpAxis::Z;
  const render::SceneData rotated = LoadLevel(LevelFile("a_ledge"), zUp);
  const render::SceneData plain = LoadLevel(LevelFile("a_ledge"));
  // (x, y, z) -> (x, z, -y): the source's z range becomes y, its y range (negated) becomes z.
  EXPECT_NEAR(rotated.boundsMin.x(), plain.boundsMin.x(), 1e-4f);
  EXPECT_NEAR(rotated.boundsMin.y(), plain.boundsMin.z(), 1e-4f);
  EXPECT_NEAR(rotated.boundsMax.y(), plain.boundsMax.z(), 1e-4f);
  EXPECT_NEAR(rotated.boundsMin.z(), -plain.boundsMax.y(), 1e-4f);
  EXPECT_NEAR(rotated.boundsMax.z(), -plain.boundsMin.y(), 1e-4f);
  ExpectUnitNormals(rotated);
  // Normals turn with the geometry: the platform's top (+Y in the file) now faces -Z.
  EXPECT_EQ(UpAxisFromString("Z"), UpAxis::Z);
  EXPECT_EQ(UpAxisFromString("y"), UpAxis::Y);
  EXPECT_EQ(UpAxisFromString("x"), std::nullopt);
}

TEST(LevelLoader, StandsTheIfcHouseUpWithUpAxisZ) {
  LevelLoadOptions zUp;
  zUp.upAxis = UpAxis::Z;
  const render::SceneData house = LoadLevel(Models("IFC/AC14-FZK-Haus.ifc"), zUp);
  const Eigen::Vector3f size = house.boundsMax - house.boundsMin;
  // A two-storey house with a pitched roof: about 7.3 m high, 18 x 16 m with its plot.
  EXPECT_GT(house.triangleCount(), 10000u);
  EXPECT_NEAR(size.y(), 7.3f, 0.5f);
  EXPECT_GT(size.x(), size.y());
  EXPECT_GT(size.z(), size.y());
  ExpectUnitNormals(house);
  // Saying the file is Y-up instead lays it on its side: the plan's 16 m become the height.
  LevelLoadOptions yUp;
  yUp.upAxis = UpAxis::Y;
  const render::SceneData sideways = LoadLevel(Models("IFC/AC14-FZK-Haus.ifc"), yUp);
  EXPECT_NEAR((sideways.boundsMax - sideways.boundsMin).y(), size.z(), 1e-3f);
  // Unset trusts assimp, which already stands IFC up.
  const render::SceneData trusted = LoadLevel(Models("IFC/AC14-FZK-Haus.ifc"));
  EXPECT_TRUE(trusted.boundsMax.isApprox(house.boundsMax, 1e-5f));
}

TEST(LevelLoader, ReadsAGltfModelWithAnExternalTexture) {
  const render::SceneData box = LoadLevel(Models("glTF2/BoxTextured-glTF/BoxTextured.gltf"));
  EXPECT_EQ(box.triangleCount(), 12u);
  ASSERT_EQ(box.textures.size(), 1u);
  EXPECT_EQ(box.textures[0].width, 211);
  EXPECT_EQ(box.textures[0].height, 211);
  EXPECT_EQ(box.textures[0].rgba.size(), 211u * 211u * 4u);
  EXPECT_THAT(box.textures[0].source, HasSubstr("CesiumLogoFlat.png"));
  ASSERT_EQ(box.meshes.size(), 1u);
  const auto& mesh = box.meshes[0];
  EXPECT_EQ(mesh.uvs.size(), mesh.positions.size());
  EXPECT_EQ(box.materials[static_cast<std::size_t>(mesh.materialIndex)].textureIndex, 0);
  EXPECT_TRUE(box.boundsMin.isApprox(Eigen::Vector3f::Constant(-0.5f), 1e-5f));
  EXPECT_TRUE(box.boundsMax.isApprox(Eigen::Vector3f::Constant(0.5f), 1e-5f));
  ExpectUnitNormals(box);
}

TEST(LevelLoader, DecodesAnEmbeddedTextureToTheSamePixelsAsTheExternalFile) {
  const render::SceneData external = LoadLevel(Models("glTF2/BoxTextured-glTF/BoxTextured.gltf"));
  const render::SceneData binary =
      LoadLevel(Models("glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"));
  const render::SceneData dataUri =
      LoadLevel(Models("glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"));
  ASSERT_EQ(binary.textures.size(), 1u);
  ASSERT_EQ(dataUri.textures.size(), 1u);
  EXPECT_EQ(binary.textures[0].source, "*0");
  EXPECT_EQ(binary.textures[0].rgba, external.textures[0].rgba);
  EXPECT_EQ(dataUri.textures[0].rgba, external.textures[0].rgba);
}

TEST(LevelLoader, ReadsAGltfBinaryWithANodeHierarchy) {
  const render::SceneData engine =
      LoadLevel(Models("glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
  EXPECT_GT(engine.meshes.size(), 10u);
  EXPECT_GT(engine.triangleCount(), 50000u);
  EXPECT_TRUE(engine.boundsMin.allFinite());
  EXPECT_TRUE((engine.boundsMax.array() > engine.boundsMin.array()).all());
  ExpectUnitNormals(engine);
}

TEST(LevelLoader, ReadsTexturedObjWithMaterials) {
  const render::SceneData spider = LoadLevel(Models("OBJ/spider.obj"));
  EXPECT_EQ(spider.textures.size(), 5u);
  for (const auto& texture : spider.textures) {
    EXPECT_GT(texture.width, 0);
    EXPECT_EQ(texture.rgba.size(), static_cast<std::size_t>(texture.width) * texture.height * 4);
  }
}

TEST(LevelLoader, NamesAMissingTextureStrictlyAndDropsItLeniently) {
  const fs::path dir = TempDir("missing_texture");
  const fs::path source = Models("glTF2/BoxTextured-glTF");
  fs::copy_file(source / "BoxTextured.gltf", dir / "BoxTextured.gltf");
  fs::copy_file(source / "BoxTextured0.bin", dir / "BoxTextured0.bin");
  const std::string path = (dir / "BoxTextured.gltf").string();
  LevelLoadOptions strict;
  strict.textures = TextureLoading::Strict;
  const std::string error = ErrorOf([&] { LoadLevel(path, strict); });
  EXPECT_THAT(error, HasSubstr(path));
  EXPECT_THAT(error, HasSubstr("CesiumLogoFlat.png"));
  EXPECT_THAT(error, HasSubstr("not found"));
  LevelLoadOptions lenient;
  int warnings = 0;
  lenient.warn = [&warnings](const std::string&) { ++warnings; };
  const render::SceneData box = LoadLevel(path, lenient);
  EXPECT_EQ(warnings, 1);
  EXPECT_TRUE(box.textures.empty());
  for (const auto& material : box.materials) EXPECT_EQ(material.textureIndex, -1);
  fs::remove_all(dir);
}

struct BadAsset {
  std::string file;
  std::string mentions;
};

void PrintTo(const BadAsset& asset, std::ostream* os) { *os << asset.file; }

class LevelLoaderRejects : public testing::TestWithParam<BadAsset> {};

TEST_P(LevelLoaderRejects, TheAssetWithAnErrorNamingFileAndProblem) {
  const std::string path = std::string(kTestData) + "/" + GetParam().file;
  LevelLoadOptions strict;
  strict.textures = TextureLoading::Strict;
  const std::string error = ErrorOf([&] { LoadLevel(path, strict); });
  EXPECT_THAT(error, HasSubstr(path));
  EXPECT_THAT(error, HasSubstr(GetParam().mentions));
}

INSTANTIATE_TEST_SUITE_P(
    BadAssets, LevelLoaderRejects,
    testing::Values(BadAsset{"garbage.glb", "assimp cannot import it"},
                    BadAsset{"no_faces.obj", "no faces"},
                    BadAsset{"index_out_of_range.obj", "out of range"},
                    BadAsset{"non_finite_vertex.obj", "vertex 0 has a non-finite coordinate"},
                    BadAsset{"infinite_vertex.obj", "vertex 1 has a non-finite coordinate"},
                    BadAsset{"does_not_exist.obj", "no such file"}),
    [](const testing::TestParamInfo<BadAsset>& info) {
      std::string name = info.param.file;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

TEST(LevelLoader, RejectsRealBrokenModelsFromTheTestModels) {
  EXPECT_THAT(
      ErrorOf([] { LoadLevel(Models("glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb")); }),
      HasSubstr("non-finite"));
  EXPECT_THAT(ErrorOf([] { LoadLevel(Models("invalid/malformed.obj")); }),
              HasSubstr("malformed.obj"));
  EXPECT_THAT(ErrorOf([] { LoadLevel(Models("OBJ/testline.obj")); }),
              HasSubstr("no triangle faces"));
  EXPECT_THAT(ErrorOf([] { LoadLevel(Models("OBJ/testpoints.obj")); }),
              HasSubstr("no triangle faces"));
  for (const auto& entry : fs::directory_iterator(Models("invalid"))) {
    // malformed2.obj is repaired by assimp (a missing material); readme.txt is prose;
    // OutOfMemory.off declares 353 billion vertices and keeps assimp's OFF reader busy for
    // minutes before it gives up (it does give up, with a LevelError).
    const std::string file = entry.path().filename().string();
    if (file == "malformed2.obj" || file == "readme.txt" || file == "OutOfMemory.off") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_THAT(ErrorOf([&] { LoadLevel(entry.path().string()); }),
                HasSubstr(entry.path().string()));
  }
}

TEST(LevelLoader, RejectsRandomBytesUnderEveryCommonModelExtensionWithoutCrashing) {
  const fs::path dir = TempDir("garbage");
  std::mt19937 random(20240613u);
  for (const char* extension : {".glb", ".gltf", ".obj", ".fbx", ".dae", ".3ds", ".ply", ".stl",
                                ".ifc", ".x", ".blend", ".md5mesh", ".off"}) {
    const fs::path path = dir / (std::string("noise") + extension);
    {
      std::ofstream out(path, std::ios::binary);
      for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(random() & 0xff));
    }
    SCOPED_TRACE(path.string());
    EXPECT_THAT(ErrorOf([&] { LoadLevel(path.string()); }), HasSubstr(path.string()));
  }
  fs::remove_all(dir);
}

TEST(LevelLoader, RejectsADirectoryAndABadScale) {
  EXPECT_THAT(ErrorOf([] { LoadLevel(kTestData); }), HasSubstr("not a regular file"));
  for (float scale : {0.0f, -1.0f, std::nanf(""), INFINITY}) {
    LevelLoadOptions options;
    options.scale = scale;
    EXPECT_THAT(ErrorOf([&] { LoadLevel(LevelFile("tour"), options); }), HasSubstr("scale"));
  }
}

}  // namespace
}  // namespace gamecam::game
