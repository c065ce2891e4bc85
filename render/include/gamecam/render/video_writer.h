// MP4 (H.264) video writing: RGBA frames piped to an ffmpeg child process.
#pragma once

#include <memory>
#include <string>
#include <sys/types.h>

#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// How the video is encoded.
struct VideoSettings {
  int width = 1280;               ///< pixels; every frame must have this size
  int height = 720;               ///< pixels
  double framesPerSecond = 60.0;  ///< Hz, the script's fixed frame rate (e.g. 60, 30)
  /// The ffmpeg program: a name looked up on PATH, or a path containing a '/'.
  std::string ffmpeg = "ffmpeg";
  /// x264 preset. Measured by bench_output at 1280x720, crf 20, on a game-like frame:
  /// "ultrafast" costs ~10 ms of CPU per frame (all ffmpeg threads; what it takes away from
  /// llvmpipe) and writes ~1.1 MiB per second of 60 Hz video; "veryfast" costs ~16 ms per
  /// frame and writes ~4x smaller files. ultrafast keeps the render loop fastest.
  std::string preset = "ultrafast";
  int crf = 20;  ///< x264 constant rate factor: 0 lossless .. 51 worst; 18-23 looks clean
};

/// Writes frames to a video file through `ffmpeg -f rawvideo -pix_fmt rgba -i - -c:v libx264
/// -pix_fmt yuv420p` (H.264, yuv420p so every player can show it, +faststart for .mp4/.mov).
///
/// Frames are Image values, rows top to bottom, exactly as ffmpeg's rawvideo expects, so no
/// flip happens here: the producer (the GL read-back, which is bottom-up) flips into Image.
/// Odd sizes are padded by one black row/column (yuv420p needs even sizes).
///
/// ffmpeg writes to a temporary sibling file (see temporarySiblingPath()) that finish()
/// renames to `path` once ffmpeg exits successfully; on failure, or when the writer is
/// destroyed without finish(), ffmpeg is stopped and the temporary file removed, so `path`
/// is never a half-written video. ffmpeg's stderr is captured and quoted in errors.
/// A dead ffmpeg never raises SIGPIPE in this process: the write fails and throws.
///
/// Frames go to ffmpeg from a writer thread: addFrame() copies the frame into one of two
/// buffers and returns, so the caller renders the next frame while ffmpeg takes this one
/// (it waits only when both buffers are still queued). A failed write is reported by the
/// next addFrame() or by finish().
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

  /// Ends the stream, waits for ffmpeg and renames the file into place. Throws
  /// std::runtime_error with ffmpeg's exit status and stderr when it failed. Idempotent.
  void finish();

  /// Frames sent so far.
  int frameCount() const { return frames_; }
  /// The final path of the video.
  const std::string& path() const { return path_; }
  /// The ffmpeg command line, for logs.
  const std::string& commandLine() const { return commandLine_; }

 private:
  struct Queue;       // the writer thread and its two frame buffers
  void stopWriter();  // lets the writer thread send what is queued, then joins it
  int reap();         // stops the writer, closes the pipe, waits for ffmpeg; its status or -1
  void stopChild();   // kills and reaps ffmpeg
  [[noreturn]] void fail(const std::string& what, int rawStatus);  // cleans up, throws

  std::string path_;
  std::string tempPath_;
  std::string commandLine_;
  VideoSettings settings_;
  pid_t pid_ = -1;
  int pipeFd_ = -1;    // write end of ffmpeg's stdin
  int stderrFd_ = -1;  // memfd holding ffmpeg's stderr
  int frames_ = 0;
  bool finished_ = false;
  bool failed_ = false;
  std::unique_ptr<Queue> queue_;
};

}  // namespace gamecam::render
