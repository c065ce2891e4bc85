// The documented bounds end to end: `gamecam play` refuses a level above kMaxLevelTriangles
// and a script above kMaxScriptEvents with exit 2 and a message naming the file, having taken
// a small part of the memory such a level or script would need.
#include <string>
#include <sys/resource.h>

#include <gtest/gtest.h>

#include <gamecam/game/level_bounds.h>
#include <gamecam/game/script.h>

#include "../level/instanced_gltf.h"
#include "demo_test_support.h"

namespace gamecam::game {
namespace {

using test::runGamecam;

// The largest resident set of the children this test process has waited for, MiB.
double ChildrenPeakMiB() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

TEST(Bounds, PlayRefusesALevelAboveTheTriangleBoundBeforeBuildingIt) {
  const auto dir = test::tempDir("bounds_level");
  // 2,001 nodes placing one mesh of 1,000 triangles: 2,001,000 triangles from a 0.1 MB file
  const auto level = test::WriteInstancedGltf(
      dir, 1000, static_cast<std::uint32_t>(kMaxLevelTriangles / 1000) + 1);
  const auto script = dir / "big.yaml";
  std::ofstream(script) << "level: instanced.gltf\nduration: 1\ntimeline: []\n";
  std::string out;
  EXPECT_EQ(
      runGamecam("play " + script.string() + " --no-render --out " + (dir / "out").string(), &out),
      2);
  EXPECT_NE(out.find(level.string() + ": the level has at least 2001000 triangles"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("more than the 2000000 gamecam loads"), std::string::npos) << out;
  // One mesh fewer is built and played headless at a peak of 239 MiB; refused, 18 MiB.
  EXPECT_LT(ChildrenPeakMiB(), 100.0);
}

TEST(Bounds, PlayRefusesAScriptAboveTheEventBound) {
  const auto dir = test::tempDir("bounds_script");
  std::string text = "level: " + std::string(GAMECAM_SOURCE_DIR) +
                     "/assets/levels/tour.obj\nduration: 500\ntimeline:\n";
  for (std::size_t i = 0; i <= kMaxScriptEvents; ++i) {
    text += "  - {at: " + std::to_string(i * 0.02) + ", left_stick: [0, " + (i % 2 ? "1" : "0.5") +
            "]}\n";
  }
  const auto script = dir / "long.yaml";
  std::ofstream(script) << text;
  std::string out;
  EXPECT_EQ(
      runGamecam("play " + script.string() + " --no-render --out " + (dir / "out").string(), &out),
      2);
  EXPECT_NE(out.find(script.string() + ":" + std::to_string(4 + kMaxScriptEvents) +
                     ":5: error: the timeline has more than 20000 events"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace gamecam::game
