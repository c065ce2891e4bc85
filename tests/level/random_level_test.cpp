// Random levels: deterministic text, closed solids, loadable by the real loader, features of
// every kind in their own cells, and spawn points where the player can stand and walk.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <gamecam/game/collision_world.h>
#include <gamecam/game/level_loader.h>
#include <gamecam/game/player_controller.h>
#include <gamecam/levelgen/random_level.h>

namespace gamecam::game {
namespace {

namespace fs = std::filesystem;
using Vf = Eigen::Vector3f;

constexpr std::uint64_t kFirstSeed = 1, kLastSeed = 20;  // the CI set of `gamecam random`

std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

/// The level written as OBJ + MTL into a fresh temporary folder and read back with assimp.
render::SceneData LoadThroughFile(const RandomLevel& level) {
  const fs::path dir = fs::temp_directory_path() / ("gamecam_random_level_" + level.builder.name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / (level.builder.name() + ".obj")) << level.builder.obj();
  std::ofstream(dir / (level.builder.name() + ".mtl")) << level.builder.mtl();
  render::SceneData scene = LoadLevel((dir / (level.builder.name() + ".obj")).string());
  fs::remove_all(dir);
  return scene;
}

TEST(RandomLevel, TheSameSeedGivesByteIdenticalObjAndMtl) {
  const RandomLevel a = BuildRandomLevel(7), b = BuildRandomLevel(7);
  EXPECT_EQ(a.builder.obj(), b.builder.obj());
  EXPECT_EQ(a.builder.mtl(), b.builder.mtl());
  EXPECT_THAT(a.builder.obj(), testing::HasSubstr("mtllib random_7.mtl\n"));
  EXPECT_THAT(a.builder.obj(), testing::HasSubstr("#   levelgen --random 7\n"));
  EXPECT_THAT(a.builder.obj(), testing::Not(testing::HasSubstr("-0.0000")));
}

TEST(RandomLevel, DifferentSeedsGiveDifferentLevels) {
  std::set<std::uint64_t> hashes;
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    hashes.insert(Fnv1a(BuildRandomLevel(seed).builder.obj()));
  }
  EXPECT_EQ(hashes.size(), kLastSeed - kFirstSeed + 1);
  EXPECT_NE(BuildRandomLevel(0).builder.obj(), BuildRandomLevel(UINT64_MAX).builder.obj());
}

TEST(RandomLevel, Seed1KeepsItsPinnedBytesOnEveryCompiler) {
  // FNV-1a of random_1.obj and .mtl: the same under GCC (the default build) and clang (the
  // asan build), so a seed means one level everywhere. After a deliberate change of the
  // generator, put the new values (printed below) here: every seed's level changes with it.
  const RandomLevel level = BuildRandomLevel(1);
  const std::uint64_t obj = Fnv1a(level.builder.obj()), mtl = Fnv1a(level.builder.mtl());
  EXPECT_EQ(obj, 0x13e0b36304da7ad9ull) << "random_1.obj now hashes to 0x" << std::hex << obj;
  EXPECT_EQ(mtl, 0xf791cdefbac3f361ull) << "random_1.mtl now hashes to 0x" << std::hex << mtl;
}

TEST(RandomLevel, EveryObjectIsAClosedOutwardSolid) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const RandomLevel level = BuildRandomLevel(seed);
    for (const auto& [object, volume] : level.builder.signedVolumes()) {
      EXPECT_GT(volume, 0.1) << "seed " << seed << " / " << object;
    }
    EXPECT_EQ(level.builder.signedVolumes().size(), level.features.size() + 2)  // ground, perimeter
        << "seed " << seed << ": one object per feature";
  }
}

TEST(RandomLevel, IsACourtyardOf50To70MetresWithFeaturesInTheirOwnCells) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const RandomLevel level = BuildRandomLevel(seed);
    EXPECT_GE(level.halfSize, 25.0) << seed;
    EXPECT_LE(level.halfSize, 35.0) << seed;
    for (std::size_t i = 0; i < level.features.size(); ++i) {
      const Feature& f = level.features[i];
      // Inside the perimeter with an aisle to it.
      EXPECT_GE(f.boundsMin.x(), -level.halfSize + 1.4) << seed << " " << f.name;
      EXPECT_GE(f.boundsMin.z(), -level.halfSize + 1.4) << seed << " " << f.name;
      EXPECT_LE(f.boundsMax.x(), level.halfSize - 1.4) << seed << " " << f.name;
      EXPECT_LE(f.boundsMax.z(), level.halfSize - 1.4) << seed << " " << f.name;
      for (std::size_t j = 0; j < i; ++j) {  // at least a 2.8 m aisle between any two
        const Feature& g = level.features[j];
        const bool apart =
            f.boundsMin.x() >= g.boundsMax.x() + 2.8 || g.boundsMin.x() >= f.boundsMax.x() + 2.8 ||
            f.boundsMin.z() >= g.boundsMax.z() + 2.8 || g.boundsMin.z() >= f.boundsMax.z() + 2.8;
        EXPECT_TRUE(apart) << "seed " << seed << ": " << f.name << " overlaps " << g.name;
      }
    }
  }
}

