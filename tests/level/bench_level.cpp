// bench_level: the per-frame geometry queries (one rayCast + one sphereContacts)
// against the tour and against the same layout split into ~100k and ~1M triangles, plus the
// ground-truth queries and the time to load the tour. Goal: <= 20 us per frame at 1M.
//
//   bench_level                        all benchmarks
//   bench_level --benchmark_filter=Frame
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <gamecam/bullet/world_queries.h>
#include <gamecam/game/collision_world.h>
#include <gamecam/game/level_loader.h>
#include <gamecam/levelgen/levels.h>

namespace {

using gamecam::game::CollisionWorld;
using V = Eigen::Vector3f;

const std::string kTour = std::string(GAMECAM_ASSETS_DIR) + "/levels/tour.obj";

/// Worlds by approximate triangle count (0: the committed tour), built once per process.
const CollisionWorld& World(std::int64_t triangles) {
  static std::map<std::int64_t, std::unique_ptr<CollisionWorld>> worlds;
  auto& world = worlds[triangles];
  if (!world) {
    const gamecam::render::SceneData scene =
        triangles == 0
            ? gamecam::game::LoadLevel(kTour)
            : gamecam::game::BuildDenseTour(static_cast<std::size_t>(triangles)).toSceneData();
    world = std::make_unique<CollisionWorld>(scene);
  }
  return *world;
}

struct Frame {
  V focus;   // player focus point
  V camera;  // third-person camera: 8 m at 30 deg behind
};

/// The tour's lanes walked at 5 m/s, 60 Hz, facing +X: 2000 frames of player + camera.
const std::vector<Frame>& Frames() {
  static const std::vector<Frame> frames = [] {
    struct Lane {
      V from, to;
    };
    const Lane lanes[] = {{V(-23, 0, -22), V(26.8f, 0, -22)},   {V(21, 0, -10), V(-5.65f, 0, -10)},
                          {V(-5.65f, 0, 4), V(10.15f, 0, 4)},   {V(10.15f, 0, 4), V(10.15f, 0, 13)},
                          {V(10.15f, 0, 13), V(-29.6f, 0, 13)}, {V(-29.6f, 3, 24), V(18, 3, 24)}};
    std::vector<Frame> out;
    for (const Lane& lane : lanes) {
      const float length = (lane.to - lane.from).norm();
      const int n = static_cast<int>(length / (5.0f / 60.0f));
      for (int i = 0; i < n; ++i) {
        const V feet = lane.from + (lane.to - lane.from) * (static_cast<float>(i) / n);
        const V focus = feet + V(0, 1.5f, 0);
        out.push_back({focus, focus + V(-6.93f, 4.0f, 0)});
      }
    }
    return out;
  }();
  return frames;
}

constexpr float kSphereRadius = 0.5f;  // m, a generous camera sphere

/// One camera-glue frame: the TPC ray from the focus to the camera and the camera's sphere.
void BM_Frame(benchmark::State& state) {
  const CollisionWorld& world = World(state.range(0));
  const auto& frames = Frames();
  gamecam::game::SphereContacts contacts;
  std::size_t i = 0, hits = 0, touching = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    const V toCamera = f.camera - f.focus;
    const float maxT = toCamera.norm();
    const auto t = world.rayCast(f.focus, toCamera / maxT, maxT);
    world.sphereContacts(f.camera, kSphereRadius, contacts);
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(contacts.avgPoint);
    hits += t.has_value();
    touching += contacts.count > 0;
  }
  state.counters["triangles"] = static_cast<double>(world.triangleCount());
  state.counters["ray_hit_frames_%"] = 100.0 * hits / std::max<std::size_t>(1, i);
  state.counters["sphere_contact_frames_%"] = 100.0 * touching / std::max<std::size_t>(1, i);
}
BENCHMARK(BM_Frame)->Arg(0)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

/// BM_Frame's queries through gamecam::bullet (the broadphase of the same btCollisionWorld,
/// the same exact triangle tests): what the demo pays now against CollisionWorld's own path.
void BM_FrameBulletAdapter(benchmark::State& state) {
  const CollisionWorld& world = World(state.range(0));
  const auto& frames = Frames();
  gamecam::bullet::SphereContacts contacts;
  std::size_t i = 0, hits = 0, touching = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    const V toCamera = f.camera - f.focus;
    const float maxT = toCamera.norm();
    const auto t = gamecam::bullet::rayCast(world.bulletWorld(), f.focus, toCamera / maxT, maxT);
    gamecam::bullet::sphereContacts(world.bulletWorld(), f.camera, kSphereRadius, contacts);
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(contacts.avgPoint);
    hits += t.has_value();
    touching += contacts.count > 0;
  }
  state.counters["ray_hit_frames_%"] = 100.0 * hits / std::max<std::size_t>(1, i);
  state.counters["sphere_contact_frames_%"] = 100.0 * touching / std::max<std::size_t>(1, i);
}
BENCHMARK(BM_FrameBulletAdapter)->Arg(0)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

