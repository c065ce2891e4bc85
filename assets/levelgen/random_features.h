// The eight feature builders of random levels: each draws one feature's plan with random
// dimensions in its FeatureSite (local coordinates, x and z in [-half, half]) and adds its
// spawn points. Dimensions and the player they are sized for (capsule r 0.35 m, 1.8 m, steps
// 0.35 m, slopes <= 45 deg) are in random_level.h and assets/README.md.
#pragma once

#include <gamecam/levelgen/random_level.h>

#include "feature_site.h"

namespace gamecam::game {

/// Builds a feature of `kind` in `site` (which needs half() >= 4.75 m) and sets its variant
/// and summary.
void BuildFeature(FeatureKind kind, FeatureSite& site);

}  // namespace gamecam::game
