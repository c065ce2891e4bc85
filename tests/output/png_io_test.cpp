// Tests of PNG encoding, decoding and the atomic write.
#include <fstream>
#include <iterator>
#include <signal.h>
#include <stdexcept>
#include <sys/resource.h>

#include <gtest/gtest.h>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/png_io.h>

#include "synthetic_frame.h"
#include "test_support.h"

namespace gamecam::render {
namespace {

using testing::makeSyntheticFrame;
using testing::ScratchFolder;

// A frame whose alpha varies too, so all four channels are checked.
Image frameWithAlpha(int width, int height) {
  Image image = makeSyntheticFrame(width, height, 1.25);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = std::uint8_t(i * 7 / 4);
  return image;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(PngIo, RoundTripIsBitExactForEveryCompressor) {
  ScratchFolder folder;
  const Image original = frameWithAlpha(321, 123);  // odd sizes on purpose
  const PngWriteOptions variants[] = {{0}, {1}, {9}};
  int n = 0;
  for (const auto& options : variants) {
    const std::string path = folder / ("frame" + std::to_string(n++) + ".png");
    writePng(path, original, options);
    const Image back = readPng(path);
    EXPECT_EQ(back.width, original.width);
    EXPECT_EQ(back.height, original.height);
    EXPECT_TRUE(back.rgba == original.rgba) << "pixels changed in " << path;
  }
}

TEST(PngIo, ZlibLevelOneFilesAreReadByFfprobeAsRgba) {
  ScratchFolder folder;
  writePng(folder / "shot.png", makeSyntheticFrame(200, 100));
  const auto probe = testing::runCommand(
      "ffprobe -v error -show_entries stream=codec_name,width,height,pix_fmt -of csv=p=0 " +
      (folder / "shot.png"));
  EXPECT_EQ(probe.exitCode, 0);
  EXPECT_EQ(probe.output, "png,200,100,rgba\n");
}

TEST(PngIo, HigherZlibLevelsMakeSmallerFiles) {
  const Image frame = makeSyntheticFrame(640, 360);
  const auto stored = encodePng(frame, {0});
  const auto fast = encodePng(frame, {1});
  const auto best = encodePng(frame, {9});
  EXPECT_GT(stored.size(), fast.size());
  EXPECT_GT(fast.size(), best.size());
}

TEST(PngIo, RejectsAnImageWhoseBufferDoesNotMatchItsSize) {
  Image bad = makeSyntheticFrame(10, 10);
  bad.rgba.pop_back();
  EXPECT_THROW(encodePng(bad), std::invalid_argument);
  EXPECT_THROW(encodePng(Image{}), std::invalid_argument);
  EXPECT_THROW(encodePng(makeSyntheticFrame(4, 4), {12}), std::invalid_argument);
}

TEST(AtomicPngWrite, LeavesOnlyTheFinishedFileInTheFolder) {
  ScratchFolder folder;
  writePng(folder / "a.png", makeSyntheticFrame(64, 32));
  writePng(folder / "a.png", makeSyntheticFrame(64, 32, 2.0));  // replacing works too
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"a.png"});
  EXPECT_EQ(readPng(folder / "a.png").rgba, makeSyntheticFrame(64, 32, 2.0).rgba);
}

TEST(AtomicPngWrite, NamesTheMissingFolderAndCreatesNothing) {
  ScratchFolder folder;
  const std::string path = folder / "missing/sub/shot.png";
  const std::string message = messageOf([&] { writePng(path, makeSyntheticFrame(8, 8)); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_TRUE(folder.entries().empty());
}

TEST(AtomicPngWrite, KeepsTheOldFileWhenTheWriteFailsHalfway) {
  // The file size limit makes write(2) fail with EFBIG after 4 KiB: a real failure in the
  // middle of the data, as a full disk would give. Works for root too, unlike chmod.
  ScratchFolder folder;
  const std::string path = folder / "shot.png";
  writeText(path, "the old screenshot");
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto oldHandler = signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = messageOf([&] { writePng(path, makeSyntheticFrame(640, 360)); });
  setrlimit(RLIMIT_FSIZE, &saved);
  signal(SIGXFSZ, oldHandler);

  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(readText(path), "the old screenshot");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"shot.png"});
}

TEST(AtomicPngWrite, RefusesToReplaceAFolder) {
  ScratchFolder folder;
  std::filesystem::create_directories(folder / "shot.png/inside");
  EXPECT_THROW(writePng(folder / "shot.png", makeSyntheticFrame(8, 8)), std::runtime_error);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"shot.png"});
  EXPECT_TRUE(std::filesystem::is_directory(folder / "shot.png/inside"));
}

TEST(PngRead, NamesAMissingFile) {
  const std::string message = messageOf([] { readPng("/nonexistent/golden.png"); });
  EXPECT_NE(message.find("/nonexistent/golden.png"), std::string::npos) << message;
  EXPECT_NE(message.find("No such file"), std::string::npos) << message;
}

TEST(PngRead, ReportsAFileThatIsNotAPng) {
  ScratchFolder folder;
  writeText(folder / "notes.png", "just some text, not an image");
  const std::string message = messageOf([&] { readPng(folder / "notes.png"); });
  EXPECT_NE(message.find("not a PNG file"), std::string::npos) << message;
  writeText(folder / "empty.png", "");
  EXPECT_NE(messageOf([&] { readPng(folder / "empty.png"); }).find("empty"), std::string::npos);
}

TEST(PngRead, ReportsATruncatedFile) {
  ScratchFolder folder;
  const auto png = encodePng(makeSyntheticFrame(64, 64));
  for (std::size_t keep : {std::size_t{20}, png.size() / 2, png.size() - 1}) {
    writeFileAtomically(folder / "cut.png",
                        std::vector<std::uint8_t>(png.begin(), png.begin() + long(keep)));
    const std::string message = messageOf([&] { readPng(folder / "cut.png"); });
    EXPECT_NE(message.find("truncated"), std::string::npos) << keep << ": " << message;
  }
}

TEST(PngRead, ReportsAFlippedBitThroughTheChunkCrc) {
  ScratchFolder folder;
  auto png = encodePng(makeSyntheticFrame(64, 64));
  png[png.size() / 2] ^= 0x10;  // inside IDAT
  writeFileAtomically(folder / "damaged.png", png);
  const std::string message = messageOf([&] { readPng(folder / "damaged.png"); });
  EXPECT_NE(message.find("chunk IDAT"), std::string::npos) << message;
  EXPECT_NE(message.find("bad CRC"), std::string::npos) << message;
}

TEST(PngRead, ReadsGreyscalePngsAsRgba) {
  // Made by ffmpeg, i.e. by a different encoder than ours.
  ScratchFolder folder;
  const auto made = testing::runCommand(
      "ffmpeg -v error -f lavfi -i color=c=gray:s=16x8 "
      "-frames:v 1 -pix_fmt gray " +
      (folder / "grey.png"));
  ASSERT_EQ(made.exitCode, 0);
  const Image grey = readPng(folder / "grey.png");
  ASSERT_EQ(grey.width, 16);
  ASSERT_EQ(grey.height, 8);
  EXPECT_EQ(grey.rgba[0], grey.rgba[1]);
  EXPECT_EQ(grey.rgba[1], grey.rgba[2]);
  EXPECT_NEAR(grey.rgba[0], 128, 2);
  EXPECT_EQ(grey.rgba[3], 255);
}

}  // namespace
}  // namespace gamecam::render
