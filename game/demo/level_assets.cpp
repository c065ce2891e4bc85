// Level loading for a script.
#include "level_assets.h"

#include <gamecam/game/level_loader.h>

namespace gamecam::game {

render::SceneData loadLevelFile(const std::string& path, bool zUp, float scale,
                                TextureLoading textures,
                                std::function<void(const std::string&)> warn) {
  LevelLoadOptions options;
  if (zUp) options.upAxis = UpAxis::Z;
  options.scale = scale;
  options.textures = textures;
  options.warn = std::move(warn);
  return LoadLevel(path, options);
}

}  // namespace gamecam::game
