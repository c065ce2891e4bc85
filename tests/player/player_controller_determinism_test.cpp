// Tests that PlayerController repeats itself bit for bit and moves alike at 30, 60 and 144 Hz.
#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include <gamecam/game/player_controller.h>

#include "box_world.h"
#include "course.h"

namespace gamecam::game::test {
namespace {

// What one frame of the course leaves: the player's whole observable state.
struct Frame {
  Eigen::Vector3f feet, velocity;
  float yaw, pitch;
  bool onGround;
};

// Walks the course script at `hz` in a fresh world; returns every frame, or only the frames that
// end a segment when `segmentEndsOnly`.
std::vector<Frame> walkCourse(float hz, bool segmentEndsOnly) {
  BoxWorld level;
  buildCourse(level);
  PlayerController player(level.world(), PlayerSettings{}, courseStart(), courseStartYaw());
  std::vector<Frame> frames;
  for (const CourseSegment& segment : courseScript()) {
    const long count = std::lround(segment.seconds * hz);
    for (long i = 0; i < count; ++i) {
      player.update(1.0f / hz, segment.input);
      if (!segmentEndsOnly || i == count - 1) {
        frames.push_back({player.feetPosition(), player.velocity(), player.yawDeg(),
                          player.pitchDeg(), player.onGround()});
      }
    }
  }
  return frames;
}

bool bitIdentical(const Frame& a, const Frame& b) {
  return std::memcmp(a.feet.data(), b.feet.data(), sizeof(float) * 3) == 0 &&
         std::memcmp(a.velocity.data(), b.velocity.data(), sizeof(float) * 3) == 0 &&
         std::memcmp(&a.yaw, &b.yaw, sizeof(float)) == 0 &&
         std::memcmp(&a.pitch, &b.pitch, sizeof(float)) == 0 && a.onGround == b.onGround;
}

TEST(PlayerControllerDeterminism, TwoRunsOfTheSameInputAreBitIdentical) {
  const std::vector<Frame> first = walkCourse(60, false);
  const std::vector<Frame> second = walkCourse(60, false);
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    ASSERT_TRUE(bitIdentical(first[i], second[i])) << "frames differ first at " << i;
  }
}

TEST(PlayerControllerDeterminism, TheCourseVisitsItsFeatures) {
  // Guards the next test: the course must really climb, fall and hit walls.
  const std::vector<Frame> frames = walkCourse(60, false);
  float maxY = 0;
  int airborne = 0;
  for (const Frame& f : frames) {
    maxY = std::fmax(maxY, f.feet.y());
    airborne += f.onGround ? 0 : 1;
  }
  EXPECT_GT(maxY, 1.5f) << "never got onto the plateau";
  EXPECT_GT(airborne, 60) << "never fell or jumped for long";
  EXPECT_TRUE(frames.back().onGround);
}

class PlayerControllerFrameRate : public ::testing::TestWithParam<float> {};

TEST_P(PlayerControllerFrameRate, WalksTheCourseLikeSixtyHertzWithinFiveMillimetres) {
  const std::vector<Frame> reference = walkCourse(60, true);
  const std::vector<Frame> other = walkCourse(GetParam(), true);
  ASSERT_EQ(reference.size(), other.size());
  for (size_t i = 0; i < reference.size(); ++i) {
    EXPECT_LT((reference[i].feet - other[i].feet).norm(), 5e-3f)
        << "segment " << i << ": " << reference[i].feet.transpose() << " vs "
        << other[i].feet.transpose();
    EXPECT_NEAR(reference[i].yaw, other[i].yaw, 1e-3f) << "segment " << i;
    EXPECT_EQ(reference[i].onGround, other[i].onGround) << "segment " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Rates, PlayerControllerFrameRate, ::testing::Values(30.0f, 50.0f, 144.0f),
                         [](const ::testing::TestParamInfo<float>& info) {
                           return std::to_string(static_cast<int>(info.param)) + "Hz";
                         });

}  // namespace
}  // namespace gamecam::game::test
