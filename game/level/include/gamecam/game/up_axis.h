// UpAxis: which axis points up in a level file's own coordinates (header-only, no
// dependencies, so the script loader and the level loader can share one definition).
#pragma once

#include <optional>
#include <string_view>

namespace gamecam::game {

/// The axis that points up in a source file's own coordinates.
enum class UpAxis {
  Y,  ///< glTF (always), most OBJ and FBX exports
  Z,  ///< IFC, 3DS, CAD tools, Blender's raw coordinates
};

/// "y" / "z" (either case) -> the axis; anything else -> nullopt. For script keys.
inline std::optional<UpAxis> UpAxisFromString(std::string_view text) {
  if (text == "y" || text == "Y") return UpAxis::Y;
  if (text == "z" || text == "Z") return UpAxis::Z;
  return std::nullopt;
}

}  // namespace gamecam::game
