// Generated meshes: the player glyph's capsule and facing marker, the sky dome
// and the ground (private).
#pragma once

#include <Eigen/Core>

#include "vertex_formats.h"

namespace gamecam::render::detail {

/// A capsule standing on the origin along +Y: `radius` and `height` (feet to top,
/// clamped to >= 2 x radius) in metres; `segments` around, `rings` per hemisphere.
TriangleMesh capsuleMesh(float radius, float height, int segments = 24, int rings = 6);

/// In the capsule's frame (forward +X): a nose cone sticking out at eye height
/// (the top hemisphere's centre) and a flat arrow on the ground ahead.
TriangleMesh facingMarkerMesh(float radius, float height, int segments = 16);

/// Unit directions for the sky dome: `segments` around, rings at elevations that
/// are dense near the horizon (where the gradient bends most), from
/// `fromElevationDeg` to the zenith; the rest of the sphere is left out (below
/// the horizon the ground covers it).
TriangleMesh skyDomeMesh(float fromElevationDeg, int segments = 32);

/// A horizontal disc of radius 1 around the origin, in rings that are dense at
/// the centre (per-vertex fog and lighting stay right across it when scaled to
/// hundreds of metres around the eye). Normal +Y.
TriangleMesh groundDiscMesh(int segments = 32);

/// Places the capsule and its marker: feet at `feet` (metres), local +X (forward) turned
/// to (cos yaw, 0, sin yaw).
Eigen::Matrix4f playerGlyphModel(const Eigen::Vector3f& feet, float yawDeg);

/// Places the ground disc: `radius` metres, centred below `eye` at world height `height`.
Eigen::Matrix4f groundDiscModel(const Eigen::Vector3f& eye, float height, float radius);

}  // namespace gamecam::render::detail
