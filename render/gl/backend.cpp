// Backend: the shared framebuffer object, read-back and life cycle; createBackend():
// tries the candidates in order and explains every failure.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <sys/stat.h>

#include <gamecam/render/backend.h>

#include "backend_factories.h"
#include "gl_loader.h"

namespace gamecam::render {
namespace {

/// The backend whose context is current on this (the only rendering) thread.
Backend* g_current = nullptr;

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return (v && *v) ? v : nullptr;
}

const char* kLibDir = GAMECAM_RENDER_LIBDIR;

/// GL_PACK_INVERT_MESA (GL_MESA_pack_invert); the glad loader is generated without extensions.
constexpr GLenum kPackInvertMesa = 0x8758;

}  // namespace

Backend::Backend(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw BackendError("render backend: framebuffer size " + std::to_string(width) + "x" +
                       std::to_string(height) + " is invalid; use 1..16384 pixels per side");
  }
}

Backend::~Backend() = default;

void Backend::initGl(GlProcLoader loader) {
  loader_ = loader;
  const int version = detail::loadGl(loader);
  if (version == 0) throw BackendError("glad could not load OpenGL through the context");
  renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw BackendError("the context is OpenGL " + version_ + ", 3.3 core is needed");
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width_ > maxSize || height_ > maxSize) {
    throw BackendError("framebuffer " + std::to_string(width_) + "x" + std::to_string(height_) +
                       " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(maxSize));
  }
  // Mesa's GL_MESA_pack_invert lets glReadPixels write the rows top to bottom itself, which
  // saves a copy of the whole frame per read-back (see readsTopDown()).
  GLint extensions = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
  packInvertAvailable_ = false;
  for (GLint i = 0; i < extensions; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (name && std::strcmp(name, "GL_MESA_pack_invert") == 0) packInvertAvailable_ = true;
  }
  packInvert_ = packInvertAvailable_;
  glGenRenderbuffers(1, &colorBuffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
  // Plain RGBA8 holding sRGB-encoded values, which the shaders write (no sRGB framebuffer:
  // llvmpipe's encode of every written pixel was a fifth of the tour's frame).
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  glGenRenderbuffers(1, &depthBuffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depthBuffer_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    std::ostringstream msg;
    msg << "the RGBA8 colour + depth framebuffer is incomplete (status 0x" << std::hex << status
        << ")";
    throw BackendError(msg.str());
  }
  // Start from known pixels: nothing is ever read uninitialised.
  glViewport(0, 0, width_, height_);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  if (glGetError() != GL_NO_ERROR) throw BackendError("GL error while creating the framebuffer");
  alive_ = true;
  g_current = this;
}

void Backend::makeCurrent() {
  if (!alive_) throw BackendError("render backend '" + name() + "' is shut down");
  if (g_current != this) {
    makeContextCurrent();
    g_current = this;
  }
  detail::loadGl(loader_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

void Backend::readPixels(Image& out) {
  makeCurrent();
  out.width = width_;
  out.height = height_;
  const std::size_t rowBytes = static_cast<std::size_t>(width_) * 4;
  const std::size_t bytes = rowBytes * static_cast<std::size_t>(height_);
  out.rgba.resize(bytes);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  // GL's first row is the bottom one; Image rows run top to bottom.
  if (packInvert_) {
    // GL_MESA_pack_invert: Mesa writes the rows in that order itself.
    glPixelStorei(kPackInvertMesa, GL_TRUE);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    glPixelStorei(kPackInvertMesa, GL_FALSE);
    return;
  }
  // Without it: read into a scratch buffer and copy each row once to its place (cheaper
  // than swapping rows).
  rowScratch_.resize(bytes);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rowScratch_.data());
  for (int y = 0; y < height_; ++y) {
    std::memcpy(out.rgba.data() + rowBytes * static_cast<std::size_t>(height_ - 1 - y),
                rowScratch_.data() + rowBytes * static_cast<std::size_t>(y), rowBytes);
  }
}

void Backend::shutdown() {
  if (!alive_) return;
  makeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &colorBuffer_);
  glDeleteRenderbuffers(1, &depthBuffer_);
  glFinish();
  fbo_ = colorBuffer_ = depthBuffer_ = 0;
  alive_ = false;
  destroyContext();
  if (g_current == this) g_current = nullptr;
  detail::forgetGlLoader(loader_);
}

bool osmesaCompiledIn() {
#ifdef GAMECAM_RENDER_HAS_OSMESA
  return true;
#else
  return false;
#endif
}

std::vector<std::string> backendNames() {
  return {"auto", "egl", "egl-surfaceless", "egl-device", "osmesa"};
}

namespace detail {

std::string diagnoseEgl() {
  std::ostringstream out;
  const std::string vendorJson = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";
  if (const char* v = env("__EGL_VENDOR_LIBRARY_FILENAMES")) {
    out << "  __EGL_VENDOR_LIBRARY_FILENAMES=" << v
        << " is set: glvnd loads only those EGL vendors; unset it (Mesa's is " << vendorJson
        << ")\n";
  }
  if (const char* v = env("__EGL_VENDOR_LIBRARY_DIRS")) {
    out << "  __EGL_VENDOR_LIBRARY_DIRS=" << v
        << " is set: glvnd looks for EGL vendors only there; unset it\n";
  }
  if (!fileExists(vendorJson) && !fileExists("/etc/glvnd/egl_vendor.d/50_mesa.json")) {
    out << "  " << vendorJson << " is missing: install libegl-mesa0\n";
  }
  if (!fileExists(std::string(kLibDir) + "/libEGL_mesa.so.0")) {
    out << "  " << kLibDir << "/libEGL_mesa.so.0 is missing: install libegl-mesa0\n";
  }
  const std::string defaultDri = std::string(kLibDir) + "/dri";
  if (const char* v = env("LIBGL_DRIVERS_PATH")) {
    out << "  LIBGL_DRIVERS_PATH=" << v << " is set: Mesa looks for swrast_dri.so only there";
    if (!fileExists(std::string(v) + "/swrast_dri.so")) out << " and it is not there";
    out << "; unset it\n";
  }
  if (!fileExists(defaultDri + "/swrast_dri.so")) {
    out << "  " << defaultDri << "/swrast_dri.so is missing: install libgl1-mesa-dri\n";
  }
  if (const char* v = env("GALLIUM_DRIVER")) {
    if (std::strcmp(v, "llvmpipe") != 0) {
      out << "  GALLIUM_DRIVER=" << v << " is set; unset it or set GALLIUM_DRIVER=llvmpipe\n";
    }
  }
  if (const char* v = env("MESA_LOADER_DRIVER_OVERRIDE")) {
    out << "  MESA_LOADER_DRIVER_OVERRIDE=" << v << " is set; unset it\n";
  }
  return out.str();
}

std::string diagnoseOsmesa() {
  std::ostringstream out;
  if (!osmesaCompiledIn()) {
    out << "  this build has no OSMesa backend: install libosmesa6-dev and rebuild (OSMesa is "
           "gone from Mesa >= 25.1; use --backend egl there)\n";
    return out.str();
  }
  if (!fileExists(std::string(kLibDir) + "/libOSMesa.so.8")) {
    out << "  " << kLibDir << "/libOSMesa.so.8 is missing: install libosmesa6\n";
  }
  if (const char* v = env("GALLIUM_DRIVER")) {
    if (std::strcmp(v, "llvmpipe") != 0 && std::strcmp(v, "softpipe") != 0) {
      out << "  GALLIUM_DRIVER=" << v << " is set; unset it or set GALLIUM_DRIVER=llvmpipe\n";
    }
  }
  return out.str();
}

#ifndef GAMECAM_RENDER_HAS_OSMESA
std::unique_ptr<Backend> createOsmesaBackend(int, int) {
  throw BackendError(
      "OSMesa support is not compiled in (pkg-config found no osmesa when this was built)");
}
#endif

}  // namespace detail

std::unique_ptr<Backend> createBackend(const std::string& which, int width, int height) {
  enum Kind { Surfaceless, Device, Osmesa };
  static const char* const kNames[] = {"egl-surfaceless", "egl-device", "osmesa"};
  std::vector<Kind> candidates;
  if (which == "auto" || which == "egl" || which == "egl-surfaceless") {
    candidates.push_back(Surfaceless);
  }
  if (which == "auto" || which == "egl" || which == "egl-device") candidates.push_back(Device);
  if (which == "auto" || which == "osmesa") candidates.push_back(Osmesa);
  if (candidates.empty()) {
    std::string names;
    for (const auto& n : backendNames()) names += (names.empty() ? "" : ", ") + n;
    throw BackendError("unknown render backend '" + which + "'; choose one of: " + names);
  }

  std::string failures;
  bool triedEgl = false, triedOsmesa = false;
  for (Kind kind : candidates) {
    (kind == Osmesa ? triedOsmesa : triedEgl) = true;
    try {
      std::unique_ptr<Backend> b =
          kind == Osmesa
              ? detail::createOsmesaBackend(width, height)
              : detail::createEglBackend(kind == Surfaceless ? detail::EglPlatform::Surfaceless
                                                             : detail::EglPlatform::Device,
                                         width, height);
      b->fallbackReason_ = failures;
      return b;
    } catch (const BackendError& e) {
      failures += std::string("  ") + kNames[kind] + ": " + e.what() + "\n";
    }
  }

  std::string hints;
  auto addHints = [&hints](const std::string& lines) {
    std::size_t start = 0;
    while (start < lines.size()) {
      const std::size_t end = lines.find('\n', start);
      const std::string line = lines.substr(start, end - start + 1);
      if (hints.find(line) == std::string::npos) hints += line;
      start = end == std::string::npos ? lines.size() : end + 1;
    }
  };
  if (triedEgl) addHints(detail::diagnoseEgl());
  if (triedOsmesa) addHints(detail::diagnoseOsmesa());
  std::string msg = "no OpenGL backend could start (--backend " + which + ", " +
                    std::to_string(width) + "x" + std::to_string(height) + "):\n" + failures;
  msg += hints.empty() ? "likely cause: not found in the environment\n" : "likely cause:\n" + hints;
  msg += "needs: ";
  if (triedEgl) msg += "EGL: Debian packages libegl-mesa0 and libgl1-mesa-dri";
  if (triedEgl && triedOsmesa) msg += "; ";
  if (triedOsmesa) msg += "OSMesa: libosmesa6 (and libosmesa6-dev when building)";
  if (which != "auto") msg += "; or try --backend auto";
  throw BackendError(msg);
}

}  // namespace gamecam::render
