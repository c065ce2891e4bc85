// Tests of VideoWriter against the real ffmpeg (and a fake one that dies mid-stream).
#include <atomic>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <sched.h>
#include <stdexcept>
#include <sys/stat.h>
#include <thread>

#include <gtest/gtest.h>

#include <gamecam/render/png_io.h>
#include <gamecam/render/video_writer.h>

#include "synthetic_frame.h"
#include "test_support.h"
#include "yuv420.h"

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

// The first frame of a video, decoded by ffmpeg (which converts with BT.601, as players do
// for streams tagged smpte170m).
Image firstFrameOf(const ScratchFolder& folder, const std::string& video) {
  const std::string png = folder / "first.png";
  const auto result =
      testing::runCommand("ffmpeg -v error -nostdin -i " + video + " -frames:v 1 -y " + png);
  EXPECT_EQ(result.exitCode, 0);
  return readPng(png);
}

const std::uint8_t* pixel(const Image& image, int x, int y) {
  return &image.rgba[(std::size_t(y) * image.width + x) * 4];
}

TEST(VideoWriter, WritesTheExpectedFrameCountSizeAndCodec) {
  for (const VideoPipeFormat format : {VideoPipeFormat::Yuv420, VideoPipeFormat::Rgba}) {
    SCOPED_TRACE(format == VideoPipeFormat::Yuv420 ? "I420 pipe" : "RGBA pipe");
    ScratchFolder folder;
    const std::string path = folder / "walk.mp4";
    VideoSettings settings = smallVideo();
    settings.pipeFormat = format;
    VideoWriter video(path, settings);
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
}

TEST(VideoWriter, DecodesToTheColoursItWasGiven) {
  // Flat patches of known colours come back within a few levels (H.264 at qp 20 and 8-bit
  // YUV rounding), through either pipe format.
  const int colours[][3] = {{230, 20, 20},   {20, 200, 40},  {30, 40, 220}, {250, 250, 250},
                            {128, 128, 128}, {200, 100, 50}, {12, 12, 12},  {90, 180, 230}};
  Image frame;
  frame.width = 320;
  frame.height = 180;
  frame.rgba.assign(std::size_t(frame.width) * frame.height * 4, 255);
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const int* c = colours[(y / 90) * 4 + x / 80];
      std::uint8_t* p = &frame.rgba[(std::size_t(y) * frame.width + x) * 4];
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(c[k]);
    }
  }
  for (const VideoPipeFormat format : {VideoPipeFormat::Yuv420, VideoPipeFormat::Rgba}) {
    SCOPED_TRACE(format == VideoPipeFormat::Yuv420 ? "I420 pipe" : "RGBA pipe");
    ScratchFolder folder;
    VideoSettings settings = smallVideo();
    settings.pipeFormat = format;
    VideoWriter video(folder / "patches.mp4", settings);
    for (int i = 0; i < 3; ++i) video.addFrame(frame);
    video.finish();
    const Image back = firstFrameOf(folder, folder / "patches.mp4");
    ASSERT_EQ(back.width, 320);
    ASSERT_EQ(back.height, 180);
    for (int i = 0; i < 8; ++i) {
      const std::uint8_t* p = pixel(back, (i % 4) * 80 + 40, (i / 4) * 90 + 45);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(p[k], colours[i][k], 4) << "patch " << i << " channel " << k;
      }
    }
  }
}

TEST(VideoWriter, TagsTheStreamWithTheColoursItHolds) {
  // BT.601 matrix, limited range, as converted; sRGB primaries and transfer, as rendered.
  ScratchFolder folder;
  VideoWriter video(folder / "tags.mp4", smallVideo());
  for (int i = 0; i < 2; ++i) video.addFrame(makeSyntheticFrame(320, 180));
  video.finish();
  const auto probe = testing::runCommand(
      "ffprobe -v error -select_streams v:0 -show_entries "
      "stream=color_space,color_range,color_primaries,color_transfer -of csv=p=0 " +
      (folder / "tags.mp4"));
  EXPECT_EQ(probe.output, "tv,smpte170m,iec61966-2-1,bt709\n");
}

