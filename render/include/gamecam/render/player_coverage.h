// PlayerCoverage: how much of the player a picture shows, counted in pixels by the renderer:
// the player's capsule drawn against the level's depth, inside the picture (visible), and the
// same capsule drawn alone at the same pixel density on and off the picture (alone). Pixels.
#pragma once

namespace gamecam::render {

/// The pixel counts of one coverage pass (Renderer::playerCoverage()).
struct PlayerCoverage {
  /// Pixels of the picture where the capsule's front surface lies nearer than the level (the
  /// level alone occludes: no ground disc, no sky, no player glyph's marker).
  long visible = 0;
  /// Pixels the capsule's front surface covers when drawn alone, on the picture and off it (as
  /// if the picture extended on every side at the same density). What the near plane cuts off
  /// counts in neither.
  long alone = 0;
  /// visible / alone; 0 when nothing of the capsule lies in front of the near plane.
  double fraction() const { return alone > 0 ? double(visible) / double(alone) : 0.0; }
};

}  // namespace gamecam::render
