// DirectorPicture: the director's picture kept between frames.
#include "director_picture.h"

namespace gamecam::render::detail {

DirectorPicture::~DirectorPicture() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_) glDeleteRenderbuffers(1, &color_);
}

bool DirectorPicture::holds(const PixelRect& rect) const {
  return width_ > 0 && rect.width == width_ && rect.height == height_;
}

void DirectorPicture::keep(const PixelRect& rect, int frameHeight) {
  if (rect.empty()) return;
  if (!holds(rect)) {
    if (!fbo_) {
      glGenFramebuffers(1, &fbo_);
      glGenRenderbuffers(1, &color_);
    }
    GLint frame = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &frame);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, rect.width, rect.height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(frame));
    if (!complete) {
      width_ = height_ = 0;  // nothing kept: every frame draws its own picture
      return;
    }
    width_ = rect.width;
    height_ = rect.height;
  }
  copy(rect, frameHeight, true);
}

void DirectorPicture::show(const PixelRect& rect, int frameHeight) {
  if (holds(rect)) copy(rect, frameHeight, false);
}

void DirectorPicture::copy(const PixelRect& rect, int frameHeight, bool intoKept) {
  GLint frame = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &frame);
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  glDisable(GL_SCISSOR_TEST);  // it would clip the blit's destination
  const GLint x0 = rect.x, y0 = frameHeight - rect.y - rect.height;  // GL: bottom-left origin
  glBindFramebuffer(GL_READ_FRAMEBUFFER, intoKept ? GLuint(frame) : fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, intoKept ? fbo_ : GLuint(frame));
  if (intoKept) {
    glBlitFramebuffer(x0, y0, x0 + width_, y0 + height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  } else {
    glBlitFramebuffer(0, 0, width_, height_, x0, y0, x0 + width_, y0 + height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(frame));
  if (scissor) glEnable(GL_SCISSOR_TEST);
}

}  // namespace gamecam::render::detail
