// MP4 (H.264) video writing: frames converted to I420 here and piped to an ffmpeg child process.
#pragma once

#include <memory>
#include <string>
#include <sys/types.h>

#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// What VideoWriter pipes to ffmpeg.
enum class VideoPipeFormat {
  /// I420 converted in this process (BT.601, limited range; see the class comment): 1.5 bytes
  /// a pixel, and ffmpeg only encodes. The default: at 1280x720 the conversion costs ~0.4 ms
  /// here, ffmpeg's own (swscale) ~2 ms, and the pipe carries 1.4 MB instead of 3.7 MB a
  /// frame; bench_output, crf 20 on ffmpeg's threads: 9.3 -> 5.9 ms of CPU per frame in all.
  Yuv420,
  /// The RGBA frames as they are (4 bytes a pixel); ffmpeg converts. Kept to compare against.
  Rgba,
};

/// How ffmpeg is scheduled next to the render loop.
enum class EncoderPriority {
  /// The default: ffmpeg runs under SCHED_IDLE, on the CPU time the render loop leaves, so it
  /// never preempts one of llvmpipe's rasterizer threads, which would stall the whole frame
  /// (llvmpipe waits for its slowest thread). Measured by bench_render at 1280x720, tour
  /// frames, interleaved runs: 13.9 -> 12.8 ms and 13.2 -> 12.2 ms per frame (-8 %) against
  /// Normal. The render loop waits for ffmpeg when its buffers are full, which gives ffmpeg
  /// the CPU. Should other processes keep every CPU busy, a starved ffmpeg would hold the
  /// render loop up; so when a frame has waited 0.5 s for ffmpeg, it is made Normal for the
  /// rest of the video. Where the process may not undo SCHED_IDLE (no CAP_SYS_NICE and an
  /// RLIMIT_NICE below 20, as for most non-root users), ffmpeg starts Normal instead.
  Background,
  /// ffmpeg competes for the CPUs as an ordinary process.
  Normal,
};

/// How the video is encoded.
struct VideoSettings {
  int width = 1280;               ///< pixels; every frame must have this size
  int height = 720;               ///< pixels
  double framesPerSecond = 60.0;  ///< Hz, the script's fixed frame rate (e.g. 60, 30)
  /// The ffmpeg program: a name looked up on PATH, or a path containing a '/'.
  std::string ffmpeg = "ffmpeg";
  /// x264 preset. Measured by bench_output at 1280x720 (qp 20, one thread, I420 pipe) on a
  /// game-like frame: "ultrafast" costs ~4.5 ms of CPU per frame (ffmpeg and this process
  /// together; what it takes away from llvmpipe) and writes ~1.1 MiB per second of 60 Hz video;
  /// "veryfast" costs ~14.5 ms per frame and writes ~2x smaller files. ultrafast keeps the
  /// render loop fastest.
  std::string preset = "ultrafast";
  /// x264 constant quantiser (`-qp`): 0 lossless .. 51 worst; -1 selects `crf` instead.
  /// A constant quantiser spares x264 the per-frame analysis a rate factor needs (measured on
  /// 720p tour frames, ultrafast, one thread: ~2.6 ms against ~3.3 ms of CPU per frame for crf
  /// 20). qp 20 keeps 47.6 dB of luma PSNR against the frames fed in (crf 20: 48.8 dB) and
  /// writes ~8 % smaller files; decoded, the video is 40.8 dB (RGB PSNR) from the rendered
  /// frames, as the old crf 20 video through ffmpeg's own conversion was (40.9 dB).
  int qp = 20;
  int crf = 20;  ///< x264 constant rate factor, used when qp is -1: 0 lossless .. 51 worst
  /// x264 threads; 0 lets ffmpeg choose (1.5 per core). One thread costs the least CPU in all
  /// (~10 % less than two or auto here) and encodes 720p at ~300 fps, ahead of any render loop.
  /// With ffmpeg in the background (EncoderPriority::Background), 2, 3, 4 or auto frame threads
  /// did not move the tour's 720p throughput against one (bench_render, rows interleaved in one
  /// process, 12-20 runs each: -3 % to +11 %, inside this machine's run-to-run noise).
  int threads = 1;
  /// Frames from one key frame to the next (x264 keyint, scene cuts off); 0: x264's default
  /// (250, key frames also at scene cuts). `gamecam play` gives one second, so a segment
  /// (`--segment`) cut on a second starts on a key frame and encodes to the same pictures.
  int keyframeInterval = 0;
  /// What is piped to ffmpeg (see VideoPipeFormat).
  VideoPipeFormat pipeFormat = VideoPipeFormat::Yuv420;
  /// How ffmpeg is scheduled (see EncoderPriority).
  EncoderPriority priority = EncoderPriority::Background;
};

