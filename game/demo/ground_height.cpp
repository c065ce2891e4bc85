// The ground's height under a level.
#include "ground_height.h"

namespace gamecam::game {

float groundHeightUnder(const render::SceneData& level) {
  return level.boundsMin.y() - kGroundBelowLevel;
}

}  // namespace gamecam::game
