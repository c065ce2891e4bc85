// Everything the renderer needs for one picture, handed over by the game each
// frame: the main view, the player, the environment and the overlay. Plain data.
#pragma once

#include <Eigen/Core>

#include <gamecam/render/overlay.h>
#include <gamecam/render/view.h>

namespace gamecam::render {

/// The player drawn as a capsule standing on its feet, with a facing marker: a
/// nose at eye height and an arrow on the ground, both pointing along its yaw.
struct PlayerGlyph {
  bool visible = true;  ///< draw it at all
  /// false: only in the director's view (the demo game: first person, or a camera pushed into
  /// the player)
  bool inMainView = true;
  Eigen::Vector3f feetPosition{0.0f, 0.0f, 0.0f};  ///< metres, bottom of the capsule
  /// Heading around +Y in degrees; forward is (cos yaw, 0, sin yaw), so 0 faces +X
  /// (the camera model's convention).
  float yawDeg = 0.0f;
  float radius = 0.4f;                               ///< metres
  float height = 1.8f;                               ///< metres, feet to top, >= 2 x radius
  Eigen::Vector3f bodyColor{0.05f, 0.35f, 0.85f};    ///< linear RGB
  Eigen::Vector3f markerColor{0.95f, 0.45f, 0.02f};  ///< linear RGB, nose and arrow
};

/// Sky gradient behind everything; its horizon colour is also the fog colour.
struct Sky {
  Eigen::Vector3f zenithColor{0.06f, 0.22f, 0.58f};   ///< linear RGB, straight up
  Eigen::Vector3f horizonColor{0.52f, 0.64f, 0.79f};  ///< linear RGB, at the horizon
  Eigen::Vector3f nadirColor{0.16f, 0.17f, 0.16f};    ///< linear RGB, straight down
};

/// Linear distance fog towards the sky's horizon colour.
struct Fog {
  float start = 60.0f;  ///< metres from the eye where fog begins
  float end = 400.0f;   ///< metres where it is total; end <= start: no fog
};

/// One directional light (the sun) plus a constant ambient term; Lambert shading.
struct Lighting {
  Eigen::Vector3f sunDirection{-0.4f, -1.0f, -0.3f};  ///< the way light travels; normalised
  Eigen::Vector3f sunColor{0.85f, 0.82f, 0.75f};      ///< linear RGB
  Eigen::Vector3f ambientColor{0.28f, 0.30f, 0.34f};  ///< linear RGB
};

/// World-space grid lines painted onto the ground plane and (optionally) onto
/// the level's surfaces, on the two axes across each surface's dominant normal,
/// so motion is readable on any floor or wall. About one pixel wide at any
/// distance; fade out where they would alias.
struct Grid {
  bool enabled = true;
  bool onLevel = true;          ///< also on the level meshes, not only the ground plane
  float spacing = 1.0f;         ///< metres between minor lines
  int majorEvery = 5;           ///< every n-th line is a major line; <= 0: none
  float minorStrength = 0.2f;   ///< 0..1, how much a minor line darkens the surface
  float majorStrength = 0.45f;  ///< 0..1, for major lines
};

/// A horizontal ground disc under the level, centred below the eye (the level's
/// own floors win where they coincide).
struct Ground {
  bool enabled = true;
  float height = 0.0f;                         ///< metres, world Y
  float radius = 500.0f;                       ///< metres
  Eigen::Vector3f color{0.24f, 0.27f, 0.22f};  ///< linear RGB
};

/// The static look of the world (the game usually keeps one and copies it).
struct Environment {
  Sky sky;
  Fog fog;
  Lighting light;
  Grid grid;
  Ground ground;
};

/// One frame. Defaults draw a sensible picture; the game sets at least
/// main.view / main.projection and the player.
struct Frame {
  View main;  ///< the game camera's view
  Environment environment;
  PlayerGlyph player;
  Hud hud;                ///< text over everything; no lines: none
  DirectorView director;  ///< picture-in-picture with debug primitives; off by default
};

}  // namespace gamecam::render
