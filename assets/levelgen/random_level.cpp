// The random courtyard: its size, grid and perimeter, which cell holds which feature, and the
// spawn points written into the OBJ header.
#include <algorithm>
#include <cmath>
#include <utility>

#include <gamecam/levelgen/palette.h>
#include <gamecam/levelgen/random_level.h>
#include <gamecam/levelgen/seeded_random.h>

#include "feature_site.h"
#include "random_features.h"

namespace gamecam::game {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

constexpr std::uint64_t kLevelStream = 0x6c6576656c67656eull;  // "levelgen": the level's stream
constexpr double kCellMargin = 1.5;  // m kept free inside each cell's border: aisles of 3 m
constexpr double kTile = 2.0;        // m, floor checker tile
constexpr double kSlab = 5.0;        // m, ground slab thickness

/// What goes where, drawn before anything is built (the description names it).
struct Plan {
  int halfSize = 0;                // m, the perimeter's inner faces
  int cells = 0;                   // per side
  double wallHeight = 0;           // m, perimeter
  std::vector<int> cellOf;         // feature -> cell index
  std::vector<FeatureKind> kinds;  // feature -> kind
  std::vector<int> turns;          // feature -> quarter turns
};

template <typename T>
void Shuffle(std::vector<T>& v, SeededRandom& random) {  // Fisher-Yates
  for (std::size_t i = v.size(); i > 1; --i) {
    std::swap(v[i - 1], v[static_cast<std::size_t>(random.below(i))]);
  }
}

Plan Draw(SeededRandom& random) {
  Plan p;
  p.halfSize = static_cast<int>(random.range(25, 35));  // a 50-70 m courtyard
  p.cells = 2 * p.halfSize >= 64 ? 5 : 4;               // cells of 12.5-15.5 m
  p.wallHeight = random.centimetres(4.0, 7.0);
  std::vector<int> cells(static_cast<std::size_t>(p.cells * p.cells));
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<int>(i);
  Shuffle(cells, random);
  const int count = p.cells * p.cells - static_cast<int>(random.range(2, 4));  // some open ground
  // Every kind once, in a random order, then random kinds.
  std::vector<FeatureKind> kinds;
  for (int k = 0; k < kNumFeatureKinds; ++k) kinds.push_back(static_cast<FeatureKind>(k));
  Shuffle(kinds, random);
  while (static_cast<int>(kinds.size()) < count) {
    kinds.push_back(static_cast<FeatureKind>(random.below(kNumFeatureKinds)));
  }
  for (int i = 0; i < count; ++i) {
    p.cellOf.push_back(cells[static_cast<std::size_t>(i)]);
    p.kinds.push_back(kinds[static_cast<std::size_t>(i)]);
    p.turns.push_back(static_cast<int>(random.below(4)));
  }
  return p;
}

std::string Describe(std::uint64_t seed, const Plan& p) {
  const int side = 2 * p.halfSize;
  std::string text = "random courtyard of seed " + std::to_string(seed) + ": " +
                     std::to_string(side) + " x " + std::to_string(side) + " m, " +
                     std::to_string(p.cells) + " x " + std::to_string(p.cells) + " cells, " +
                     std::to_string(p.kinds.size()) + " features (";
  for (int k = 0; k < kNumFeatureKinds; ++k) {
    const auto n = std::count(p.kinds.begin(), p.kinds.end(), static_cast<FeatureKind>(k));
    text +=
        (k ? ", " : "") + std::to_string(n) + " " + FeatureKindName(static_cast<FeatureKind>(k));
  }
  return text + ")";
}

void Courtyard(LevelBuilder& b, Palette& m, const Plan& p) {
  const double h = p.halfSize, outer = h + 1;
  b.object("ground");
  const int light = m("ground_light");  // separate statements: MTL order is first use
  const int dark = m("ground_dark");
  b.checkerSlab(Vec3(-outer, -kSlab, -outer), Vec3(outer, 0, outer), kTile, light, dark);
  b.object("perimeter");  // 1 m thick, inner faces at +-h
  const int wall = m("perimeter");
  const double y = p.wallHeight;
  b.box(Vec3(-outer, 0, -outer), Vec3(-h, y, outer), wall);
  b.box(Vec3(h, 0, -outer), Vec3(outer, y, outer), wall);
  b.box(Vec3(-h, 0, -outer), Vec3(h, y, -h), wall);
  b.box(Vec3(-h, 0, h), Vec3(h, y, outer), wall);
}

std::string YawText(double yaw) { return std::to_string(std::llround(yaw)) + " deg"; }

}  // namespace

const char* FeatureKindName(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::Room:
      return "room";
    case FeatureKind::Corridor:
      return "corridor";
    case FeatureKind::PillarField:
      return "pillar_field";
    case FeatureKind::WallBehind:
      return "wall_behind";
    case FeatureKind::Ledge:
      return "ledge";
    case FeatureKind::Stairs:
      return "stairs";
    case FeatureKind::Stilts:
      return "stilts";
    case FeatureKind::Overhang:
      return "overhang";
  }
  return "room";
}

std::string RandomLevelName(std::uint64_t seed) { return "random_" + std::to_string(seed); }

RandomLevel BuildRandomLevel(std::uint64_t seed) {
  SeededRandom random(MixSeeds(seed, kLevelStream));
  const Plan plan = Draw(random);
  RandomLevel level{LevelBuilder(RandomLevelName(seed), Describe(seed, plan)), {}, {}, 0, 0};
  LevelBuilder& b = level.builder;
  b.setRegenerateCommand("levelgen --random " + std::to_string(seed));
  level.halfSize = plan.halfSize;
  level.cellSize = 2.0 * plan.halfSize / plan.cells;
  Palette palette(b);
  Courtyard(b, palette, plan);
  const double half = level.cellSize / 2 - kCellMargin;
  for (std::size_t i = 0; i < plan.kinds.size(); ++i) {
    const int cell = plan.cellOf[i];
    const Vec2 centre(-plan.halfSize + (cell % plan.cells + 0.5) * level.cellSize,
                      -plan.halfSize + (cell / plan.cells + 0.5) * level.cellSize);
    Feature feature;
    feature.kind = plan.kinds[i];
    feature.name = std::string(FeatureKindName(feature.kind)) + "_" + std::to_string(i + 1);
    FeatureSite site(b, palette, random, centre, plan.turns[i], half, feature, level.spawns);
    BuildFeature(feature.kind, site);
    level.features.push_back(std::move(feature));
  }
  for (std::size_t i = 0; i < level.spawns.size(); ++i) {
    const SpawnPoint& s = level.spawns[i];
    b.landmark("spawn_" + std::to_string(i + 1), s.feet,
               s.feature + ", " + s.note + ", yaw " + YawText(s.yawDeg));
  }
  return level;
}

}  // namespace gamecam::game