TEST(RandomLevel, Seeds1To20HoldEveryKindAndVariantManyTimes) {
  std::map<std::string, int> kinds, variants;
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const RandomLevel level = BuildRandomLevel(seed);
    std::set<FeatureKind> inLevel;
    for (const Feature& f : level.features) {
      ++kinds[FeatureKindName(f.kind)];
      ++variants[std::string(FeatureKindName(f.kind)) + "/" + f.variant];
      inLevel.insert(f.kind);
    }
    EXPECT_EQ(inLevel.size(), static_cast<std::size_t>(kNumFeatureKinds)) << "seed " << seed;
    EXPECT_GE(level.spawns.size(), level.features.size()) << "seed " << seed;
  }
  for (int k = 0; k < kNumFeatureKinds; ++k) {
    EXPECT_GE(kinds[FeatureKindName(static_cast<FeatureKind>(k))], 25)
        << FeatureKindName(static_cast<FeatureKind>(k));
  }
  for (const char* v : {"room/ceiling", "room/open", "corridor/L open", "corridor/L roofed",
                        "corridor/U open", "corridor/U roofed", "wall_behind/flat",
                        "wall_behind/corner", "ledge/stairs", "ledge/ramp"}) {
    EXPECT_GE(variants[v], 3) << v;
  }
}

TEST(RandomLevel, EveryFeatureHasASpawnPoint) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const RandomLevel level = BuildRandomLevel(seed);
    std::set<std::string> withSpawn;
    for (const SpawnPoint& s : level.spawns) withSpawn.insert(s.feature);
    for (const Feature& f : level.features) {
      EXPECT_EQ(withSpawn.count(f.name), 1u) << "seed " << seed << ": " << f.name;
    }
    EXPECT_THAT(level.builder.obj(), testing::HasSubstr("#   spawn_1 ("));
  }
}

/// Whether the capsule standing at `feet` is clear of the level (its axis at least the radius
/// from every triangle, its points outside every solid).
void ExpectCapsuleFree(const CollisionWorld& world, const Vf& feet, const std::string& where) {
  const PlayerSettings p;
  for (float y = p.radius + 0.02f; y <= p.height - p.radius; y += 0.1f) {
    const Vf point = feet + Vf(0, y, 0);
    EXPECT_GE(world.distanceToSurface(point), p.radius) << where << " at " << y << " m";
    EXPECT_FALSE(world.isInside(point)) << where << " at " << y << " m";
  }
}

TEST(RandomLevel, ThePlayerStandsAtEverySpawnAndWalksTwoSecondsWithoutFallingThrough) {
  for (std::uint64_t seed = kFirstSeed; seed <= kLastSeed; ++seed) {
    const RandomLevel level = BuildRandomLevel(seed);
    const render::SceneData scene = LoadThroughFile(level);
    ASSERT_EQ(scene.triangleCount(), level.builder.triangleCount()) << "seed " << seed;
    CollisionWorld world(scene);
    for (const SpawnPoint& s : level.spawns) {
      const std::string where =
          "seed " + std::to_string(seed) + ", " + s.feature + " (" + s.note + ")";
      const Vf feet = s.feet.cast<float>();
      ExpectCapsuleFree(world, feet, where);
      PlayerController player(world.bulletWorld(), PlayerSettings{}, feet,
                              static_cast<float>(s.yawDeg));
      PlayerInput still;
      for (int i = 0; i < 30; ++i) player.update(1.0f / 60, still);
      EXPECT_TRUE(player.onGround()) << where;
      EXPECT_NEAR(player.feetPosition().y(), feet.y(), 0.02f) << where;
      const Vf moved = player.feetPosition() - feet;
      EXPECT_LT(Eigen::Vector2f(moved.x(), moved.z()).norm(), 0.01f) << where;
      PlayerInput walk;
      walk.move = Eigen::Vector2f(0.3f, 1.0f);
      float lowest = player.feetPosition().y();
      for (int i = 0; i < 120; ++i) {
        player.update(1.0f / 60, walk);
        lowest = std::min(lowest, player.feetPosition().y());
      }
      EXPECT_GT(lowest, -0.05f) << where << ": fell through the floor";
      EXPECT_FALSE(world.isInside(player.focusPoint())) << where;
    }
  }
}

}  // namespace
}  // namespace gamecam::game
