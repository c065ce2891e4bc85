// Tests of the RGBA -> I420 converter: values worked by hand from the BT.601 limited-range
// formulas, the 2x2 chroma average, odd sizes, and agreement with ffmpeg's own conversion.
#include "yuv420.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "synthetic_frame.h"
#include "test_support.h"

namespace gamecam::render {
namespace {

using detail::convertRgbaToYuv420;
using detail::Yuv420Layout;
using detail::yuv420LayoutFor;

using Rgb = std::array<int, 3>;

/// A converted picture with accessors by plane.
struct Yuv {
  Yuv420Layout layout;
  std::vector<std::uint8_t> bytes;
  int y(int x, int row) const { return bytes[std::size_t(row) * layout.paddedWidth + x]; }
  int u(int cx, int cy) const {
    return bytes[layout.lumaBytes() + std::size_t(cy) * (layout.paddedWidth / 2) + cx];
  }
  int v(int cx, int cy) const {
    return bytes[layout.lumaBytes() + layout.chromaBytes() +
                 std::size_t(cy) * (layout.paddedWidth / 2) + cx];
  }
};

Yuv convert(const Image& image) {
  Yuv out;
  out.layout = yuv420LayoutFor(image.width, image.height);
  // a canary past the end catches writes beyond totalBytes()
  out.bytes.assign(out.layout.totalBytes() + 1, 0xA5);
  convertRgbaToYuv420(image.rgba.data(), image.width, image.height, out.bytes.data());
  EXPECT_EQ(out.bytes.back(), 0xA5) << "wrote past the end";
  out.bytes.pop_back();
  return out;
}

Image solid(int width, int height, const Rgb& c) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(std::size_t(width) * height * 4);
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
    image.rgba[p] = std::uint8_t(c[0]);
    image.rgba[p + 1] = std::uint8_t(c[1]);
    image.rgba[p + 2] = std::uint8_t(c[2]);
    image.rgba[p + 3] = 255;
  }
  return image;
}

void setPixel(Image& image, int x, int y, const Rgb& c) {
  std::uint8_t* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
  p[0] = std::uint8_t(c[0]);
  p[1] = std::uint8_t(c[1]);
  p[2] = std::uint8_t(c[2]);
}

// Y = 16 + 219 (0.299 R + 0.587 G + 0.114 B) / 255
// U = 128 + 224 (-0.168736 R - 0.331264 G + 0.5 B) / 255
// V = 128 + 224 (0.5 R - 0.418688 G - 0.081312 B) / 255, each rounded to nearest.
struct Case {
  const char* name;
  Rgb rgb;
  int y, u, v;
};
const Case kCases[] = {
    {"black", {0, 0, 0}, 16, 128, 128},
    {"white", {255, 255, 255}, 235, 128, 128},     // 16 + 219
    {"mid grey", {128, 128, 128}, 126, 128, 128},  // 16 + 219 * 128 / 255 = 125.93
    {"red", {255, 0, 0}, 81, 90, 240},             // Y 81.48, U 90.20, V 240.00
    {"green", {0, 255, 0}, 145, 54, 34},           // Y 144.55, U 53.80, V 34.21
    {"blue", {0, 0, 255}, 41, 240, 110},           // Y 40.97, U 240.00, V 109.79
    {"orange", {200, 100, 50}, 123, 91, 175},      // Y 122.66, U 91.22, V 175.49
};

TEST(Yuv420, ConvertsPureColoursToTheBt601LimitedRangeValues) {
  for (const Case& c : kCases) {
    const Yuv yuv = convert(solid(4, 2, c.rgb));
    for (int x = 0; x < 4; ++x) {
      for (int row = 0; row < 2; ++row) EXPECT_EQ(yuv.y(x, row), c.y) << c.name;
    }
    for (int cx = 0; cx < 2; ++cx) {
      EXPECT_EQ(yuv.u(cx, 0), c.u) << c.name;
      EXPECT_EQ(yuv.v(cx, 0), c.v) << c.name;
    }
  }
}

