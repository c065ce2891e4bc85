// DirectorPicture: the director's picture kept from the frame it was drawn in, so later frames
// can show it again instead of drawing the level a second time (private to gamecam_render).
#pragma once

#include <glad/gl.h>

#include <gamecam/render/view.h>

namespace gamecam::render::detail {

/// An RGBA8 renderbuffer of the picture's size in its own framebuffer object; the picture is
/// copied into it from the frame's framebuffer and back with glBlitFramebuffer (same format, no
/// scaling: a copy). Needs its context current; one thread.
class DirectorPicture {
 public:
  DirectorPicture() = default;
  ~DirectorPicture();
  DirectorPicture(const DirectorPicture&) = delete;
  DirectorPicture& operator=(const DirectorPicture&) = delete;

  /// Copies `rect` (pixels, origin top-left) of the bound draw framebuffer, `frameHeight` pixels
  /// high, into the kept picture (replacing it; storage made or resized as needed).
  void keep(const PixelRect& rect, int frameHeight);
  /// Whether a picture of `rect`'s size is kept.
  bool holds(const PixelRect& rect) const;
  /// Copies the kept picture into `rect` of the bound draw framebuffer. Only when holds(rect).
  void show(const PixelRect& rect, int frameHeight);
  /// Forgets the GL objects without deleting them (their context is gone).
  void abandon() {
    fbo_ = color_ = 0;
    width_ = height_ = 0;
  }

 private:
  /// Copies between the frame's framebuffer and the kept one, scissor test off meanwhile.
  void copy(const PixelRect& rect, int frameHeight, bool intoKept);

  GLuint fbo_ = 0, color_ = 0;
  int width_ = 0, height_ = 0;  // pixels of the kept picture; 0: none
};

}  // namespace gamecam::render::detail
