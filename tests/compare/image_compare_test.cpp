// Tests of the golden-image comparator's verdicts and figures.
#include <stdexcept>

#include <gtest/gtest.h>

#include <gamecam/render/image_compare.h>

#include "compare_test_images.h"
#include "synthetic_frame.h"

namespace gamecam::render {
namespace {

using testing::makeSyntheticFrame;

TEST(CompareImages, CallsIdenticalImagesIdentical) {
  const Image a = makeSyntheticFrame(640, 360);
  const CompareResult r = compareImages(a, a);
  EXPECT_EQ(r.verdict, CompareVerdict::Identical);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.changedPixels, 0);
  EXPECT_EQ(r.maxChannelDelta, 0);
}

TEST(CompareImages, PassesAFewPixelsOffBySmallDeltas) {
  const Image expected = makeSyntheticFrame(640, 360);
  Image actual = expected;
  // 40 scattered pixels off by 1..6 in one channel.
  for (int i = 0; i < 40; ++i) {
    testing::addToPixel(actual, (i * 97) % 640, (i * 53) % 360, i % 3, 1 + i % 6);
  }
  const CompareResult r = compareImages(actual, expected);
  EXPECT_EQ(r.verdict, CompareVerdict::WithinTolerance) << r.reason;
  EXPECT_EQ(r.changedPixels, 40);
  EXPECT_EQ(r.differingPixels, 0);
  EXPECT_EQ(r.maxChannelDelta, 6);
}

TEST(CompareImages, PassesLlvmpipeLikeNoiseEverywhere) {
  // Every pixel's shading off by up to 2 levels, plus a one-pixel-wide line of pixels that
  // flipped to the neighbouring triangle's colour along a long diagonal edge.
  const Image expected = makeSyntheticFrame(640, 360);
  Image actual = testing::withShadingNoise(expected, 2);
  for (int x = 0; x < 640; x += 2) testing::setPixel(actual, x, 20 + x / 2, 255, 255, 255);
  const CompareResult r = compareImages(actual, expected);
  EXPECT_EQ(r.verdict, CompareVerdict::WithinTolerance) << r.reason;
  EXPECT_GT(r.changedPixels, 640 * 360 / 2);
  EXPECT_EQ(r.differingPixels, 320);
  EXPECT_LT(r.worstBlockFraction, 0.1);
}

TEST(CompareImages, FailsAOnePixelShiftOfTheWholeImage) {
  const Image expected = makeSyntheticFrame(640, 360);
  const Image actual = testing::shiftedRight(expected, 1);
  const CompareResult r = compareImages(actual, expected);
  EXPECT_EQ(r.verdict, CompareVerdict::Different);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.differingFraction, 0.02) << r.reason;
  EXPECT_NE(r.reason.find("limit is 0.5 %"), std::string::npos) << r.reason;
}

TEST(CompareImages, FailsAMissingPillarThroughTheBlockLimitAlone) {
  // A 12x40 pixel pillar in the golden is missing from the actual frame: 480 pixels, 0.21 %
  // of 640x360, under the global limit of 0.5 %.
  const Image actual = makeSyntheticFrame(640, 360);
  const Image expected = testing::withPillar(actual, 300, 150, 12, 40);
  const CompareTolerance tolerance;
  const CompareResult r = compareImages(actual, expected, tolerance);
  EXPECT_EQ(r.verdict, CompareVerdict::Different);
  EXPECT_EQ(r.differingPixels, 480);
  EXPECT_LT(r.differingFraction, tolerance.maxDifferingFraction);
  EXPECT_DOUBLE_EQ(r.worstBlockFraction, 12.0 * 16.0 / 256.0);
  EXPECT_GE(r.worstBlockX, 300 - 4);
  EXPECT_LE(r.worstBlockX, 300);
  EXPECT_GE(r.worstBlockY, 150);
  EXPECT_LE(r.worstBlockY + r.worstBlockHeight, 190);
  EXPECT_NE(r.reason.find("concentrated"), std::string::npos) << r.reason;
}

TEST(CompareImages, WouldPassTheMissingPillarWithoutTheBlockLimit) {
  // The same change with the block limit switched off: shows the global limit alone misses it.
  const Image actual = makeSyntheticFrame(640, 360);
  const Image expected = testing::withPillar(actual, 300, 150, 12, 40);
  CompareTolerance noBlockLimit;
  noBlockLimit.maxBlockFraction = 1.0;
  EXPECT_TRUE(compareImages(actual, expected, noBlockLimit).passed());
}

TEST(CompareImages, FailsImagesOfAnotherSize) {
  const CompareResult r = compareImages(makeSyntheticFrame(640, 360), makeSyntheticFrame(640, 352));
  EXPECT_EQ(r.verdict, CompareVerdict::SizeMismatch);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.reason, "the actual image is 640x360 but the expected image is 640x352");
}

TEST(CompareImages, ReportsMeanAndMaxDeltas) {
  Image expected;
  expected.width = 2;
  expected.height = 1;
  expected.rgba = {10, 10, 10, 255, 10, 10, 10, 255};
  Image actual = expected;
  actual.rgba[0] = 50;  // one channel off by 40: mean over 8 channels is 5
  const CompareResult r = compareImages(actual, expected);
  EXPECT_EQ(r.maxChannelDelta, 40);
  EXPECT_DOUBLE_EQ(r.meanChannelDelta, 5.0);
  EXPECT_EQ(r.worstBlockWidth, 2);  // the window is clamped to the image
  EXPECT_EQ(r.worstBlockHeight, 1);
  EXPECT_EQ(r.verdict, CompareVerdict::Different);  // 50 % of the pixels
}

TEST(CompareImages, RejectsBadInput) {
  Image broken = makeSyntheticFrame(8, 8);
  broken.rgba.resize(10);
  EXPECT_THROW(compareImages(broken, makeSyntheticFrame(8, 8)), std::invalid_argument);
  CompareTolerance bad;
  bad.blockSize = 0;
  EXPECT_THROW(compareImages(makeSyntheticFrame(8, 8), makeSyntheticFrame(8, 8), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace gamecam::render
