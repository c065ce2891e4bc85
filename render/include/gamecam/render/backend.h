// An off-screen OpenGL 3.3 core context with its framebuffer: EGL (surfaceless or
// device platform) or OSMesa, created by name, drawn into, read back, shut down.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// Thrown when a backend cannot start or is used wrongly. The message names what
/// failed, the package or environment variable to blame and what to do.
class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One GL context rendering into its own RGBA8 (sRGB) colour + depth/stencil
/// framebuffer object of a fixed size. Not copyable; one thread at a time.
///
/// All GL calls of the library go through a loader (glad) filled from the
/// backend's own eglGetProcAddress / OSMesaGetProcAddress, so EGL and OSMesa
/// backends can live in one process; makeCurrent() switches between them.
class Backend {
 public:
  virtual ~Backend();
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  /// "egl-surfaceless", "egl-device" or "osmesa": what actually runs.
  virtual std::string name() const = 0;

  /// Framebuffer width in pixels.
  int width() const { return width_; }
  /// Framebuffer height in pixels.
  int height() const { return height_; }

  /// Makes this context current on the calling thread (cheap when it already is),
  /// points the GL loader at it and binds its framebuffer object.
  void makeCurrent();

  /// Reads the whole framebuffer back: RGBA8, sRGB-encoded, top row first.
  /// Waits for rendering to finish. Reuses out's storage when the size matches.
  void readPixels(Image& out);

  /// Whether readPixels() lets GL write the rows top to bottom (GL_MESA_pack_invert, which
  /// every Mesa has) instead of reading bottom-up and copying each row to its place: the
  /// same pixels, one copy of the frame less (at 1920x1080 ~0.3 ms of a 4.5 ms clear +
  /// read-back). true when the context offers the extension.
  bool readsTopDown() const { return packInvert_; }
  /// Turns the top-down read off (or on again, where the context offers it); for tests that
  /// compare the two paths.
  void setReadsTopDown(bool on) { packInvert_ = on && packInvertAvailable_; }

  /// The GL name of the framebuffer object everything is drawn into.
  unsigned framebuffer() const { return fbo_; }

  /// Why createBackend() skipped the candidates it tried before this one, one
  /// "name: reason" line each; empty when the first candidate started.
  const std::string& fallbackReason() const { return fallbackReason_; }

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& glRenderer() const { return renderer_; }
  /// GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6".
  const std::string& glVersion() const { return version_; }

  /// Frees the framebuffer and destroys the context. Idempotent; the destructor
  /// calls it. GL objects of a Renderer must be freed before (destroy it first).
  void shutdown();

 protected:
  /// A GL entry point and the function that looks one up by name
  /// (eglGetProcAddress, OSMesaGetProcAddress).
  using GlProc = void (*)();
  using GlProcLoader = GlProc (*)(const char*);

  Backend(int width, int height);
  /// Finishes construction once the derived context is current: loads GL through
  /// `loader`, checks for OpenGL 3.3 and creates the framebuffer object.
  void initGl(GlProcLoader loader);
  virtual void makeContextCurrent() = 0;
  virtual void destroyContext() = 0;
  bool alive() const { return alive_; }

 private:
  int width_ = 0;
  int height_ = 0;
  unsigned fbo_ = 0;
  unsigned colorBuffer_ = 0;
  unsigned depthBuffer_ = 0;
  bool alive_ = false;
  bool packInvertAvailable_ = false;  // the context offers GL_MESA_pack_invert
  bool packInvert_ = false;           // readPixels() uses it
  GlProcLoader loader_ = nullptr;
  std::string renderer_;
  std::string version_;
  std::string fallbackReason_;
  friend std::unique_ptr<Backend> createBackend(const std::string&, int, int);
  std::vector<unsigned char> rowScratch_;
};

/// Creates and initialises a backend with a `width` x `height` framebuffer.
/// `which`: "auto" (EGL surfaceless, then EGL device, then OSMesa), "egl"
/// (surfaceless, then device), "egl-surfaceless", "egl-device" or "osmesa".
/// Throws BackendError naming every attempt's failure and the likely fix
/// (missing libegl-mesa0 / libgl1-mesa-dri / libosmesa6, or a variable such as
/// __EGL_VENDOR_LIBRARY_FILENAMES, LIBGL_DRIVERS_PATH or GALLIUM_DRIVER).
std::unique_ptr<Backend> createBackend(const std::string& which, int width, int height);

/// The names createBackend() accepts, "auto" first.
std::vector<std::string> backendNames();

/// True when this build contains the OSMesa backend (libosmesa6-dev was found).
bool osmesaCompiledIn();

}  // namespace gamecam::render
