// bench_output: PNG writes per second (zlib level 1 vs stb's own deflate) and H.264 encode
// frames per second through ffmpeg, at 1280x720 on a synthetic game-like frame.
// PNG figures are per CPU second of this thread (encoding is single-threaded; on a shared
// machine wall time mostly measures the neighbours); video figures are wall time, because
// the work happens in the ffmpeg child process.
#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include <gamecam/render/diff_image.h>
#include <gamecam/render/image_compare.h>
#include <gamecam/render/png_io.h>
#include <gamecam/render/video_writer.h>

#include "synthetic_frame.h"
#include "test_support.h"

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

void BM_PngWrite720p_ZlibLevel1(benchmark::State& state) { pngWrite(state, {PngDeflate::Zlib, 1}); }
void BM_PngWrite720p_ZlibLevel6(benchmark::State& state) { pngWrite(state, {PngDeflate::Zlib, 6}); }
void BM_PngWrite720p_StbDeflate(benchmark::State& state) {
  pngWrite(state, {PngDeflate::StbBuiltin, 1});
}
BENCHMARK(BM_PngWrite720p_ZlibLevel1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PngWrite720p_ZlibLevel6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PngWrite720p_StbDeflate)->Unit(benchmark::kMillisecond);

void BM_PngRead720p(benchmark::State& state) {
  testing::ScratchFolder folder;
  writePng(folder / "shot.png", frame720p());
  for (auto _ : state) benchmark::DoNotOptimize(readPng(folder / "shot.png"));
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PngRead720p)->Unit(benchmark::kMillisecond);

double childCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Encode throughput including ffmpeg start-up and the final flush: 240 distinct frames
// (4 s at 60 Hz) per iteration, produced beforehand so only piping and encoding are timed.
void videoEncode(benchmark::State& state, const char* preset) {
  constexpr int kFrames = 240;
  static std::vector<Image> frames;
  if (frames.empty()) {
    for (int i = 0; i < kFrames; ++i)
      frames.push_back(testing::makeSyntheticFrame(1280, 720, i / 60.0));
  }
  testing::ScratchFolder folder;
  const double childCpuBefore = childCpuSeconds();
  for (auto _ : state) {
    VideoSettings settings;
    settings.width = 1280;
    settings.height = 720;
    settings.framesPerSecond = 60;
    settings.preset = preset;
    VideoWriter video(folder / "bench.mp4", settings);
    for (const Image& frame : frames) video.addFrame(frame);
    video.finish();
  }
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()) * kFrames, benchmark::Counter::kIsRate);
  state.counters["file_KiB"] = double(std::filesystem::file_size(folder / "bench.mp4")) / 1024.0;
  // CPU time ffmpeg spent per frame (all its threads): what encoding takes from the machine,
  // independent of how busy the other cores are.
  state.counters["ffmpeg_cpu_ms/frame"] =
      (childCpuSeconds() - childCpuBefore) * 1e3 / (double(state.iterations()) * kFrames);
}
void BM_VideoEncode720p_Ultrafast(benchmark::State& state) { videoEncode(state, "ultrafast"); }
void BM_VideoEncode720p_Veryfast(benchmark::State& state) { videoEncode(state, "veryfast"); }
BENCHMARK(BM_VideoEncode720p_Ultrafast)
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
