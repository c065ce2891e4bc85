// BuildRandomLevel: a seeded procedural courtyard (50-70 m, perimeter walls) whose grid cells
// each hold one feature - rooms, corridors, pillar fields, tall walls, ledges, stairs, blocks on
// stilts, overhangs - with random dimensions, and spawn points at every feature.
//
// Conventions as for the committed levels (assets/README.md): metres, +Y up, the checker
// ground's top at y = 0, closed outward-wound primitives. The same seed gives byte-identical
// OBJ/MTL text with every compiler: the numbers come from SeededRandom (seeded_random.h), every
// dimension is a whole number of centimetres, and features are turned by quarter turns only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <gamecam/levelgen/level_builder.h>

namespace gamecam::game {

/// What a cell of a random level holds.
enum class FeatureKind {
  Room,         ///< 4 walls with door gaps (>= 1.2 m), some with a 2.3-3.2 m ceiling
  Corridor,     ///< L or U turn, 1.8-3 m wide, walls 3-8 m, some roofed
  PillarField,  ///< pillars r 0.3-0.8 m, 2-8 m high, 2-5 m apart (gaps >= 1.2 m)
  WallBehind,   ///< a 5-12 m wall with a spawn 0.4-1.5 m in front of it, facing away
  Ledge,        ///< a 1.5-4 m platform reached by stairs or a ramp, a drop at its far end
  Stairs,       ///< a flight up to a landing and one down the other side
  Stilts,       ///< a slab on 4 pillars, clear height 2.2-3.5 m
  Overhang,     ///< a roof jutting 2-5 m out of a wall at 2.5-4 m
};
inline constexpr int kNumFeatureKinds = 8;

/// The kind's name as used in object names and notes ("room", "pillar_field", ...).
const char* FeatureKindName(FeatureKind kind);

/// A place the player can start: free (outside every solid, the capsule clear of the level)
/// and standing on the ground or a platform.
struct SpawnPoint {
  Eigen::Vector3d feet{0, 0, 0};  ///< m, the feet's position (y = the floor's height)
  double yawDeg = 0;              ///< deg in [0, 360): 0 looks along +X, 90 along +Z
  std::string feature;            ///< the feature it is at, e.g. "room_3"
  std::string note;               ///< where exactly, e.g. "inside, under a 2.60 m ceiling"
};

/// One feature of a random level.
struct Feature {
  FeatureKind kind = FeatureKind::Room;
  std::string name;                    ///< its OBJ object, e.g. "room_3"
  std::string variant;                 ///< e.g. "ceiling" / "open", "L" / "U", "stairs" / "ramp"
  std::string summary;                 ///< its dimensions, one line
  Eigen::Vector3d boundsMin{0, 0, 0};  ///< m, world bounds of its solids
  Eigen::Vector3d boundsMax{0, 0, 0};  ///< m
};

/// A generated level: its geometry, features and spawn points.
struct RandomLevel {
  LevelBuilder builder;            ///< the geometry; spawn points are its landmarks too
  std::vector<Feature> features;   ///< in the order they were built (one per used cell)
  std::vector<SpawnPoint> spawns;  ///< at least one per feature, in feature order
  double halfSize = 0;             ///< m: the perimeter's inner faces are at x, z = +-halfSize
  double cellSize = 0;             ///< m: the grid's cells, halfSize * 2 / cells per side
};

/// The level's name and file stem for `seed`: "random_<seed>".
std::string RandomLevelName(std::uint64_t seed);

/// Builds the random level of `seed` (any value; 0 is fine). Deterministic: see the file
/// comment.
RandomLevel BuildRandomLevel(std::uint64_t seed);

}  // namespace gamecam::game
