// Ac3dFirstTextures: a line filter over the AC3D text (every other line is kept verbatim).
#include "ac3d_textures.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gamecam::game {

std::optional<std::string> Ac3dFirstTextures(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".ac" && extension != ".acc") return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string out, line;
  bool textured = false, dropped = false;  // this OBJECT has a texture line; any dropped
  while (std::getline(in, line)) {
    if (line.rfind("OBJECT", 0) == 0) textured = false;
    if (line.rfind("texture", 0) == 0 && (line.size() == 7 || std::isspace(line[7]))) {
      if (textured) {
        dropped = true;
        continue;
      }
      textured = true;
    }
    out += line;
    out += '\n';
  }
  if (!dropped) return std::nullopt;
  return out;
}

}  // namespace gamecam::game
