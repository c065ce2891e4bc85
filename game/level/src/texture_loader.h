// TextureLoader: decodes a material's texture (a file next to the model or an image embedded
// in it) to RGBA8, once per distinct texture, for the level loader; a texture that cannot be
// used is one warning (or, strict, a LevelError).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <gamecam/render/scene_data.h>

struct aiScene;

namespace gamecam::game {

/// Decodes textures referenced by one assimp scene and collects them, de-duplicated.
class TextureLoader {
 public:
  /// `modelPath` is the model file: external texture paths resolve relative to its folder.
  /// strict: a texture that cannot be used throws; otherwise `warn` gets one message per
  /// texture reference (the first material using it is named).
  TextureLoader(const aiScene& scene, std::string modelPath, bool strict,
                std::function<void(const std::string&)> warn);

  /// The index in textures() of the texture assimp names `reference` ("*N" or a file name,
  /// embedded or external) for `material` (its label in messages: "'name'" or "#3"), decoding
  /// it on first use; -1 when it is
  /// missing or cannot be decoded (warned once). Strict: throws LevelError instead, the
  /// message naming the model, the material, the texture and what to do.
  int load(const std::string& reference, const std::string& material);

  /// Every texture decoded so far, in first-use order.
  std::vector<render::Image>& textures() { return textures_; }

 private:
  render::Image decodeEmbedded(const std::string& reference) const;
  render::Image decodeFile(const std::string& reference) const;

  const aiScene& scene_;
  std::string modelPath_;
  bool strict_;
  std::function<void(const std::string&)> warn_;
  std::map<std::string, int> byReference_;  // -1: could not be used (warned)
  std::vector<render::Image> textures_;
};

}  // namespace gamecam::game
