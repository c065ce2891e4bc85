// Cut-out textures: a scan of the alpha channel.
#include "alpha_cutout.h"

#include <cstddef>

namespace gamecam::render::detail {

bool isAlphaCutout(const Image& image) {
  bool hole = false, surface = false;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    (image.rgba[i] < 128 ? hole : surface) = true;
    if (hole && surface) return true;
  }
  return false;
}

}  // namespace gamecam::render::detail
