// LoadLevel: reads any model assimp understands (glTF 2.0, OBJ, FBX, IFC, ...) into
// render-ready, world-space render::SceneData (metres, +Y up).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <gamecam/game/level_error.h>
#include <gamecam/game/up_axis.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::game {

/// What to do with a material's texture.
enum class TextureLoading {
  Lenient,  ///< a missing or unreadable texture is one warning; the surface keeps its colour
  Strict,   ///< such a texture is a LevelError (strict_assets / --strict-assets, for CI)
  Skip,     ///< read no texture at all (--no-render: nothing is drawn)
};

/// How to read a level file's axes, units and textures.
struct LevelLoadOptions {
  /// The file's own up axis. Unset: trust the format's convention as assimp delivers it (Y-up
  /// for almost every format; assimp itself turns IFC and 3DS, which are Z-up, to Y-up).
  /// Set: the file's raw coordinates have this axis up, and the loader rotates them to +Y up
  /// (Z: -90 deg about +X, (x, y, z) -> (x, z, -y), right-handed), accounting for the
  /// rotation assimp already applies to IFC and 3DS (so Z is right for an IFC house, and Y
  /// undoes assimp's turn for a file that was written Y-up anyway).
  std::optional<UpAxis> upAxis;
  float scale = 1.0f;  ///< metres per source unit (0.01 for centimetres); finite, > 0
  TextureLoading textures = TextureLoading::Lenient;
  /// Called once per texture file that is missing or cannot be decoded (Lenient), with a
  /// message naming the model, the first material using it, the paths tried and the fix.
  /// Unset: the message goes to stderr as "warning: ...".
  std::function<void(const std::string& message)> warn;
};

/// Loads `path` with assimp and returns its triangles in world space: every node transform
/// applied, then the up-axis rotation and `scale`. Meshes keep their material; normals are
/// unit length (generated with an 80 deg crease angle where the file has none); uvs are the
/// first uv channel in OpenGL convention (v = 0 at the image's bottom row) or empty.
/// Materials take the glTF base colour, else the diffuse colour, times opacity in alpha; their
/// texture (base colour, else diffuse) is read from the file next to the model or from the
/// model's embedded images and decoded to RGBA8: PNG, JPEG, TGA, BMP, GIF, PSD, HDR with
/// stb_image, everything else FreeImage reads (SGI RGB, DDS uncompressed and BC1-BC3, TIFF,
/// EXR, WebP, ...) with FreeImage. Bounds are filled.
/// Points and lines are ignored. Thread-safe: imports on several threads run one at a time.
///
/// Throws LevelError naming the file when: the options are invalid, the file cannot be read,
/// assimp rejects it (its own error text included), it has more than kMaxLevelTriangles
/// triangles (level_bounds.h; counted on assimp's scene before anything is built), it has no
/// triangles, a face indexes past its mesh's vertices, a vertex is not finite, or
/// (TextureLoading::Strict) a texture is missing or cannot be decoded.
render::SceneData LoadLevel(const std::string& path, const LevelLoadOptions& options = {});

}  // namespace gamecam::game
