// Tests of `gamecam compare` (compareMain() in-process, and the gamecam-compare executable).
#include <fstream>

#include <gtest/gtest.h>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/compare_cli.h>
#include <gamecam/render/png_io.h>

#include "compare_test_images.h"
#include "synthetic_frame.h"
#include "test_support.h"

namespace gamecam::render {
namespace {

using testing::makeSyntheticFrame;
using testing::ScratchFolder;

struct CommandRun {
  int exitCode;
  std::string out, err;
};

CommandRun compare(std::vector<std::string> args) {
  args.insert(args.begin(), "gamecam compare");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int code = compareMain(int(args.size()), argv.data());
  CommandRun run{code, ::testing::internal::GetCapturedStdout(),
                 ::testing::internal::GetCapturedStderr()};
  return run;
}

class CompareCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    writePng(folder / "golden.png",
             testing::withPillar(makeSyntheticFrame(640, 360), 100, 60, 12, 40));
    writePng(folder / "same.png",
             testing::withPillar(makeSyntheticFrame(640, 360), 100, 60, 12, 40));
    writePng(folder / "nopillar.png", makeSyntheticFrame(640, 360));
    writePng(folder / "small.png", makeSyntheticFrame(320, 180));
    auto png = encodePng(makeSyntheticFrame(640, 360));
    png[png.size() / 2] ^= 0xff;
    writeFileAtomically(folder / "corrupt.png", png);
  }
  ScratchFolder folder;
};

TEST_F(CompareCommand, ExitsZeroForAMatch) {
  const CommandRun run = compare({folder / "same.png", folder / "golden.png"});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("match (identical)"), std::string::npos) << run.out;
  EXPECT_EQ(compare({"-q", folder / "same.png", folder / "golden.png"}).out, "");
}

TEST_F(CompareCommand, ExitsOneAndPrintsTheFiguresWhenTheImagesDiffer) {
  const CommandRun run =
      compare({folder / "nopillar.png", folder / "golden.png", "--diff", folder / "d.png"});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_NE(run.out.find("DIFFERENT"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("differing pixels:     480"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("worst block:"), std::string::npos) << run.out;
  EXPECT_EQ(readPng(folder / "d.png").width, 640);
}

TEST_F(CompareCommand, AcceptsTheDifferenceWithALooserBlockLimit) {
  const CommandRun run =
      compare({folder / "nopillar.png", folder / "golden.png", "--max-block-fraction", "0.8"});
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("within tolerance"), std::string::npos) << run.out;
}

TEST_F(CompareCommand, ExitsTwoForACorruptPng) {
  const CommandRun run = compare({folder / "corrupt.png", folder / "golden.png"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find(folder / "corrupt.png"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("bad CRC"), std::string::npos) << run.err;
}

TEST_F(CompareCommand, ExitsTwoForAMissingFile) {
  const CommandRun run = compare({folder / "same.png", folder / "absent.png"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("absent.png"), std::string::npos) << run.err;
}

TEST_F(CompareCommand, ExitsTwoForImagesOfDifferentSizes) {
  const CommandRun run =
      compare({folder / "small.png", folder / "golden.png", "--diff", folder / "d.png"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("320x180 but the expected image is 640x360"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(folder / "d.png"));
}

TEST_F(CompareCommand, ExitsTwoForBadOptions) {
  EXPECT_EQ(compare({folder / "same.png"}).exitCode, 2);
  EXPECT_EQ(compare({folder / "same.png", folder / "golden.png", "--threshold", "300"}).exitCode,
            2);
  EXPECT_EQ(compare({folder / "same.png", folder / "golden.png", "--bogus"}).exitCode, 2);
  EXPECT_EQ(compare({"--help"}).exitCode, 0);
}

TEST_F(CompareCommand, WritesTheFiguresAsJson) {
  const CommandRun run =
      compare({folder / "nopillar.png", folder / "golden.png", "--json", folder / "f.json"});
  EXPECT_EQ(run.exitCode, 1);
  std::ifstream in(folder / "f.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"differing_pixels\": 480"), std::string::npos) << text;
}

TEST_F(CompareCommand, GivesTheSameExitCodesAsAStandaloneProgram) {
  const std::string exe = GAMECAM_COMPARE_EXE;
  EXPECT_EQ(testing::runCommand(exe + " " + (folder / "same.png") + " " + (folder / "golden.png"))
                .exitCode,
            0);
  EXPECT_EQ(
      testing::runCommand(exe + " " + (folder / "nopillar.png") + " " + (folder / "golden.png"))
          .exitCode,
      1);
  EXPECT_EQ(testing::runCommand(exe + " " + (folder / "corrupt.png") + " " +
                                (folder / "golden.png") + " 2>/dev/null")
                .exitCode,
            2);
}

}  // namespace
}  // namespace gamecam::render
