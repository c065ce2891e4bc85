// update() and the report calls allocate nothing, with the ray and sphere reports and with
// the swept-sphere line of sight (smart) and its sweeps: the global operator new is
// replaced by a counting one for this binary.
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include <gamecam/game_camera.h>

namespace {
bool counting = false;
long allocations = 0;
int* volatile escaped = nullptr;  // keeps the compiler from eliding new/delete pairs
}  // namespace

void* operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace gamecam {
namespace {

TEST(GameCameraUpdate, AllocatesNothingInAnyMode) {
  GameCamera camera;
  camera.initialize(16.0f / 9.0f, 50.0f);
  PadInput pad;
  pad.rightStick = {0.2f, 0.3f};
  pad.dpadDown = true;
  const long before = allocations;  // counted by earlier tests of this binary
  counting = true;
  for (int i = 0; i < 3000; ++i) {
    if (i % 1000 == 0) camera.setMode(static_cast<CamMode>((i / 1000) % kNumModes));
    const Eigen::Vector3f player(0.01f * i, 1.0f, 0.0f);
    camera.update(1.0f / 60 + 0.001f * (i % 7), player, {1.0f, 0.1f, 0.01f * i}, pad);
    const Ray r = camera.intersectionRay();
    if (r.maxT > 0) camera.setRayCastParameter(0.5f * r.maxT);
    const BoundingSphere s = camera.boundingSphere();
    camera.setCollisionParameter(s.center + Eigen::Vector3f(0, -0.1f, 0), s.center);
    (void)camera.viewMatrix();
    (void)camera.desiredPose();
  }
  counting = false;
  EXPECT_EQ(allocations - before, 0);
}

TEST(GameCameraUpdate, AllocatesNothingInAnyModeWithSmartSweepsReported) {
  GameCamera camera;
  camera.setAvoidance(Avoidance::LineOfSight);
  camera.initialize(16.0f / 9.0f, 50.0f);
  PadInput pad;
  pad.rightStick = {0.2f, 0.3f};
  const long before = allocations;  // counted by earlier tests of this binary
  counting = true;
  for (int i = 0; i < 3000; ++i) {
    if (i % 500 == 0) camera.setMode(static_cast<CamMode>((i / 500) % kNumModes));
    const Eigen::Vector3f player(0.01f * i, 1.0f, 0.0f);
    camera.update(1.0f / 60 + 0.001f * (i % 7), player, {1.0f, 0.1f, 0.01f * i}, pad);
    for (SweepKind k :
         {SweepKind::Desired, SweepKind::Current, SweepKind::Ahead, SweepKind::Path}) {
      const SphereSweep s = camera.sphereSweep(k);
      camera.setSweepResult(k, (i % 3 == 0 ? 0.5f : 1.0f) * (s.to - s.from).norm());
    }
    (void)camera.viewMatrix();
    (void)camera.desiredPose();
  }
  counting = false;
  EXPECT_EQ(allocations - before, 0);
  EXPECT_GT(camera.diagnostics().lineOfSightClamps, 0u);  // the clamp ran too
}

TEST(GameCameraUpdate, TheAllocationCounterWorks) {
  counting = true;
  const long before = allocations;
  escaped = new int(3);
  counting = false;
  EXPECT_EQ(allocations, before + 1);
  delete escaped;
}

}  // namespace
}  // namespace gamecam
