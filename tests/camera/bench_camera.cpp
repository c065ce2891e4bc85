// Cost of GameCamera::update() in each mode with a ray and a sphere report per frame, with the
// line of sight's four sphere sweeps reported, and under the default strategy (Smart) with every
// query it publishes reported, next to a baseline measured in the same run: building one
// look-at view matrix with Eigen. Run: build/tests/camera/bench_camera
#include <cmath>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>

#include <gamecam/game_camera.h>

#include "control_routines.h"
#include "view_matrices.h"

namespace {

void BM_BaselineLookAtMatrix(benchmark::State& state) {
  Eigen::Vector3d eye(1, 2, 3);
  for (auto _ : state) {
    eye.x() += 1e-6;
    Eigen::Matrix4f m =
        gamecam::detail::lookAlong(eye, gamecam::detail::lookDirection(30.0, -20.0)).cast<float>();
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_BaselineLookAtMatrix);

// Drives update() as a walking, turning player would, with `report` answering the camera's
// queries after each update (under `avoidance` when given), and labels the run with the mode
// and `what`.
template <typename Report>
void runUpdates(benchmark::State& state, const char* what, Report report,
                std::optional<gamecam::Avoidance> avoidance = std::nullopt) {
  const auto mode = static_cast<gamecam::CamMode>(state.range(0));
  const float dt = 1.0f / static_cast<float>(state.range(1));
  gamecam::GameCamera camera;
  camera.setMode(mode);
  if (avoidance) camera.setAvoidance(*avoidance);
  gamecam::PadInput pad;
  pad.rightStick = {0.0f, 0.1f};
  Eigen::Vector3f player(0, 1, 0);
  float yaw = 0.0f;
  int frame = 0;
  for (auto _ : state) {
    player.x() += 0.05f;
    yaw += 0.01f;
    camera.update(dt, player, {std::cos(yaw), 0.0f, std::sin(yaw)}, pad);
    report(camera, frame++);
    benchmark::DoNotOptimize(camera.viewMatrix());
  }
  state.SetLabel(std::string(mode == gamecam::CamMode::FirstPerson   ? "first person"
                             : mode == gamecam::CamMode::ThirdPerson ? "third person"
                                                                     : "isometric") +
                 what);
}

// A ray and a sphere report per frame.
void BM_Update(benchmark::State& state) {
  runUpdates(state, "", [](gamecam::GameCamera& camera, int) {
    const gamecam::Ray r = camera.intersectionRay();
    if (r.maxT > 0) camera.setRayCastParameter(0.8f * r.maxT);
    const gamecam::BoundingSphere s = camera.boundingSphere();
    camera.setCollisionParameter(s.center + Eigen::Vector3f(0, -0.2f, 0), s.center);
  });
}
// Modes 0..2 at 60 Hz (4 sub-steps of 1/240 s) and at 240 Hz (1 sub-step).
BENCHMARK(BM_Update)->ArgsProduct({{0, 1, 2}, {60, 240}});

// The swept-sphere line of sight (smart): all four sweeps reported every frame, a contact on
// every third, so the limit, its release and the clamp all run.
void BM_UpdateWithSweeps(benchmark::State& state) {
  runUpdates(state, ", sweeps", [](gamecam::GameCamera& camera, int frame) {
    for (gamecam::SweepKind k : {gamecam::SweepKind::Desired, gamecam::SweepKind::Current,
                                 gamecam::SweepKind::Ahead, gamecam::SweepKind::Path}) {
      const gamecam::SphereSweep s = camera.sphereSweep(k);
      camera.setSweepResult(k, (frame % 3 == 0 ? 0.8f : 1.0f) * (s.to - s.from).norm());
    }
  });
}
BENCHMARK(BM_UpdateWithSweeps)->ArgsProduct({{0, 1, 2}, {60, 240}});

// The default strategy (Avoidance::Smart: line of sight, viewpoint search, guard) with every
// query reported every frame: the line of sight's sweeps, the guard's motion sweep (a contact
// with a normal on every fourth frame) and every view probe (on every third frame a probe
// stops short with two targets hidden), so the search scores, swings and keeps out.
void BM_UpdateSmart(benchmark::State& state) {
  runUpdates(
      state, ", smart, every query",
      [](gamecam::GameCamera& camera, int frame) {
        for (gamecam::SweepKind k : {gamecam::SweepKind::Desired, gamecam::SweepKind::Current,
                                     gamecam::SweepKind::Ahead, gamecam::SweepKind::Path}) {
          const gamecam::SphereSweep s = camera.sphereSweep(k);
          camera.setSweepResult(k, (frame % 3 == 0 ? 0.8f : 1.0f) * (s.to - s.from).norm());
        }
        const gamecam::SphereSweep m = camera.sphereSweep(gamecam::SweepKind::Motion);
        camera.setSweepResult(gamecam::SweepKind::Motion,
                              (frame % 4 == 0 ? 0.5f : 1.0f) * (m.to - m.from).norm(),
                              Eigen::Vector3f(0, 1, 0));
        for (int i = 0; i < camera.viewProbeCount(); ++i) {
          const gamecam::ViewProbe& p = camera.viewProbe(i);
          const bool short_ = (frame + i) % 3 == 0;
          camera.setViewProbeResult(i, (short_ ? 0.6f : 1.0f) * (p.to - p.from).norm(),
                                    short_ ? 0b101u : 0u);
        }
      },
      gamecam::Avoidance::Smart);
}
BENCHMARK(BM_UpdateSmart)->ArgsProduct({{0, 1, 2}, {60, 240}});

}  // namespace

BENCHMARK_MAIN();