TEST(VideoWriter, EncodesWithAConstantQuantiserOnOneThreadUnlessToldOtherwise) {
  ScratchFolder folder;
  {
    VideoWriter video(folder / "a.mp4", smallVideo());
    const std::string& cmd = video.commandLine();
    EXPECT_NE(cmd.find("-f rawvideo -pix_fmt yuv420p -s 320x180 -r 30 -i -"), std::string::npos)
        << cmd;
    EXPECT_NE(cmd.find("-preset ultrafast -qp 20 -threads 1"), std::string::npos) << cmd;
    EXPECT_EQ(cmd.find("-crf"), std::string::npos) << cmd;
  }
  VideoSettings settings = smallVideo();
  settings.qp = -1;
  settings.crf = 23;
  settings.threads = 0;
  settings.pipeFormat = VideoPipeFormat::Rgba;
  VideoWriter video(folder / "b.mp4", settings);
  const std::string& cmd = video.commandLine();
  EXPECT_NE(cmd.find("-pix_fmt rgba -s 320x180"), std::string::npos) << cmd;
  EXPECT_NE(cmd.find("-crf 23"), std::string::npos) << cmd;
  EXPECT_EQ(cmd.find("-qp"), std::string::npos) << cmd;
  EXPECT_EQ(cmd.find("-threads"), std::string::npos) << cmd;
  video.addFrame(makeSyntheticFrame(320, 180));
  video.finish();
}