/// The same, with the sphere grazing the floor (0.3 m above it): every frame has contacts,
/// about r^2 / cell^2 of them on the dense levels.
void BM_FrameInContact(benchmark::State& state) {
  const CollisionWorld& world = World(state.range(0));
  const auto& frames = Frames();
  gamecam::game::SphereContacts contacts;
  std::size_t i = 0, triangles = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    const V low = V(f.camera.x(), f.focus.y() - 1.2f, f.camera.z());
    const V toLow = low - f.focus;
    const float maxT = toLow.norm();
    const auto t = world.rayCast(f.focus, toLow / maxT, maxT);
    world.sphereContacts(low, kSphereRadius, contacts);
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(contacts.avgPoint);
    triangles += static_cast<std::size_t>(contacts.count);
  }
  state.counters["triangles"] = static_cast<double>(world.triangleCount());
  state.counters["contacts_per_frame"] =
      static_cast<double>(triangles) / std::max<std::size_t>(1, i);
}
BENCHMARK(BM_FrameInContact)->Arg(0)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

/// The ground truth per frame: occlusion of camera -> focus and the near-plane sphere's
/// penetration (inside test: three long rays through the level).
void BM_GroundTruth(benchmark::State& state) {
  const CollisionWorld& world = World(state.range(0));
  const auto& frames = Frames();
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(world.segmentBlocked(f.camera, f.focus));
    benchmark::DoNotOptimize(world.penetrationDepth(f.camera, 0.2f));
  }
  state.counters["triangles"] = static_cast<double>(world.triangleCount());
}
BENCHMARK(BM_GroundTruth)->Arg(0)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

/// Loading the tour: assimp + validation into SceneData, then the Bullet world.
void BM_LoadTour(benchmark::State& state) {
  for (auto _ : state) {
    const gamecam::render::SceneData scene = gamecam::game::LoadLevel(kTour);
    const CollisionWorld world(scene);
    benchmark::DoNotOptimize(world.triangleCount());
  }
}
BENCHMARK(BM_LoadTour)->Unit(benchmark::kMillisecond);

void BM_LoadTourSceneOnly(benchmark::State& state) {
  for (auto _ : state) {
    const gamecam::render::SceneData scene = gamecam::game::LoadLevel(kTour);
    benchmark::DoNotOptimize(scene.meshes.data());
  }
}
BENCHMARK(BM_LoadTourSceneOnly)->Unit(benchmark::kMillisecond);

/// Loading a level with its textures decoded (arg 0, Lenient: what rendering loads) or none
/// read (arg 1, Skip: what --no-render loads), the tour and TORCS's alpine-1 (torcs-data).
void LoadWithTextures(benchmark::State& state, const std::string& path) {
  gamecam::game::LevelLoadOptions options;
  options.textures = state.range(0) == 0 ? gamecam::game::TextureLoading::Lenient
                                         : gamecam::game::TextureLoading::Skip;
  options.warn = [](const std::string&) {};
  std::size_t textures = 0;
  for (auto _ : state) {
    const gamecam::render::SceneData scene = gamecam::game::LoadLevel(path, options);
    textures = scene.textures.size();
    benchmark::DoNotOptimize(scene.meshes.data());
  }
  state.counters["textures"] = static_cast<double>(textures);
}
void BM_LoadTourTextures(benchmark::State& state) { LoadWithTextures(state, kTour); }
BENCHMARK(BM_LoadTourTextures)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
void BM_LoadAlpine1Textures(benchmark::State& state) {
  LoadWithTextures(state, "/usr/share/games/torcs/tracks/road/alpine-1/alpine-1.acc");
}
BENCHMARK(BM_LoadAlpine1Textures)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// Building the Bullet world for 1M triangles (BVH construction).
void BM_BuildWorld1M(benchmark::State& state) {
  const gamecam::render::SceneData scene = gamecam::game::BuildDenseTour(1000000).toSceneData();
  for (auto _ : state) {
    const CollisionWorld world(scene);
    benchmark::DoNotOptimize(world.triangleCount());
  }
  state.counters["triangles"] = static_cast<double>(scene.triangleCount());
}
BENCHMARK(BM_BuildWorld1M)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