TEST(Yuv420, LaysOutTheYThenUThenVPlanesWithoutGaps) {
  const Yuv420Layout layout = yuv420LayoutFor(1280, 720);
  EXPECT_EQ(layout.paddedWidth, 1280);
  EXPECT_EQ(layout.paddedHeight, 720);
  EXPECT_EQ(layout.lumaBytes(), 921600u);
  EXPECT_EQ(layout.chromaBytes(), 230400u);
  EXPECT_EQ(layout.totalBytes(), 1382400u);  // what ffmpeg's -pix_fmt yuv420p -s 1280x720 reads

  // left half red, right half blue: each plane shows the split where it should
  Image image = solid(4, 2, {255, 0, 0});
  for (int row = 0; row < 2; ++row) {
    setPixel(image, 2, row, {0, 0, 255});
    setPixel(image, 3, row, {0, 0, 255});
  }
  const Yuv yuv = convert(image);
  const std::vector<std::uint8_t> expected = {81,  81,  41, 41, 81, 81, 41, 41,  // Y
                                              90,  240,                          // U
                                              240, 110};                         // V
  EXPECT_EQ(yuv.bytes, expected);
}

TEST(Yuv420, TakesChromaFromTheAverageOfEach2x2Block) {
  // Two red and two black pixels average to R 127.5, G = B = 0:
  // U = 128 - 224 * 0.168736 * 127.5 / 255 = 109.10, V = 128 + 224 * 0.5 * 127.5 / 255 = 184.
  Image image = solid(2, 2, {0, 0, 0});
  setPixel(image, 0, 0, {255, 0, 0});
  setPixel(image, 1, 1, {255, 0, 0});
  Yuv yuv = convert(image);
  EXPECT_EQ(yuv.y(0, 0), 81);
  EXPECT_EQ(yuv.y(1, 0), 16);
  EXPECT_EQ(yuv.y(0, 1), 16);
  EXPECT_EQ(yuv.y(1, 1), 81);
  EXPECT_EQ(yuv.u(0, 0), 109);
  EXPECT_EQ(yuv.v(0, 0), 184);

  // red, green, blue and white average to a grey (127.5 each): no colour at all
  image = solid(2, 2, {255, 255, 255});
  setPixel(image, 0, 0, {255, 0, 0});
  setPixel(image, 1, 0, {0, 255, 0});
  setPixel(image, 0, 1, {0, 0, 255});
  yuv = convert(image);
  EXPECT_EQ(yuv.y(0, 0), 81);
  EXPECT_EQ(yuv.y(1, 0), 145);
  EXPECT_EQ(yuv.y(0, 1), 41);
  EXPECT_EQ(yuv.y(1, 1), 235);
  EXPECT_EQ(yuv.u(0, 0), 128);
  EXPECT_EQ(yuv.v(0, 0), 128);
}

TEST(Yuv420, IgnoresAlpha) {
  Image opaque = solid(2, 2, {200, 100, 50});
  Image clear = opaque;
  for (std::size_t p = 3; p < clear.rgba.size(); p += 4) clear.rgba[p] = 0;
  EXPECT_EQ(convert(opaque).bytes, convert(clear).bytes);
}

TEST(Yuv420, PadsOddSizesWithABlackColumnAndRow) {
  // 3x3 red: padded to 4x4 with black (Y 16) in the last column and row. The chroma blocks
  // average their red pixels with the black ones:
  //   4 red: U 90, V 240; 2 red + 2 black: U 109, V 184 (see above);
  //   1 red + 3 black (R 63.75): U = 128 - 224 * 0.168736 * 63.75 / 255 = 118.55 -> 119,
  //                              V = 128 + 224 * 0.5 * 63.75 / 255 = 156.
  const Yuv yuv = convert(solid(3, 3, {255, 0, 0}));
  EXPECT_EQ(yuv.layout.paddedWidth, 4);
  EXPECT_EQ(yuv.layout.paddedHeight, 4);
  ASSERT_EQ(yuv.bytes.size(), 16u + 4u + 4u);
  for (int row = 0; row < 4; ++row) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(yuv.y(x, row), (x < 3 && row < 3) ? 81 : 16) << x << "," << row;
    }
  }
  EXPECT_EQ(yuv.u(0, 0), 90);
  EXPECT_EQ(yuv.v(0, 0), 240);
  EXPECT_EQ(yuv.u(1, 0), 109);  // right column half padding
  EXPECT_EQ(yuv.v(1, 0), 184);
  EXPECT_EQ(yuv.u(0, 1), 109);  // bottom row half padding
  EXPECT_EQ(yuv.v(0, 1), 184);
  EXPECT_EQ(yuv.u(1, 1), 119);  // the corner: one real pixel
  EXPECT_EQ(yuv.v(1, 1), 156);

  // one pixel: a 2x2 picture of it and three black pixels
  const Yuv one = convert(solid(1, 1, {255, 0, 0}));
  EXPECT_EQ(one.bytes, (std::vector<std::uint8_t>{81, 16, 16, 16, 119, 156}));
}

