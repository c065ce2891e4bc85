// Cost of GameCamera::update() with the swept-sphere line of sight: both sphere sweeps
// reported every frame (a contact on every third, so the limit, its release and the clamp all
// run), next to BM_Update in bench_camera.cpp, which reports a ray and a sphere instead.
// Linked into bench_camera: run build/tests/camera/bench_camera.
#include <cmath>

#include <benchmark/benchmark.h>

#include <gamecam/game_camera.h>

namespace {

void BM_UpdateWithSweeps(benchmark::State& state) {
  const auto mode = static_cast<gamecam::CamMode>(state.range(0));
  const float dt = 1.0f / static_cast<float>(state.range(1));
  gamecam::GameCamera camera;
  camera.setMode(mode);
  gamecam::PadInput pad;
  pad.rightStick = {0.0f, 0.1f};
  Eigen::Vector3f player(0, 1, 0);
  float yaw = 0.0f;
  int frame = 0;
  for (auto _ : state) {
    player.x() += 0.05f;
    yaw += 0.01f;
    camera.update(dt, player, {std::cos(yaw), 0.0f, std::sin(yaw)}, pad);
    for (gamecam::SweepKind k : {gamecam::SweepKind::Desired, gamecam::SweepKind::Current,
                                 gamecam::SweepKind::Ahead, gamecam::SweepKind::Path}) {
      const gamecam::SphereSweep s = camera.sphereSweep(k);
      camera.setSweepResult(k, (frame % 3 == 0 ? 0.8f : 1.0f) * (s.to - s.from).norm());
    }
    ++frame;
    benchmark::DoNotOptimize(camera.viewMatrix());
  }
  state.SetLabel(mode == gamecam::CamMode::FirstPerson   ? "first person, sweeps"
                 : mode == gamecam::CamMode::ThirdPerson ? "third person, sweeps"
                                                         : "isometric, sweeps");
}
// Modes 0..2 at 60 Hz (4 sub-steps of 1/240 s) and at 240 Hz (1 sub-step), as BM_Update.
BENCHMARK(BM_UpdateWithSweeps)->ArgsProduct({{0, 1, 2}, {60, 240}});

}  // namespace
