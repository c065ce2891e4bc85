// Loading a script's level: the level file through assimp with the script's
// up axis and scale (kept in its own file so the loader's and the script's
// types stay apart).
#pragma once

#include <functional>
#include <string>

#include <gamecam/game/level_loader.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::game {

/// Loads `path`: `zUp` rotates a Z-up source to +Y up, otherwise the format's own
/// convention is trusted; `scale` in metres per source unit; `textures` as LevelLoadOptions,
/// `warn` gets each texture warning (unset: stderr). Throws LevelError.
render::SceneData loadLevelFile(const std::string& path, bool zUp, float scale,
                                TextureLoading textures = TextureLoading::Lenient,
                                std::function<void(const std::string&)> warn = {});

}  // namespace gamecam::game