/// Writes frames to a video file through an ffmpeg child process: H.264 (libx264), yuv420p so
/// every player can show it, +faststart for .mp4/.mov.
///
/// By default (VideoPipeFormat::Yuv420) addFrame() converts each frame to I420 itself, BT.601
/// with limited ("tv") range as ffmpeg's own conversion did, and pipes it as `-f rawvideo
/// -pix_fmt yuv420p`; the stream is tagged so (matrix smpte170m, range tv; primaries bt709 and
/// transfer iec61966-2-1, i.e. sRGB, which is what the frames hold). Odd sizes are padded by one
/// black row/column (yuv420p needs even sizes), as before.
///
/// Frames are Image values, rows top to bottom (as Backend::readPixels() delivers them), so no
/// flip happens here.
///
/// ffmpeg writes to a temporary sibling file (see temporarySiblingPath()) that finish()
/// renames to `path` once ffmpeg exits successfully; on failure, or when the writer is
/// destroyed without finish(), ffmpeg is stopped and the temporary file removed, so `path`
/// is never a half-written video. ffmpeg's stderr is captured and quoted in errors.
/// A dead ffmpeg never raises SIGPIPE in this process: the write fails and throws.
///
/// Frames go to ffmpeg from a writer thread: addFrame() converts the frame into a spare one of
/// three buffers and returns (takeFrame() hands the pixels over for the thread to convert), so
/// the caller renders the next frame while ffmpeg takes this one (it waits only when ffmpeg is
/// a frame behind). The thread hands the buffers' pages to
/// the pipe with vmsplice() (write() where the kernel refuses), so ffmpeg reads them without
/// a copy into the pipe; a buffer is refilled only once ffmpeg has read it. The caller's Image
/// is not used after addFrame() returns. A failed write is reported by the next addFrame()
/// or by finish().
class VideoWriter {
 public:
  /// Starts ffmpeg. Throws std::invalid_argument for bad settings, std::runtime_error when
  /// the folder of `path` is not writable or ffmpeg cannot be started (missing: the message
  /// names the Debian package `ffmpeg`).
  VideoWriter(std::string path, const VideoSettings& settings);
  /// Abandons an unfinished video: stops ffmpeg, removes the temporary file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Queues one frame (must be settings.width x settings.height) for ffmpeg. Throws
  /// std::invalid_argument on a size mismatch, std::runtime_error when ffmpeg has failed
  /// (with its stderr).
  void addFrame(const Image& frame);
  /// Queues one frame as addFrame() does, but takes its pixels instead of converting them on
  /// the caller's thread: the writer thread converts them (~0.4 ms at 1280x720) while the
  /// caller renders the next frame. On two busy cores the tour's throughput did not move
  /// measurably either way (bench_render), but the render thread is free sooner. `frame` is
  /// left holding a recycled buffer of the same size whose pixels mean nothing, to render
  /// into. With VideoPipeFormat::Rgba this is addFrame().
  void takeFrame(Image& frame);

  /// Ends the stream, waits for ffmpeg and renames the file into place. Throws
  /// std::runtime_error with ffmpeg's exit status and stderr when it failed. Idempotent.
  void finish();

  /// Frames sent so far.
  int frameCount() const { return frames_; }
  /// The final path of the video.
  const std::string& path() const { return path_; }
  /// The ffmpeg command line, for logs.
  const std::string& commandLine() const { return commandLine_; }
  /// Whether ffmpeg runs in the background (SCHED_IDLE) now: false for EncoderPriority::Normal,
  /// where the process may not undo it, and once a starved ffmpeg has been made Normal.
  bool encoderInBackground() const { return background_; }
  /// ffmpeg's process id while it runs, -1 once it has been waited for; for logs and tests.
  pid_t encoderPid() const { return pid_; }

 private:
  struct Queue;       // the writer thread, its three frame buffers and two RGBA slots
  void stopWriter();  // lets the writer thread send what is queued, then joins it
  int reap();         // stops the writer, closes the pipe, waits for ffmpeg; its status or -1
  void stopChild();   // kills and reaps ffmpeg
  void removeTemp();  // removes the temporary file (and its interrupt registration)
  void raiseEncoderPriority();                // every ffmpeg thread from SCHED_IDLE to SCHED_OTHER
  void checkFrame(const Image& frame) const;  // throws for a finished video or a wrong size
  void queued(int err);  // counts a queued frame, or fails with the queue's error
  [[noreturn]] void fail(const std::string& what, int rawStatus);  // cleans up, throws

  std::string path_;
  std::string tempPath_;
  std::string commandLine_;
  VideoSettings settings_;
  pid_t pid_ = -1;
  int pipeFd_ = -1;     // write end of ffmpeg's stdin
  int stderrFd_ = -1;   // memfd holding ffmpeg's stderr
  int tempSlot_ = -1;   // registerTemporaryFile handle of tempPath_
  int childSlot_ = -1;  // registerChildProcess handle of pid_
  int frames_ = 0;
  bool finished_ = false;
  bool failed_ = false;
  bool background_ = false;
  std::unique_ptr<Queue> queue_;
};

}  // namespace gamecam::render
