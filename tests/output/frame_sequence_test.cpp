// Tests of the numbered PNG sequence.
#include <fstream>

#include <gtest/gtest.h>

#include <gamecam/render/frame_sequence.h>

#include "synthetic_frame.h"
#include "test_support.h"

namespace gamecam::render {
namespace {

using testing::makeSyntheticFrame;
using testing::ScratchFolder;

TEST(FrameSequence, WritesNumberedFramesThatReadBackExactly) {
  ScratchFolder folder;
  FrameSequence frames(folder / "frames");
  for (int i = 0; i < 3; ++i) frames.addFrame(makeSyntheticFrame(48, 32, i));
  EXPECT_EQ(frames.frameCount(), 3);
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder / "frames")) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"frame_00000.png", "frame_00001.png", "frame_00002.png"}));
  EXPECT_EQ(readPng(frames.framePath(2)).rgba, makeSyntheticFrame(48, 32, 2).rgba);
}

TEST(FrameSequence, RemovesStaleFramesButNoOtherFile) {
  ScratchFolder folder;
  {
    FrameSequence longRun(folder.path());
    for (int i = 0; i < 4; ++i) longRun.addFrame(makeSyntheticFrame(16, 16, i));
  }
  std::ofstream(folder / "notes.txt") << "keep me";
  std::ofstream(folder / "frame_1.png") << "not ours: only five or more digits are";
  FrameSequence shortRun(folder.path());
  shortRun.addFrame(makeSyntheticFrame(16, 16, 9));
  EXPECT_EQ(folder.entries(),
            (std::vector<std::string>{"frame_00000.png", "frame_1.png", "notes.txt"}));
}

TEST(FrameSequence, ReportsAPathThatIsAFile) {
  ScratchFolder folder;
  std::ofstream(folder / "taken") << "a file";
  try {
    FrameSequence frames(folder / "taken");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(folder / "taken"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gamecam::render
