// bench_player: cost of PlayerController::update on the test course, next to single Bullet queries.
#include <cmath>
#include <cstddef>
#include <vector>

#include <benchmark/benchmark.h>

#include <gamecam/game/player_controller.h>

#include "box_world.h"
#include "course.h"

namespace gamecam::game::test {
namespace {

constexpr float kHz = 60;

// One update per iteration, walking the course script at 60 Hz over and over (a teleport back
// to the start every lap).
void BM_PlayerUpdateWalkingTheCourse(benchmark::State& state) {
  BoxWorld level;
  buildCourse(level);
  PlayerController player(level.world(), PlayerSettings{}, courseStart(), courseStartYaw());
  std::vector<PlayerInput> frames;
  for (const CourseSegment& segment : courseScript()) {
    for (long i = 0; i < std::lround(segment.seconds * kHz); ++i) frames.push_back(segment.input);
  }
  size_t frame = 0;
  for (auto _ : state) {
    player.update(1 / kHz, frames[frame]);
    benchmark::DoNotOptimize(player.feetPosition());
    if (++frame == frames.size()) {
      frame = 0;
      player.teleport(courseStart(), courseStartYaw());
    }
  }
  state.counters["frames_per_lap"] = static_cast<double>(frames.size());
}
BENCHMARK(BM_PlayerUpdateWalkingTheCourse);

// One update per iteration of a player standing still on the course floor.
void BM_PlayerUpdateStandingStill(benchmark::State& state) {
  BoxWorld level;
  buildCourse(level);
  PlayerController player(level.world(), PlayerSettings{}, courseStart(), courseStartYaw());
  const PlayerInput idle;
  for (auto _ : state) {
    player.update(1 / kHz, idle);
    benchmark::DoNotOptimize(player.feetPosition());
  }
}
BENCHMARK(BM_PlayerUpdateStandingStill);

// Baseline: one convexSweepTest of the player's capsule, 8.3 cm (one 60 Hz step at walking
// speed) along the course floor next to a wall, the query an update is built from.
void BM_BaselineOneCapsuleSweep(benchmark::State& state) {
  BoxWorld level;
  buildCourse(level);
  const PlayerSettings settings;
  btCapsuleShape capsule(settings.radius, settings.height - 2 * settings.radius);
  btTransform from = btTransform::getIdentity(), to = btTransform::getIdentity();
  from.setOrigin(btVector3(19.5f, settings.height / 2 + 0.005f, 0));
  to.setOrigin(btVector3(19.5f, settings.height / 2 + 0.005f, 5.0f / 60));
  for (auto _ : state) {
    btCollisionWorld::ClosestConvexResultCallback callback(from.getOrigin(), to.getOrigin());
    level.world().convexSweepTest(&capsule, from, to, callback, -settings.skinWidth);
    benchmark::DoNotOptimize(callback.m_closestHitFraction);
  }
}
BENCHMARK(BM_BaselineOneCapsuleSweep);

// Baseline: one convexSweepTest of the player's capsule down onto the course floor (a sweep
// that hits costs several times one that does not: Bullet's conservative advancement runs GJK
// per triangle until contact).
void BM_BaselineOneCapsuleSweepLanding(benchmark::State& state) {
  BoxWorld level;
  buildCourse(level);
  const PlayerSettings settings;
  btCapsuleShape capsule(settings.radius, settings.height - 2 * settings.radius);
  btTransform from = btTransform::getIdentity(), to = btTransform::getIdentity();
  from.setOrigin(btVector3(-17, settings.height / 2 + 0.1f, 1));
  to.setOrigin(btVector3(-17, settings.height / 2 - 0.25f, 1));
  for (auto _ : state) {
    btCollisionWorld::ClosestConvexResultCallback callback(from.getOrigin(), to.getOrigin());
    level.world().convexSweepTest(&capsule, from, to, callback, -settings.skinWidth);
    benchmark::DoNotOptimize(callback.m_closestHitFraction);
  }
}
BENCHMARK(BM_BaselineOneCapsuleSweepLanding);

// Baseline: one closest-hit rayTest down onto the course floor.
void BM_BaselineOneRay(benchmark::State& state) {
  BoxWorld level;
  buildCourse(level);
  const btVector3 from(0, 1, 5), to(0, -1, 5);
  for (auto _ : state) {
    btCollisionWorld::ClosestRayResultCallback callback(from, to);
    level.world().rayTest(from, to, callback);
    benchmark::DoNotOptimize(callback.m_closestHitFraction);
  }
}
BENCHMARK(BM_BaselineOneRay);

}  // namespace
}  // namespace gamecam::game::test

BENCHMARK_MAIN();
