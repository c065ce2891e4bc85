// A numbered PNG sequence (frame_00000.png, frame_00001.png, ...) written into a folder.
#pragma once

#include <string>

#include <gamecam/render/png_io.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// Writes every frame it is given as `<folder>/frame_NNNNN.png` (five digits, from 0), each
/// atomically (see writePng()). This is `--frames DIR`; `ffmpeg -i DIR/frame_%05d.png`
/// reads the result back.
class FrameSequence {
 public:
  /// Creates `folder` (and its parents) when missing, and removes stale `frame_NNNNN.png`
  /// files from an earlier, longer run so the folder holds exactly this run's frames (no other
  /// file is touched). Throws std::runtime_error naming the folder when it cannot be created
  /// or is not a folder.
  explicit FrameSequence(std::string folder, const PngWriteOptions& options = {});

  /// Numbers the frames from `index` instead of 0 (a segment of a longer run: its frame_NNNNN.png
  /// names are the whole run's). Call before the first addFrame().
  void startAt(int index) { first_ = index; }
  /// Writes the next frame and returns its path. Throws std::runtime_error on failure.
  std::string addFrame(const Image& frame);

  /// The path frame `index` has (or will have).
  std::string framePath(int index) const;
  /// Frames written so far (from the startAt() index).
  int frameCount() const { return count_; }
  /// The folder.
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
  PngWriteOptions options_;
  int first_ = 0;
  int count_ = 0;
};

}  // namespace gamecam::render