TEST(VideoWriter, RejectsBadEncoderSettings) {
  ScratchFolder folder;
  auto message = [&](VideoSettings s) {
    return messageOf([&] { VideoWriter video(folder / "v.mp4", s); });
  };
  VideoSettings s = smallVideo();
  s.qp = 52;
  EXPECT_NE(message(s).find("qp must be in 0..51, or -1 for crf, got 52"), std::string::npos);
  s = smallVideo();
  s.crf = -2;
  EXPECT_NE(message(s).find("crf must be in 0..51, got -2"), std::string::npos);
  s = smallVideo();
  s.threads = -1;
  EXPECT_NE(message(s).find("threads must be in 0..64"), std::string::npos);
  EXPECT_TRUE(folder.entries().empty());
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

TEST(VideoWriter, PadsOddSizesToEvenOnesWithBlack) {
  for (const VideoPipeFormat format : {VideoPipeFormat::Yuv420, VideoPipeFormat::Rgba}) {
    SCOPED_TRACE(format == VideoPipeFormat::Yuv420 ? "I420 pipe" : "RGBA pipe");
    ScratchFolder folder;
    VideoSettings settings = smallVideo();
    settings.width = 101;
    settings.height = 57;
    settings.pipeFormat = format;
    Image orange;
    orange.width = 101;
    orange.height = 57;
    orange.rgba.resize(std::size_t(101) * 57 * 4);
    for (std::size_t p = 0; p < orange.rgba.size(); p += 4) {
      orange.rgba[p] = 200, orange.rgba[p + 1] = 100, orange.rgba[p + 2] = 50;
      orange.rgba[p + 3] = 255;
    }
    VideoWriter video(folder / "odd.mp4", settings);
    for (int i = 0; i < 5; ++i) video.addFrame(orange);
    video.finish();
    const auto probe = testing::runCommand(
        "ffprobe -v error -show_entries stream=width,height -of csv=p=0 " + (folder / "odd.mp4"));
    EXPECT_EQ(probe.output, "102,58\n");
    const Image back = firstFrameOf(folder, folder / "odd.mp4");
    ASSERT_EQ(back.width, 102);
    ASSERT_EQ(back.height, 58);
    // the picture up to its last column and row, then black (its 2x2 chroma blocks half
    // orange, so dark red at most)
    EXPECT_NEAR(pixel(back, 99, 28)[0], 200, 6);
    EXPECT_NEAR(pixel(back, 50, 55)[1], 100, 6);
    for (const auto& [x, y] : {std::pair{101, 28}, std::pair{50, 57}, std::pair{101, 57}}) {
      const std::uint8_t* p = pixel(back, x, y);
      EXPECT_LT(p[0], 70) << x << "," << y;
      EXPECT_LT(p[1], 30) << x << "," << y;
      EXPECT_LT(p[2], 30) << x << "," << y;
    }
  }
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

// The number of frames ffprobe counts in a video, -1 when it cannot read it.
int framesIn(const std::string& video) {
  const auto probe = testing::runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 " +
      video);
  return probe.exitCode == 0 ? std::atoi(probe.output.c_str()) : -1;
}

// The scheduling policy of every thread of process `pid`, e.g. {SCHED_IDLE, SCHED_IDLE}.
std::vector<int> policiesOfThreads(pid_t pid) {
  std::vector<int> policies;
  DIR* dir = ::opendir(("/proc/" + std::to_string(pid) + "/task").c_str());
  if (!dir) return policies;
  while (const dirent* entry = ::readdir(dir)) {
    const int tid = std::atoi(entry->d_name);
    if (tid > 0) policies.push_back(::sched_getscheduler(tid));
  }
  ::closedir(dir);
  return policies;
}

TEST(VideoWriter, SendsEveryFrameIntactToASlowReader) {
  // Frames leave by vmsplice(): their buffers stay in the pipe until the reader has taken them,
  // and are refilled only after that. A stand-in ffmpeg that reads 8 KiB at a time with pauses
  // writes the stream to the output file, which must hold every frame's I420 bytes in order:
  // frames given by addFrame() (converted at once), by takeFrame() (converted on the writer
  // thread), and both in turn.
  enum class Way { Add, Take, Alternate };
  for (const Way way : {Way::Add, Way::Take, Way::Alternate}) {
    SCOPED_TRACE(way == Way::Add ? "addFrame" : way == Way::Take ? "takeFrame" : "alternating");
    ScratchFolder folder;
    const std::string fake = folder / "slow-ffmpeg";
    std::ofstream(fake) << "#!/bin/sh\nfor last; do :; done\n: > \"$last\"\nwhile :; do\n"
                           "  n=$(dd bs=8192 count=1 iflag=fullblock status=none | tee -a "
                           "\"$last\" | wc -c)\n  [ \"$n\" -eq 0 ] && break\n  sleep 0.001\ndone\n";
    ::chmod(fake.c_str(), 0755);
    VideoSettings settings = smallVideo();
    settings.width = 96;  // 9216 bytes a frame: the pipe is made 8 KiB, many buffer reuses
    settings.height = 64;
    settings.ffmpeg = fake;
    std::vector<std::uint8_t> expected;
    {
      VideoWriter video(folder / "stream.yuv", settings);
      const std::size_t frameBytes = detail::yuv420LayoutFor(96, 64).totalBytes();
      Image frame;
      for (int i = 0; i < 24; ++i) {
        const Image source = makeSyntheticFrame(96, 64, i / 4.0);
        frame.width = source.width;
        frame.height = source.height;
        frame.rgba.assign(source.rgba.begin(), source.rgba.end());  // into the same buffer
        frame.rgba[0] = std::uint8_t(i * 10);  // every frame differs in its first pixel too
        const std::size_t at = expected.size();
        expected.resize(at + frameBytes);
        detail::convertRgbaToYuv420(frame.rgba.data(), 96, 64, expected.data() + at);
        if (way == Way::Take || (way == Way::Alternate && i % 2 == 1)) {
          video.takeFrame(frame);
          ASSERT_EQ(frame.rgba.size(), source.rgba.size()) << "a buffer of the frame's size";
        } else {
          video.addFrame(frame);
        }
        frame.rgba.assign(frame.rgba.size(), 0);  // the caller reuses its image at once
      }
      EXPECT_EQ(video.frameCount(), 24);
      video.finish();
    }
    std::ifstream in(folder / "stream.yuv", std::ios::binary);
    const std::vector<std::uint8_t> got((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
    ASSERT_EQ(got.size(), expected.size());
    std::size_t firstDifference = 0;
    while (firstDifference < got.size() && got[firstDifference] == expected[firstDifference]) {
      ++firstDifference;
    }
    EXPECT_EQ(firstDifference, got.size())
        << "first difference in frame " << firstDifference / (got.size() / 24);
  }
}

TEST(VideoWriter, TakesFramesIntoAPlayableVideo) {
  ScratchFolder folder;
  VideoWriter video(folder / "v.mp4", smallVideo());
  Image frame;
  for (int i = 0; i < 20; ++i) {
    const Image source = makeSyntheticFrame(320, 180, i / 30.0);
    frame.width = source.width;
    frame.height = source.height;
    frame.rgba.assign(source.rgba.begin(), source.rgba.end());
    video.takeFrame(frame);
  }
  EXPECT_THROW(
      {
        Image wrong = makeSyntheticFrame(32, 18);
        video.takeFrame(wrong);
      },
      std::invalid_argument);
  video.finish();
  EXPECT_EQ(framesIn(folder / "v.mp4"), 20);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"v.mp4"});
}

TEST(VideoWriter, RunsFfmpegInTheBackgroundByDefault) {
  ScratchFolder folder;
  VideoWriter video(folder / "v.mp4", smallVideo());
  video.addFrame(makeSyntheticFrame(320, 180));  // the first frame never waits
  if (!video.encoderInBackground()) {
    GTEST_SKIP() << "this process may not undo SCHED_IDLE, so ffmpeg starts Normal";
  }
  const std::vector<int> policies = policiesOfThreads(video.encoderPid());
  ASSERT_FALSE(policies.empty());
  for (int policy : policies) EXPECT_EQ(policy, SCHED_IDLE);
  for (int i = 0; i < 9; ++i) video.addFrame(makeSyntheticFrame(320, 180));
  video.finish();
  EXPECT_EQ(framesIn(folder / "v.mp4"), 10);
}

TEST(VideoWriter, RunsFfmpegAsAnOrdinaryProcessWhenToldTo) {
  ScratchFolder folder;
  VideoSettings settings = smallVideo();
  settings.priority = EncoderPriority::Normal;
  VideoWriter video(folder / "v.mp4", settings);
  video.addFrame(makeSyntheticFrame(320, 180));
  EXPECT_FALSE(video.encoderInBackground());
  const std::vector<int> policies = policiesOfThreads(video.encoderPid());
  ASSERT_FALSE(policies.empty());
  for (int policy : policies) EXPECT_EQ(policy, SCHED_OTHER);
  video.finish();
}

TEST(VideoWriter, MakesAStarvedBackgroundFfmpegAnOrdinaryProcess) {
  // A busy thread on every CPU leaves a SCHED_IDLE ffmpeg next to no time (its share is a few
  // thousandths of a CPU, more when other processes leave a CPU idle now and then), so its
  // buffers fill and a frame waits; after 0.5 s ffmpeg is made Normal, and the video completes.
  // The frames are 720p (x264 ~3 ms of CPU each, ~0.1 s for all 30), so that share cannot keep
  // up: at 320 x 180 it could, on a machine busy with other tests, and the wait never came.
  ScratchFolder folder;
  VideoSettings settings = smallVideo();
  settings.width = 1280;
  settings.height = 720;
  std::atomic<bool> stop{false};
  std::vector<std::thread> hogs;
  const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned i = 0; i < cpus; ++i) {
    hogs.emplace_back([&] {
      while (!stop.load(std::memory_order_relaxed)) {
      }
    });
  }
  bool startedInBackground = false, stillInBackground = true;
  {
    VideoWriter video(folder / "v.mp4", settings);
    startedInBackground = video.encoderInBackground();
    for (int i = 0; i < 30 && startedInBackground; ++i) {
      video.addFrame(makeSyntheticFrame(1280, 720, i / 10.0));
    }
    stillInBackground = video.encoderInBackground();
    if (startedInBackground) {
      const std::vector<int> policies = policiesOfThreads(video.encoderPid());
      for (int policy : policies) EXPECT_EQ(policy, SCHED_OTHER);
    }
    stop = true;
    for (auto& hog : hogs) hog.join();
    if (startedInBackground) video.finish();
  }
  if (!startedInBackground) GTEST_SKIP() << "this process may not undo SCHED_IDLE";
  EXPECT_FALSE(stillInBackground);
  EXPECT_EQ(framesIn(folder / "v.mp4"), 30);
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
