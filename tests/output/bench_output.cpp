// bench_output: PNG writes per second (libspng, zlib level 1 and 6) and reads, the RGBA -> I420
// conversion, and H.264 encode frames per second through ffmpeg (the default path against the
// old one: RGBA piped, ffmpeg converting, crf 20 on ffmpeg's threads), at 1280x720 on a
// synthetic game-like frame.
// PNG figures are per CPU second of this thread (encoding is single-threaded; on a shared
// machine wall time mostly measures the neighbours); video figures are wall time, because
// the work happens in the ffmpeg child process, with the CPU per frame of ffmpeg and of this
// process (conversion, copies, pipe writes) as counters: their sum is what a video costs.
#include <spng.h>
#include <sys/resource.h>
#include <zlib.h>

#include <benchmark/benchmark.h>

#include <gamecam/render/diff_image.h>
#include <gamecam/render/image_compare.h>
#include <gamecam/render/png_io.h>
#include <gamecam/render/video_writer.h>

#include "synthetic_frame.h"
#include "test_support.h"
#include "yuv420.h"

namespace gamecam::render {
namespace {

const Image& frame720p() {
  static const Image frame = testing::makeSyntheticFrame(1280, 720, 0.5);
  return frame;
}

void pngWrite(benchmark::State& state, PngWriteOptions options) {
  testing::ScratchFolder folder;
  const std::string path = folder / "shot.png";
  std::size_t bytes = 0;
  for (auto _ : state) {
    writePng(path, frame720p(), options);
    bytes = std::filesystem::file_size(path);
  }
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["file_KiB"] = double(bytes) / 1024.0;
}

void BM_PngWrite720p_Level1(benchmark::State& state) { pngWrite(state, {1}); }
void BM_PngWrite720p_Level6(benchmark::State& state) { pngWrite(state, {6}); }
BENCHMARK(BM_PngWrite720p_Level1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PngWrite720p_Level6)->Unit(benchmark::kMillisecond);

void BM_PngRead720p(benchmark::State& state) {
  testing::ScratchFolder folder;
  writePng(folder / "shot.png", frame720p());
  for (auto _ : state) benchmark::DoNotOptimize(readPng(folder / "shot.png"));
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PngRead720p)->Unit(benchmark::kMillisecond);

double cpuSeconds(int who) {
  rusage usage{};
  getrusage(who, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// The in-process conversion VideoWriter does per frame (one thread).
void BM_Yuv420Convert720p(benchmark::State& state) {
  const Image& frame = frame720p();
  std::vector<std::uint8_t> out(detail::yuv420LayoutFor(1280, 720).totalBytes());
  for (auto _ : state) {
    detail::convertRgbaToYuv420(frame.rgba.data(), frame.width, frame.height, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Yuv420Convert720p)->Unit(benchmark::kMillisecond);

// Encode throughput including ffmpeg start-up (~0.1 s of CPU: it loads ~200 libraries) and the
// final flush: 240 distinct frames (4 s at 60 Hz) per iteration, produced beforehand so only
// conversion, piping and encoding are timed.
void videoEncode(benchmark::State& state, const VideoSettings& base) {
  constexpr int kFrames = 240;
  static std::vector<Image> frames;
  if (frames.empty()) {
    for (int i = 0; i < kFrames; ++i)
      frames.push_back(testing::makeSyntheticFrame(1280, 720, i / 60.0));
  }
  testing::ScratchFolder folder;
  const double childCpuBefore = cpuSeconds(RUSAGE_CHILDREN);
  const double selfCpuBefore = cpuSeconds(RUSAGE_SELF);
  for (auto _ : state) {
    VideoSettings settings = base;
    settings.width = 1280;
    settings.height = 720;
    settings.framesPerSecond = 60;
    VideoWriter video(folder / "bench.mp4", settings);
    for (const Image& frame : frames) video.addFrame(frame);
    video.finish();
  }
  const double frameCount = double(state.iterations()) * kFrames;
  state.counters["frames/s"] = benchmark::Counter(frameCount, benchmark::Counter::kIsRate);
  state.counters["file_KiB"] = double(std::filesystem::file_size(folder / "bench.mp4")) / 1024.0;
  // CPU time ffmpeg spent per frame (all its threads), and this process's (the caller's
  // conversion and the writer thread's pipe writes): what encoding takes from the machine,
  // independent of how busy the other cores are.
  const double ffmpegMs = (cpuSeconds(RUSAGE_CHILDREN) - childCpuBefore) * 1e3 / frameCount;
  const double selfMs = (cpuSeconds(RUSAGE_SELF) - selfCpuBefore) * 1e3 / frameCount;
  state.counters["ffmpeg_cpu_ms/frame"] = ffmpegMs;
  state.counters["self_cpu_ms/frame"] = selfMs;
  state.counters["total_cpu_ms/frame"] = ffmpegMs + selfMs;
}

// The old path: RGBA through the pipe, ffmpeg's swscale converting, crf 20 on ffmpeg's threads.
VideoSettings oldRgbaPipe() {
  VideoSettings s;
  s.pipeFormat = VideoPipeFormat::Rgba;
  s.qp = -1;
  s.crf = 20;
  s.threads = 0;
  return s;
}
void BM_VideoEncode720p_Ultrafast(benchmark::State& state) { videoEncode(state, VideoSettings{}); }
void BM_VideoEncode720p_OldRgbaPipeCrf20(benchmark::State& state) {
  videoEncode(state, oldRgbaPipe());
}
// The steps in between: I420 piped with the old x264 settings; the old RGBA pipe with the
// new x264 settings.
void BM_VideoEncode720p_Yuv420PipeCrf20(benchmark::State& state) {
  VideoSettings s = oldRgbaPipe();
  s.pipeFormat = VideoPipeFormat::Yuv420;
  videoEncode(state, s);
}
void BM_VideoEncode720p_RgbaPipeQp20(benchmark::State& state) {
  VideoSettings s;
  s.pipeFormat = VideoPipeFormat::Rgba;
  videoEncode(state, s);
}
void BM_VideoEncode720p_Veryfast(benchmark::State& state) {
  VideoSettings s;
  s.preset = "veryfast";
  videoEncode(state, s);
}
BENCHMARK(BM_VideoEncode720p_Ultrafast)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_VideoEncode720p_OldRgbaPipeCrf20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_VideoEncode720p_Yuv420PipeCrf20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_VideoEncode720p_RgbaPipeQp20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_VideoEncode720p_Veryfast)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// The comparator on a golden test's path: identical frames (the common case) and frames that
// differ everywhere a little (the full figures and window search).
void BM_Compare720p_Identical(benchmark::State& state) {
  const Image copy = frame720p();
  for (auto _ : state) benchmark::DoNotOptimize(compareImages(copy, frame720p()));
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_Compare720p_Different(benchmark::State& state) {
  const Image other = testing::makeSyntheticFrame(1280, 720, 0.52);
  for (auto _ : state) benchmark::DoNotOptimize(compareImages(other, frame720p()));
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_DiffImage720p(benchmark::State& state) {
  const Image other = testing::makeSyntheticFrame(1280, 720, 0.52);
  for (auto _ : state) benchmark::DoNotOptimize(makeDiffImage(other, frame720p()));
}
BENCHMARK(BM_Compare720p_Identical)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compare720p_Different)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DiffImage720p)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gamecam::render

BENCHMARK_MAIN();
