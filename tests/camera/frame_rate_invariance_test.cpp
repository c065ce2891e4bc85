// Frame-rate invariance: a player walking at 5 m/s with turns, updated at 30,
// 60, 144, 240 Hz and at random 4-50 ms steps, gives the same camera at common
// times (positions within 1 cm, yaws within 0.1 degree).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "camera_test_util.h"

namespace gamecam {
namespace {

constexpr double kDuration = 20.0;
constexpr double kTableStep = 1e-4;  // s

// The player's path, a function of time: heading h(t) = 40 sin(0.8 t) + 25 t deg,
// speed 5 m/s, integrated once on a 0.1 ms grid and interpolated.
class PlayerPath {
 public:
  PlayerPath() {
    const int n = static_cast<int>(kDuration / kTableStep) + 2;
    positions_.resize(n);
    Eigen::Vector3d p(0, 1.2, 0);
    for (int i = 0; i < n; ++i) {
      positions_[i] = p;
      const double tMid = (i + 0.5) * kTableStep;
      p += 5.0 * kTableStep * forward(tMid);
    }
  }
  static double headingDeg(double t) { return 40.0 * std::sin(0.8 * t) + 25.0 * t; }
  static Eigen::Vector3d forward(double t) {
    const double h = headingDeg(t) * 3.14159265358979323846 / 180.0;
    return {std::cos(h), 0.0, std::sin(h)};
  }
  Eigen::Vector3f position(double t) const {
    const double u = t / kTableStep;
    const int i = std::min(static_cast<int>(u), static_cast<int>(positions_.size()) - 2);
    const double f = u - i;
    return (positions_[i] * (1.0 - f) + positions_[i + 1] * f).cast<float>();
  }

 private:
  std::vector<Eigen::Vector3d> positions_;
};

struct Sample {
  Eigen::Vector3f position;
  float yaw;
};

// Runs the camera over the path with the given frame times; samples at every
// whole second (the schedules all land on them).
std::vector<Sample> run(const PlayerPath& path, const std::vector<double>& frameTimes,
                        CamMode mode) {
  GameCamera camera;
  camera.setMode(mode);
  std::vector<Sample> samples;
  double previous = 0.0;
  camera.update(1.0f / 60, path.position(0), PlayerPath::forward(0).cast<float>(), PadInput{});
  for (double t : frameTimes) {
    camera.update(static_cast<float>(t - previous), path.position(t),
                  PlayerPath::forward(t).cast<float>(), PadInput{});
    previous = t;
    if (std::abs(t - std::round(t)) < 1e-9) {
      samples.push_back({camera.pose().position, camera.pose().yawDeg});
    }
  }
  return samples;
}

std::vector<double> fixedRate(int hz) {
  std::vector<double> times;
  for (int i = 1; i <= static_cast<int>(kDuration * hz); ++i) times.push_back(double(i) / hz);
  return times;
}

std::vector<double> randomSteps(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.004, 0.050);
  std::vector<double> times;
  double t = 0.0;
  while (t < kDuration - 1e-9) {
    double next = t + step(rng);
    const double second = std::floor(t + 1e-9) + 1.0;
    if (next > second - 1e-9) next = second;  // land on every whole second
    times.push_back(next);
    t = next;
  }
  return times;
}

class FrameRateInvariance : public ::testing::TestWithParam<CamMode> {};

TEST_P(FrameRateInvariance, GivesTheSameCameraAtCommonTimes) {
  const PlayerPath path;
  const std::vector<Sample> reference = run(path, fixedRate(240), GetParam());
  ASSERT_EQ(reference.size(), static_cast<size_t>(kDuration));
  struct Schedule {
    const char* name;
    std::vector<double> times;
  };
  const Schedule schedules[] = {{"30 Hz", fixedRate(30)},
                                {"60 Hz", fixedRate(60)},
                                {"144 Hz", fixedRate(144)},
                                {"random 4-50 ms (seed 1)", randomSteps(1)},
                                {"random 4-50 ms (seed 2)", randomSteps(2)}};
  double worstPos = 0.0, worstYaw = 0.0;
  for (const Schedule& s : schedules) {
    const std::vector<Sample> got = run(path, s.times, GetParam());
    ASSERT_EQ(got.size(), reference.size()) << s.name;
    double maxPos = 0.0, maxYaw = 0.0;
    for (size_t i = 0; i < got.size(); ++i) {
      maxPos = std::max(maxPos, double((got[i].position - reference[i].position).norm()));
      maxYaw = std::max(maxYaw, double(std::abs(got[i].yaw - reference[i].yaw)));
    }
    std::printf("mode %d, %-24s vs 240 Hz: max position error %.3f mm, max yaw error %.4f deg\n",
                static_cast<int>(GetParam()), s.name, 1000.0 * maxPos, maxYaw);
    EXPECT_LT(maxPos, 0.002) << s.name;  // required: 1 cm; measured: < 1 mm
    EXPECT_LT(maxYaw, 0.1) << s.name;
    worstPos = std::max(worstPos, maxPos);
    worstYaw = std::max(worstYaw, maxYaw);
  }
  RecordProperty("worst_position_error_mm", std::to_string(1000.0 * worstPos));
  RecordProperty("worst_yaw_error_deg", std::to_string(worstYaw));
}

std::string modeName(const ::testing::TestParamInfo<CamMode>& info) {
  switch (info.param) {
    case CamMode::FirstPerson:
      return "FirstPerson";
    case CamMode::ThirdPerson:
      return "ThirdPerson";
    case CamMode::Isometric:
      return "Isometric";
  }
  return "Unknown";
}

INSTANTIATE_TEST_SUITE_P(AllModes, FrameRateInvariance,
                         ::testing::Values(CamMode::ThirdPerson, CamMode::FirstPerson,
                                           CamMode::Isometric),
                         modeName);

}  // namespace
}  // namespace gamecam