TEST(Yuv420, ConvertsEveryPixelOfAWideFrameLikeTheFormula) {
  // Long rows exercise the vectorised loops and their tails: every pixel against the formula
  // in floating point (within one level: the integer coefficients are 2^-15 apart).
  const Image image = testing::makeSyntheticFrame(331, 77, 0.25);
  const Yuv yuv = convert(image);
  auto at = [&](int x, int y, int k) {
    return double(image.rgba[(std::size_t(y) * image.width + x) * 4 + k]);
  };
  int worst = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double expected =
          16.0 + 219.0 * (0.299 * at(x, y, 0) + 0.587 * at(x, y, 1) + 0.114 * at(x, y, 2)) / 255;
      worst = std::max(worst, std::abs(yuv.y(x, y) - int(std::lround(expected))));
    }
  }
  EXPECT_LE(worst, 1) << "luma";
  worst = 0;
  for (int cy = 0; cy < image.height / 2; ++cy) {
    for (int cx = 0; cx < image.width / 2; ++cx) {
      double r = 0, g = 0, b = 0;
      for (int k = 0; k < 4; ++k) {
        r += at(2 * cx + k % 2, 2 * cy + k / 2, 0) / 4;
        g += at(2 * cx + k % 2, 2 * cy + k / 2, 1) / 4;
        b += at(2 * cx + k % 2, 2 * cy + k / 2, 2) / 4;
      }
      const double u = 128.0 + 224.0 * (-0.168736 * r - 0.331264 * g + 0.5 * b) / 255;
      const double v = 128.0 + 224.0 * (0.5 * r - 0.418688 * g - 0.081312 * b) / 255;
      worst = std::max(worst, std::abs(yuv.u(cx, cy) - int(std::lround(u))));
      worst = std::max(worst, std::abs(yuv.v(cx, cy) - int(std::lround(v))));
    }
  }
  EXPECT_LE(worst, 1) << "chroma";
}

TEST(Yuv420, AgreesWithFfmpegsOwnConversionOfAGameFrame) {
  // The video's colours stay what they were when ffmpeg converted: luma within 1, chroma
  // within a few levels at sharp edges (swscale filters chroma vertically, we average) and
  // equal on average.
  testing::ScratchFolder folder;
  const Image image = testing::makeSyntheticFrame(320, 180, 0.5);
  std::ofstream(folder / "frame.rgba", std::ios::binary)
      .write(reinterpret_cast<const char*>(image.rgba.data()), std::streamsize(image.rgba.size()));
  ASSERT_EQ(
      testing::runCommand("ffmpeg -v error -nostdin -f rawvideo -pix_fmt rgba -s 320x180 -i " +
                          (folder / "frame.rgba") + " -pix_fmt yuv420p -f rawvideo -y " +
                          (folder / "frame.yuv"))
          .exitCode,
      0);
  std::ifstream in(folder / "frame.yuv", std::ios::binary);
  const std::vector<std::uint8_t> theirs((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  const Yuv ours = convert(image);
  ASSERT_EQ(theirs.size(), ours.bytes.size());
  const std::size_t planes[] = {0, ours.layout.lumaBytes(),
                                ours.layout.lumaBytes() + ours.layout.chromaBytes(),
                                ours.layout.totalBytes()};
  const char* names[] = {"Y", "U", "V"};
  for (int p = 0; p < 3; ++p) {
    int worst = 0;
    double sum = 0;
    for (std::size_t i = planes[p]; i < planes[p + 1]; ++i) {
      const int d = int(ours.bytes[i]) - int(theirs[i]);
      worst = std::max(worst, std::abs(d));
      sum += d;
    }
    const double mean = sum / double(planes[p + 1] - planes[p]);
    EXPECT_LE(worst, p == 0 ? 1 : 5) << names[p];
    EXPECT_LT(std::abs(mean), 0.1) << names[p];
  }
}

}  // namespace
}  // namespace gamecam::render
