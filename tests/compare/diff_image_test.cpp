// Tests of the diff image's colours.
#include <stdexcept>

#include <gtest/gtest.h>

#include <gamecam/render/diff_image.h>
#include <gamecam/render/png_io.h>

#include "compare_test_images.h"
#include "synthetic_frame.h"

namespace gamecam::render {
namespace {

using testing::makeSyntheticFrame;

const std::uint8_t* pixel(const Image& image, int x, int y) {
  return &image.rgba[(std::size_t(y) * image.width + x) * 4];
}

TEST(DiffImage, DimsUnchangedPixelsToGrey) {
  const Image a = makeSyntheticFrame(160, 90);
  const Image diff = makeDiffImage(a, a);
  for (int i = 0; i < 160 * 90; i += 37) {
    const std::uint8_t* p = &diff.rgba[std::size_t(i) * 4];
    EXPECT_EQ(p[0], p[1]);
    EXPECT_EQ(p[1], p[2]);
    EXPECT_GE(p[0], 40);
    EXPECT_LE(p[0], 130);
  }
}

TEST(DiffImage, PaintsDifferencesFromMagentaToRedByMagnitude) {
  Image expected = makeSyntheticFrame(160, 90);
  Image actual = expected;
  testing::setPixel(expected, 10, 10, 100, 100, 100);
  testing::setPixel(actual, 10, 10, 110, 100, 100);  // delta 10, just over the threshold 8
  testing::setPixel(expected, 20, 10, 0, 0, 0);
  testing::setPixel(actual, 20, 10, 255, 0, 0);  // delta 255
  testing::setPixel(expected, 30, 10, 100, 100, 100);
  testing::setPixel(actual, 30, 10, 103, 100, 100);  // delta 3: tolerated
  const Image diff = makeDiffImage(actual, expected);
  const std::uint8_t* small = pixel(diff, 10, 10);
  const std::uint8_t* large = pixel(diff, 20, 10);
  const std::uint8_t* tolerated = pixel(diff, 30, 10);
  EXPECT_EQ(small[0], 255);
  EXPECT_EQ(small[1], 0);
  EXPECT_GT(small[2], 150);  // nearly magenta
  EXPECT_EQ(large[0], 255);
  EXPECT_EQ(large[1], 0);
  EXPECT_EQ(large[2], 0);  // red
  EXPECT_EQ(tolerated[0], tolerated[1]);
  EXPECT_GT(tolerated[2], tolerated[0] + 40);  // a blue cast
}

TEST(DiffImage, OutlinesTheWorstBlockInYellow) {
  const Image actual = makeSyntheticFrame(320, 180);
  const Image expected = testing::withPillar(actual, 100, 60, 12, 40);
  const Image diff = makeDiffImage(actual, expected);
  const CompareResult r = compareImages(actual, expected);
  const std::uint8_t* corner = pixel(diff, r.worstBlockX - 1, r.worstBlockY - 1);
  EXPECT_EQ(corner[0], 255);
  EXPECT_EQ(corner[1], 230);
  EXPECT_EQ(corner[2], 0);
  const std::uint8_t* inside = pixel(diff, 105, 80);  // the pillar itself is red
  EXPECT_EQ(inside[0], 255);
  EXPECT_EQ(inside[1], 0);
}

TEST(DiffImage, RefusesImagesOfDifferentSizes) {
  EXPECT_THROW(makeDiffImage(makeSyntheticFrame(64, 32), makeSyntheticFrame(32, 32)),
               std::invalid_argument);
}

}  // namespace
}  // namespace gamecam::render
