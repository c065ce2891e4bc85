// Tests of VideoWriter against the real ffmpeg (and a fake one that dies mid-stream).
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <gamecam/render/png_io.h>
#include <gamecam/render/video_writer.h>

#include "synthetic_frame.h"
#include "test_support.h"

namespace gamecam::render {
namespace {

using testing::makeSyntheticFrame;
using testing::ScratchFolder;

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

VideoSettings smallVideo() {
  VideoSettings settings;
  settings.width = 320;
  settings.height = 180;
  settings.framesPerSecond = 30;
  return settings;
}

// Sets an environment variable for the scope of a test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    const char* old = std::getenv(name);
    if (old) old_ = old, hadOld_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { hadOld_ ? (void)setenv(name_, old_.c_str(), 1) : (void)unsetenv(name_); }

 private:
  const char* name_;
  std::string old_;
  bool hadOld_ = false;
};

TEST(VideoWriter, WritesTheExpectedFrameCountSizeAndCodec) {
  ScratchFolder folder;
  const std::string path = folder / "walk.mp4";
  VideoWriter video(path, smallVideo());
  for (int i = 0; i < 45; ++i) video.addFrame(makeSyntheticFrame(320, 180, i / 30.0));
  EXPECT_EQ(video.frameCount(), 45);
  video.finish();

  const auto probe = testing::runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_read_frames -of csv=p=0 " +
      path);
  EXPECT_EQ(probe.exitCode, 0);
  EXPECT_EQ(probe.output, "h264,320,180,yuv420p,30/1,45\n");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"walk.mp4"});  // no temporary left
}

TEST(VideoWriter, KeepsTheTopRowAtTheTop) {
  // A frame red in its top half and blue in its bottom half must come back the same way up.
  ScratchFolder folder;
  VideoSettings settings = smallVideo();
  Image frame;
  frame.width = settings.width;
  frame.height = settings.height;
  frame.rgba.resize(std::size_t(frame.width) * frame.height * 4);
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      std::uint8_t* p = &frame.rgba[(std::size_t(y) * frame.width + x) * 4];
      const bool top = y < frame.height / 2;
      p[0] = top ? 230 : 20;
      p[1] = 20;
      p[2] = top ? 20 : 230;
      p[3] = 255;
    }
  }
  VideoWriter video(folder / "updown.mp4", settings);
  for (int i = 0; i < 3; ++i) video.addFrame(frame);
  video.finish();
  ASSERT_EQ(testing::runCommand("ffmpeg -v error -i " + (folder / "updown.mp4") + " -frames:v 1 " +
                                (folder / "first.png"))
                .exitCode,
            0);
  const Image back = readPng(folder / "first.png");
  ASSERT_EQ(back.width, 320);
  const std::uint8_t* top = &back.rgba[(10 * 320 + 160) * 4];
  const std::uint8_t* bottom = &back.rgba[(170 * 320 + 160) * 4];
  EXPECT_GT(top[0], 180);
  EXPECT_LT(top[2], 70);
  EXPECT_GT(bottom[2], 180);
  EXPECT_LT(bottom[0], 70);
}

TEST(VideoWriter, PadsOddSizesToEvenOnes) {
  ScratchFolder folder;
  VideoSettings settings = smallVideo();
  settings.width = 101;
  settings.height = 57;
  VideoWriter video(folder / "odd.mp4", settings);
  for (int i = 0; i < 5; ++i) video.addFrame(makeSyntheticFrame(101, 57, i / 30.0));
  video.finish();
  const auto probe = testing::runCommand(
      "ffprobe -v error -show_entries stream=width,height -of csv=p=0 " + (folder / "odd.mp4"));
  EXPECT_EQ(probe.output, "102,58\n");
}

TEST(VideoWriter, NamesTheDebianPackageWhenFfmpegIsNotOnPath) {
  ScratchFolder folder;
  std::filesystem::create_directory(folder / "empty-bin");
  ScopedEnv path("PATH", folder / "empty-bin");
  const std::string message = messageOf([&] { VideoWriter video(folder / "v.mp4", smallVideo()); });
  EXPECT_NE(message.find("'ffmpeg' was not found on PATH"), std::string::npos) << message;
  EXPECT_NE(message.find("Debian package 'ffmpeg'"), std::string::npos) << message;
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"empty-bin"});
}

