// A one-line progress display on stderr (frame, frames per second, ETA), redrawn in place.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace gamecam::render {

/// When the progress line is shown.
enum class ProgressMode {
  Auto,    ///< only when the stream is a terminal (isatty), so logs and CI output stay clean
  Always,  ///< even when redirected (tests, or users who want it in a log)
  Never    ///< `--quiet`
};

/// Prints "frame 120/1200  58.3 fps  ETA 0:18" with a carriage return, at most
/// ~10 times per second, and a final line with the total time from finish().
class ProgressLine {
 public:
  /// `totalFrames` <= 0 means unknown (no ETA, no total shown).
  ProgressLine(int totalFrames, ProgressMode mode = ProgressMode::Auto, std::FILE* stream = stderr);
  /// Calls finish() if it was not called.
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Reports that `framesDone` frames are complete; redraws if ~0.1 s passed since the last draw.
  void update(int framesDone);
  /// Draws the final state and ends the line with '\n' (only if something was drawn).
  void finish();
  /// Whether anything is printed at all.
  bool enabled() const { return enabled_; }

  /// The text of the line for the given state (no '\r'), e.g. "frame 120/1200  58.3 fps
  /// ETA 0:18". `elapsedSeconds` is wall time since construction.
  static std::string format(int framesDone, int totalFrames, double elapsedSeconds);

 private:
  void draw(int framesDone);

  std::FILE* stream_;
  int total_;
  bool enabled_;
  bool drawn_ = false;
  bool finished_ = false;
  int last_ = 0;
  std::size_t lastWidth_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace gamecam::render
