// LoadLevel: assimp scene -> validated, world-space render::SceneData.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/commonMetaData.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <gamecam/game/level_bounds.h>
#include <gamecam/game/level_loader.h>

#include "ac3d_textures.h"
#include "texture_loader.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

// Node hierarchies deeper than this are treated as broken (assimp's own limit is far lower
// for sane files; this only guards against pathological inputs).
constexpr int kMaxNodeDepth = 1024;

bool Finite(const Eigen::Vector3f& v) { return v.allFinite(); }

/// assimp's importers share state between instances (ThreadSanitizer reports a race inside
/// DefaultIOSystem::Open when two threads import at once, as `gamecam random --jobs` does), so
/// imports run one at a time.
std::mutex& ImportMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string MeshLabel(const aiMesh& mesh, unsigned index) {
  std::string label = "mesh #" + std::to_string(index);
  if (mesh.mName.length > 0) label += " '" + std::string(mesh.mName.C_Str()) + "'";
  return label;
}

Eigen::Matrix4f ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4f e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

/// Rotation of -90 deg about +X: a Z-up frame to Y-up, (x, y, z) -> (x, z, -y); det = +1.
Eigen::Matrix3f ZUpToYUp() {
  Eigen::Matrix3f r;
  r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return r;
}

/// Whether assimp's importer for this scene's format already turns Z-up files to Y-up (its
/// root node carries the rotation): IFC and 3DS.
bool ImporterTurnsZUpToYUp(const aiScene& scene) {
  aiString format;
  if (!scene.mMetaData || !scene.mMetaData->Get(std::string(AI_METADATA_SOURCE_FORMAT), format))
    return false;
  const std::string name = format.C_Str();
  return name.find("(IFC)") != std::string::npos || name.find("3DS") != std::string::npos;
}

/// assimp's output -> world (+Y up, metres).
Eigen::Matrix4f SourceToWorld(const aiScene& scene, const LevelLoadOptions& options) {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  if (options.upAxis) {
    const bool fileIsZUp = *options.upAxis == UpAxis::Z;
    const bool assimpTurned = ImporterTurnsZUpToYUp(scene);
    if (fileIsZUp && !assimpTurned) rotation = ZUpToYUp();
    if (!fileIsZUp && assimpTurned) rotation = ZUpToYUp().transpose();  // undo assimp's turn
  }
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = rotation * options.scale;
  return m;
}

Eigen::Vector4f BaseColor(const aiMaterial& material) {
  aiColor4D c(1, 1, 1, 1);
  Eigen::Vector4f color(1, 1, 1, 1);
  if (material.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS) {
    color = {c.r, c.g, c.b, c.a};
  } else if (material.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
    color = {c.r, c.g, c.b, c.a};
    float opacity = 1.0f;
    if (material.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) color[3] = opacity;
  }
  for (int i = 0; i < 4; ++i) {
    color[i] = std::isfinite(color[i]) ? std::clamp(color[i], 0.0f, 1.0f) : 1.0f;
  }
  return color;
}

/// The base colour texture, else the diffuse one; empty when the material has none.
std::string TextureReference(const aiMaterial& material) {
  aiString path;
  for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
    if (material.GetTextureCount(type) > 0 && material.GetTexture(type, 0, &path) == AI_SUCCESS &&
        path.length > 0) {
      return path.C_Str();
    }
  }
  return {};
}

/// Where texture warnings go: the options' callback, else stderr.
std::function<void(const std::string&)> Warner(const LevelLoadOptions& options) {
  if (options.warn) return options.warn;
  return [](const std::string& message) { std::fprintf(stderr, "warning: %s\n", message.c_str()); };
}

class SceneConverter {
 public:
  SceneConverter(const std::string& path, const aiScene& scene, const LevelLoadOptions& options)
      : path_(path),
        scene_(scene),
        options_(options),
        textures_(scene, path, options.textures == TextureLoading::Strict, Warner(options)) {}

  render::SceneData convert() {
    render::SceneData out;
    out.source = path_;
    convertMaterials(out);
    visit(*scene_.mRootNode, SourceToWorld(scene_, options_), 0, out);
    if (out.meshes.empty()) {
      throw LevelError(path_ + ": the file has no triangle faces (" +
                       std::to_string(scene_.mNumMeshes) +
                       " meshes, none with triangles: only points, lines or nothing); export "
                       "the level's geometry as triangulated or polygon faces");
    }
    out.textures = std::move(textures_.textures());
    fillBounds(out);
    return out;
  }