TEST(VideoWriter, ReportsAMissingConfiguredFfmpegPath) {
  ScratchFolder folder;
  VideoSettings settings = smallVideo();
  settings.ffmpeg = "/opt/nowhere/ffmpeg";
  const std::string message = messageOf([&] { VideoWriter video(folder / "v.mp4", settings); });
  EXPECT_NE(message.find("'/opt/nowhere/ffmpeg' does not exist"), std::string::npos) << message;
  EXPECT_TRUE(folder.entries().empty());
}

TEST(VideoWriter, QuotesFfmpegsErrorWhenItRejectsTheSettings) {
  ScratchFolder folder;
  VideoSettings settings = smallVideo();
  settings.preset = "no-such-preset";
  const std::string path = folder / "bad.mp4";
  const std::string message = messageOf([&] {
    VideoWriter video(path, settings);
    for (int i = 0; i < 200; ++i) video.addFrame(makeSyntheticFrame(320, 180));
    video.finish();
  });
  EXPECT_NE(message.find("cannot write video '" + path + "'"), std::string::npos) << message;
  EXPECT_NE(message.find("ffmpeg exited with code"), std::string::npos) << message;
  EXPECT_NE(message.find("preset"), std::string::npos) << message;  // from ffmpeg's stderr
  EXPECT_TRUE(folder.entries().empty());
}

TEST(VideoWriter, SurvivesFfmpegDyingMidStreamWithoutSigpipe) {
  // A stand-in ffmpeg that reads a little, complains and exits: our next writes hit a closed
  // pipe. With SIGPIPE at its default action this test process would die if it were raised.
  ScratchFolder folder;
  const std::string fake = folder / "fake-ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\nhead -c 1000 >/dev/null\necho 'fake encoder gave up' >&2\n"
                         "exit 3\n";
  ::chmod(fake.c_str(), 0755);
  VideoSettings settings = smallVideo();
  settings.ffmpeg = fake;
  const std::string message = messageOf([&] {
    VideoWriter video(folder / "v.mp4", settings);
    for (int i = 0; i < 100; ++i) video.addFrame(makeSyntheticFrame(320, 180));
    video.finish();
  });
  EXPECT_NE(message.find("ffmpeg exited with code 3"), std::string::npos) << message;
  EXPECT_NE(message.find("fake encoder gave up"), std::string::npos) << message;
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"fake-ffmpeg"});
}

TEST(VideoWriter, LeavesNothingWhenAbandoned) {
  ScratchFolder folder;
  {
    VideoWriter video(folder / "v.mp4", smallVideo());
    for (int i = 0; i < 10; ++i) video.addFrame(makeSyntheticFrame(320, 180));
  }  // destroyed without finish(), as when the game throws
  EXPECT_TRUE(folder.entries().empty());
}

TEST(VideoWriter, RejectsAFrameOfTheWrongSize) {
  ScratchFolder folder;
  VideoWriter video(folder / "v.mp4", smallVideo());
  EXPECT_THROW(video.addFrame(makeSyntheticFrame(640, 360)), std::invalid_argument);
  video.addFrame(makeSyntheticFrame(320, 180));  // still usable
  video.finish();
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"v.mp4"});
}

TEST(VideoWriter, NamesAMissingOutputFolderBeforeStartingFfmpeg) {
  ScratchFolder folder;
  const std::string message =
      messageOf([&] { VideoWriter video(folder / "no/such/dir/v.mp4", smallVideo()); });
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(VideoWriter, RejectsAVideoWithoutFrames) {
  ScratchFolder folder;
  VideoWriter video(folder / "v.mp4", smallVideo());
  EXPECT_THROW(video.finish(), std::runtime_error);
  EXPECT_TRUE(folder.entries().empty());
}

}  // namespace
}  // namespace gamecam::render
