// Level bounds: the most triangles a level may have, checked on assimp's imported scene
// before the level's meshes and collision world are built.
#pragma once

#include <cstdint>
#include <string>

struct aiScene;

namespace gamecam::game {

/// Most triangles a level may have, counted once per node instance (a mesh placed by three
/// nodes counts three times: each is built). 2 million triangles take about 0.5 GiB once built.
inline constexpr std::uint64_t kMaxLevelTriangles = 2'000'000;

/// The triangles LoadLevel would build from `scene`: every node's meshes' faces of 3 or more
/// indices (a polygon of n counts n - 2), once per node referencing the mesh. Counting stops
/// as soon as it passes `stopAbove` (the result is then stopAbove + something).
std::uint64_t CountLevelTriangles(const aiScene& scene,
                                  std::uint64_t stopAbove = kMaxLevelTriangles);

/// Throws LevelError naming `path`, the count and the bound when the scene has more than
/// kMaxLevelTriangles triangles.
void CheckLevelBounds(const aiScene& scene, const std::string& path);

}  // namespace gamecam::game
