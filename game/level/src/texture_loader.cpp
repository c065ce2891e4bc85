// TextureLoader: embedded (compressed or raw BGRA texel) and external textures -> RGBA8.
#include "texture_loader.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

#include <assimp/scene.h>
#include <assimp/texture.h>
#include <stb/stb_image.h>

#include <gamecam/game/level_error.h>

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;

struct StbFree {
  void operator()(stbi_uc* p) const { stbi_image_free(p); }
};

render::Image FromStb(stbi_uc* pixels, int width, int height, const std::string& source) {
  std::unique_ptr<stbi_uc, StbFree> owner(pixels);
  render::Image image;
  image.width = width;
  image.height = height;
  image.source = source;
  image.rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
  return image;
}

std::string Reason() {
  const char* reason = stbi_failure_reason();
  return reason ? reason : "unknown reason";
}

}  // namespace

TextureLoader::TextureLoader(const aiScene& scene, std::string modelPath)
    : scene_(scene), modelPath_(std::move(modelPath)) {}

int TextureLoader::load(const std::string& reference) {
  auto found = byReference_.find(reference);
  if (found != byReference_.end()) return found->second;
  const bool embedded = scene_.GetEmbeddedTexture(reference.c_str()) != nullptr;
  textures_.push_back(embedded ? decodeEmbedded(reference) : decodeFile(reference));
  const int index = static_cast<int>(textures_.size()) - 1;
  byReference_.emplace(reference, index);
  return index;
}

render::Image TextureLoader::decodeEmbedded(const std::string& reference) const {
  const aiTexture* texture = scene_.GetEmbeddedTexture(reference.c_str());
  if (texture->mHeight == 0) {
    // Compressed (PNG, JPEG, ...): mWidth is the byte count.
    if (texture->mWidth == 0 || texture->mWidth > static_cast<unsigned>(INT32_MAX)) {
      throw LevelError(modelPath_ + ": embedded texture '" + reference +
                       "' is empty; re-export the model with its images embedded or as files");
    }
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels =
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(texture->pcData),
                              static_cast<int>(texture->mWidth), &w, &h, &channels, 4);
    if (!pixels) {
      throw LevelError(modelPath_ + ": embedded texture '" + reference + "' (format hint '" +
                       texture->achFormatHint + "') cannot be decoded: " + Reason() +
                       "; re-export it as PNG or JPEG");
    }
    return FromStb(pixels, w, h, reference);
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
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load(candidate.string().c_str(), &w, &h, &channels, 4);
    if (!pixels) {
      throw LevelError(modelPath_ + ": texture '" + candidate.string() +
                       "' cannot be decoded: " + Reason() +
                       "; convert it to PNG or JPEG (stb_image reads PNG, JPEG, TGA, BMP, PSD, "
                       "GIF, HDR, PIC, PNM)");
    }
    return FromStb(pixels, w, h, candidate.string());
  }
  throw LevelError(modelPath_ + ": texture '" + reference + "' not found (looked for '" +
                   candidates.front().string() + "'" +
                   (candidates.size() > 1 ? " and '" + candidates.back().string() + "'" : "") +
                   "); copy the image next to the model or fix the path in the model's "
                   "material, or load with allowMissingTextures");
}

}  // namespace gamecam::game
