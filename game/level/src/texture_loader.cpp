// TextureLoader: embedded (encoded or raw BGRA texel) and external textures -> RGBA8; what
// cannot be used is one warning per reference, or a LevelError when strict.
#include "texture_loader.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <assimp/scene.h>
#include <assimp/texture.h>

#include <gamecam/game/level_error.h>

#include "image_decoder.h"

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

/// A texture that cannot be used: `problem` says what, `fix` what to do about it.
struct Unusable {
  std::string problem;
  std::string fix;
};

}  // namespace

TextureLoader::TextureLoader(const aiScene& scene, std::string modelPath, bool strict,
                             std::function<void(const std::string&)> warn)
    : scene_(scene), modelPath_(std::move(modelPath)), strict_(strict), warn_(std::move(warn)) {}

int TextureLoader::load(const std::string& reference, const std::string& material) {
  auto found = byReference_.find(reference);
  if (found != byReference_.end()) return found->second;
  const bool embedded = scene_.GetEmbeddedTexture(reference.c_str()) != nullptr;
  int index = -1;
  try {
    textures_.push_back(embedded ? decodeEmbedded(reference) : decodeFile(reference));
    index = static_cast<int>(textures_.size()) - 1;
  } catch (const Unusable& u) {
    const std::string where = modelPath_ + ": material " + material + ": " + u.problem;
    if (strict_) {
      throw LevelError(where + "; " + u.fix +
                       " (or drop strict_assets / --strict-assets to draw it in its material's "
                       "colour)");
    }
    if (warn_) warn_(where + "; drawn in the material's colour (" + u.fix + ")");
  }
  byReference_.emplace(reference, index);
  return index;
}

render::Image TextureLoader::decodeEmbedded(const std::string& reference) const {
  const aiTexture* texture = scene_.GetEmbeddedTexture(reference.c_str());
  if (texture->mHeight == 0) {
    // Encoded (PNG, JPEG, DDS, ...): mWidth is the byte count.
    if (texture->mWidth == 0) {
      throw Unusable{"embedded texture '" + reference + "' is empty",
                     "re-export the model with its images embedded or as files"};
    }
    try {
      return DecodeImageMemory(reinterpret_cast<const unsigned char*>(texture->pcData),
                               texture->mWidth, reference);
    } catch (const ImageDecodeError& e) {
      throw Unusable{
          "embedded texture '" + reference + "' (format hint '" + texture->achFormatHint +
              "') cannot be decoded: " + e.reason,
          std::string("re-export it as PNG or JPEG; readable: ") + ReadableImageFormats()};
    }
  }
  // Raw texels, BGRA8, row 0 at the top.
  render::Image image;
  image.width = static_cast<int>(texture->mWidth);
  image.height = static_cast<int>(texture->mHeight);
  image.source = reference;
  const std::size_t count = static_cast<std::size_t>(texture->mWidth) * texture->mHeight;
  image.rgba.resize(count * 4);
  for (std::size_t i = 0; i < count; ++i) {
    const aiTexel& t = texture->pcData[i];
    image.rgba[i * 4 + 0] = t.r;
    image.rgba[i * 4 + 1] = t.g;
    image.rgba[i * 4 + 2] = t.b;
    image.rgba[i * 4 + 3] = t.a;
  }
  return image;
}

render::Image TextureLoader::decodeFile(const std::string& reference) const {
  std::string relative = reference;
  std::replace(relative.begin(), relative.end(), '\\', '/');
  const fs::path folder = fs::path(modelPath_).parent_path();
  // Tried in order: as written (relative to the model), then the bare file name next to the
  // model (exporters often write the absolute path of the artist's machine).
  std::vector<fs::path> candidates;
  const fs::path written(relative);
  candidates.push_back((written.is_absolute() ? written : folder / written).lexically_normal());
  if (written.has_filename() && written.has_parent_path()) {
    candidates.push_back((folder / written.filename()).lexically_normal());
  }
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) continue;
    try {
      return DecodeImageFile(candidate.string());
    } catch (const ImageDecodeError& e) {
      throw Unusable{"texture '" + candidate.string() + "' cannot be decoded: " + e.reason,
                     std::string("convert it to PNG or JPEG; readable: ") + ReadableImageFormats()};
    }
  }
  throw Unusable{
      "texture '" + reference + "' not found (looked for '" + candidates.front().string() + "'" +
          (candidates.size() > 1 ? " and '" + candidates.back().string() + "'" : "") + ")",
      "copy the image next to the model or fix the path in the model's material"};
}

}  // namespace gamecam::game
