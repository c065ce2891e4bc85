// Ac3dFirstTextures: the text of an AC3D file (.ac, TORCS's .acc) with only each object's
// first `texture` line, for assimp 5.2's AC3D reader, which keeps an object's last texture
// line (TORCS writes up to four: base, tiled, skids, shad - the last an unquoted placeholder
// that reads as the texture "ERROR"); newer assimp keeps the first, as this does.
#pragma once

#include <optional>
#include <string>

namespace gamecam::game {

/// The filtered text when `path` is an AC3D file (.ac / .acc, case-insensitive) in which an
/// object has more than one texture line; otherwise nullopt (read the file as it is).
/// Throws nothing: a file that cannot be read gives nullopt (assimp then says why).
std::optional<std::string> Ac3dFirstTextures(const std::string& path);

}  // namespace gamecam::game