 private:
  void convertMaterials(render::SceneData& out) {
    for (unsigned i = 0; i < scene_.mNumMaterials; ++i) {
      const aiMaterial& source = *scene_.mMaterials[i];
      render::Material material;
      material.name = source.GetName().C_Str();
      material.baseColor = BaseColor(source);
      const std::string reference =
          options_.textures == TextureLoading::Skip ? std::string() : TextureReference(source);
      if (!reference.empty()) {
        const std::string label =
            material.name.empty() ? "#" + std::to_string(i) : "'" + material.name + "'";
        material.textureIndex = textures_.load(reference, label);
      }
      out.materials.push_back(std::move(material));
    }
    if (out.materials.empty()) {
      render::Material fallback;
      fallback.name = "default";
      out.materials.push_back(fallback);
    }
  }

  void visit(const aiNode& node, const Eigen::Matrix4f& parent, int depth, render::SceneData& out) {
    if (depth > kMaxNodeDepth) {
      throw LevelError(path_ + ": node hierarchy deeper than " + std::to_string(kMaxNodeDepth) +
                       " levels (a cycle or a broken exporter); flatten the hierarchy");
    }
    const Eigen::Matrix4f transform = parent * ToEigen(node.mTransformation);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const unsigned meshIndex = node.mMeshes[i];
      if (meshIndex >= scene_.mNumMeshes) {
        throw LevelError(path_ + ": node '" + node.mName.C_Str() + "' references mesh #" +
                         std::to_string(meshIndex) + " but the file has only " +
                         std::to_string(scene_.mNumMeshes) + "; the file is corrupt, re-export it");
      }
      convertMesh(*scene_.mMeshes[meshIndex], meshIndex, node, transform, out);
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) {
      visit(*node.mChildren[i], transform, depth + 1, out);
    }
  }

  void convertMesh(const aiMesh& mesh, unsigned meshIndex, const aiNode& node,
                   const Eigen::Matrix4f& transform, render::SceneData& out) {
    const std::string label = MeshLabel(mesh, meshIndex);
    render::MeshData data;
    data.name = mesh.mName.length > 0 ? mesh.mName.C_Str() : node.mName.C_Str();
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines: not level geometry
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices) {
          throw LevelError(path_ + ": " + label + " face " + std::to_string(f) +
                           " uses vertex index " + std::to_string(face.mIndices[k]) +
                           ", out of range (the mesh has " + std::to_string(mesh.mNumVertices) +
                           " vertices); the file is corrupt: fix the face indices or re-export");
        }
        data.indices.push_back(face.mIndices[k]);
      }
    }
    if (data.indices.empty()) return;
    if (mesh.mMaterialIndex >= scene_.mNumMaterials && scene_.mNumMaterials > 0) {
      throw LevelError(path_ + ": " + label + " uses material #" +
                       std::to_string(mesh.mMaterialIndex) + " but the file has only " +
                       std::to_string(scene_.mNumMaterials) + "; re-export the model");
    }
    data.materialIndex = scene_.mNumMaterials > 0 ? static_cast<int>(mesh.mMaterialIndex) : 0;

    const Eigen::Matrix3f linear = transform.block<3, 3>(0, 0);
    const Eigen::Vector3f offset = transform.block<3, 1>(0, 3);
    Eigen::Matrix3f normalMatrix = linear.inverse().transpose();
    if (!normalMatrix.allFinite()) normalMatrix = Eigen::Matrix3f::Identity();
    const float det = linear.determinant();

    data.positions.resize(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector3f source(p.x, p.y, p.z);
      if (!Finite(source)) {
        throw LevelError(path_ + ": " + label + " vertex " + std::to_string(v) +
                         " has a non-finite coordinate (" + std::to_string(p.x) + ", " +
                         std::to_string(p.y) + ", " + std::to_string(p.z) +
                         "); fix or remove that vertex in the model and re-export");
      }
      data.positions[v] = linear * source + offset;
      if (!Finite(data.positions[v])) {
        throw LevelError(path_ + ": " + label + " vertex " + std::to_string(v) +
                         " is not finite after its node transform and the level scale; check "
                         "the node transforms and the scale option");
      }
    }
    // A mirroring transform (det < 0) flips the winding; restore counter-clockwise fronts.
    if (det < 0) {
      for (std::size_t i = 0; i + 2 < data.indices.size(); i += 3) {
        std::swap(data.indices[i + 1], data.indices[i + 2]);
      }
    }
    fillNormals(mesh, normalMatrix, data);
    if (mesh.HasTextureCoords(0)) {
      data.uvs.resize(mesh.mNumVertices);
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& t = mesh.mTextureCoords[0][v];
        Eigen::Vector2f uv(t.x, t.y);
        data.uvs[v] = uv.allFinite() ? uv : Eigen::Vector2f::Zero();
      }
    }
    out.meshes.push_back(std::move(data));
  }

  /// Transformed file normals where they are usable; elsewhere the area-weighted mean of the
  /// adjacent face normals, and +Y for vertices of degenerate faces only.
  static void fillNormals(const aiMesh& mesh, const Eigen::Matrix3f& normalMatrix,
                          render::MeshData& data) {
    const std::size_t n = data.positions.size();
    data.normals.assign(n, Eigen::Vector3f::Zero());
    std::vector<bool> good(n, false);
    if (mesh.HasNormals()) {
      for (std::size_t v = 0; v < n; ++v) {
        const aiVector3D& a = mesh.mNormals[v];
        const Eigen::Vector3f normal = normalMatrix * Eigen::Vector3f(a.x, a.y, a.z);
        const float length = normal.norm();
        if (std::isfinite(length) && length > 1e-12f) {
          data.normals[v] = normal / length;
          good[v] = true;
        }
      }
    }
    if (std::all_of(good.begin(), good.end(), [](bool g) { return g; })) return;
    std::vector<Eigen::Vector3f> sum(n, Eigen::Vector3f::Zero());
    for (std::size_t i = 0; i + 2 < data.indices.size(); i += 3) {
      const auto a = data.indices[i], b = data.indices[i + 1], c = data.indices[i + 2];
      const Eigen::Vector3f face =
          (data.positions[b] - data.positions[a]).cross(data.positions[c] - data.positions[a]);
      if (!Finite(face)) continue;
      sum[a] += face;
      sum[b] += face;
      sum[c] += face;
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (good[v]) continue;
      const float length = sum[v].norm();
      data.normals[v] = (std::isfinite(length) && length > 0) ? Eigen::Vector3f(sum[v] / length)
                                                              : Eigen::Vector3f::UnitY();
    }
  }

  static void fillBounds(render::SceneData& out) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
    Eigen::Vector3f hi = -lo;
    for (const auto& mesh : out.meshes) {
      for (const auto& p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    out.boundsMin = lo;
    out.boundsMax = hi;
  }

  const std::string& path_;
  const aiScene& scene_;
  const LevelLoadOptions& options_;
  TextureLoader textures_;
};

