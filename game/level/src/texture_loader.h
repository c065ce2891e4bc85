// TextureLoader: decodes a material's texture (a file next to the model or an image embedded
// in it) to RGBA8, once per distinct texture, for the level loader.
#pragma once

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
  TextureLoader(const aiScene& scene, std::string modelPath);

  /// The index in textures() of the texture assimp names `reference` ("*N" or a file name,
  /// embedded or external), decoding it on first use. Throws LevelError when it is missing or
  /// cannot be decoded; the message names the model, the texture and what to do.
  int load(const std::string& reference);

  /// Every texture decoded so far, in first-use order.
  std::vector<render::Image>& textures() { return textures_; }

 private:
  render::Image decodeEmbedded(const std::string& reference) const;
  render::Image decodeFile(const std::string& reference) const;

  const aiScene& scene_;
  std::string modelPath_;
  std::map<std::string, int> byReference_;
  std::vector<render::Image> textures_;
};

}  // namespace gamecam::game