/// What to do about an assimp import error, by what it says.
std::string RejectionHint(const std::string& error) {
  auto says = [&error](const char* text) { return error.find(text) != std::string::npos; };
  if (says("no faces")) {
    return "the file has vertices but no faces: export the level's geometry as triangulated or "
           "polygon faces";
  }
  if (says("out of range") || says("Invalid face index")) {
    return "a face uses a vertex index past the end of the vertex list: the file is corrupt, "
           "fix its face indices or re-export it";
  }
  if (says("No suitable reader")) {
    return "assimp does not recognise the format (not a model, or the wrong file extension): "
           "convert the level to glTF 2.0 (.glb) or Wavefront OBJ";
  }
  return "check that the file is complete and in a format assimp reads (glTF 2.0, OBJ, FBX, "
         "...), or re-export it";
}

}  // namespace

render::SceneData LoadLevel(const std::string& path, const LevelLoadOptions& options) {
  if (!std::isfinite(options.scale) || options.scale <= 0) {
    throw LevelError(path + ": level scale " + std::to_string(options.scale) +
                     " is not a finite number > 0; give metres per source unit, e.g. 1.0 for "
                     "metres, 0.01 for centimetres");
  }
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw LevelError(path +
                     ": no such file; check the level path (scripts resolve it relative "
                     "to the script file)");
  }
  if (!fs::is_regular_file(path, ec)) {
    throw LevelError(path + ": not a regular file; give the path of a model file");
  }

  const std::lock_guard<std::mutex> oneImportAtATime(ImportMutex());
  Assimp::Importer importer;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 80.0f);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure;
  // TORCS tracks: assimp 5.2 reads an AC3D object's last texture line, not its first
  const std::optional<std::string> ac3d = Ac3dFirstTextures(path);
  const aiScene* scene = ac3d ? importer.ReadFileFromMemory(ac3d->data(), ac3d->size(), flags, "ac")
                              : importer.ReadFile(path, flags);
  if (!scene) {
    const std::string error = importer.GetErrorString();
    throw LevelError(path + ": assimp cannot import it: " + error + "; " + RejectionHint(error));
  }
  if (!scene->mRootNode) {
    throw LevelError(path + ": the file has no scene graph (no root node); re-export it");
  }
  CheckLevelBounds(*scene, path);
  SceneConverter converter(path, *scene, options);
  return converter.convert();
}

}  // namespace gamecam::game
