// EGL backends: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless) or the
// device platform on a software device (EGL_MESA_device_software), a configless
// OpenGL 3.3 core context with no surface; drawing goes to the Backend's FBO.
#include <cstring>
#include <string>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "backend_factories.h"
#include "gl_loader.h"

namespace gamecam::render::detail {
namespace {

#ifndef EGL_NO_CONFIG_KHR
#define EGL_NO_CONFIG_KHR ((EGLConfig)0)
#endif

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "EGL error 0x" + std::to_string(e);
  }
}

[[noreturn]] void fail(const std::string& what) {
  throw BackendError(what + " (" + eglErrorName(eglGetError()) + ")");
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[n] == ' ' || p[n] == '\0';
    if (startOk && endOk) return true;
  }
  return false;
}

GlProc eglLoader(const char* name) { return eglGetProcAddress(name); }

EGLDisplay openSurfaceless() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) {
    throw BackendError("EGL has no EGL_MESA_platform_surfaceless client extension");
  }
  EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) fail("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA) failed");
  return d;
}

EGLDisplay openSoftwareDevice() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_EXT_platform_device")) {
    throw BackendError("EGL has no EGL_EXT_platform_device client extension");
  }
  auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!queryDevices || !queryDeviceString) {
    throw BackendError("EGL lacks eglQueryDevicesEXT / eglQueryDeviceStringEXT");
  }
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (!queryDevices(16, devices, &count)) fail("eglQueryDevicesEXT failed");
  for (EGLint i = 0; i < count; ++i) {
    if (hasExtension(queryDeviceString(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) {
      EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      if (d == EGL_NO_DISPLAY) fail("eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT) failed");
      return d;
    }
  }
  throw BackendError("none of the " + std::to_string(count) +
                     " EGL devices has EGL_MESA_device_software");
}

class EglBackend final : public Backend {
 public:
  EglBackend(EglPlatform platform, int width, int height)
      : Backend(width, height), platform_(platform) {
    display_ = platform == EglPlatform::Surfaceless ? openSurfaceless() : openSoftwareDevice();
    EGLint major = 0, minor = 0;
    // Displays are shared per platform and never terminated: eglTerminate() would
    // destroy other backends' contexts on the same display and make Mesa
    // dlclose() its driver, whose leftovers LeakSanitizer then cannot name (and
    // tests/lsan.supp cannot suppress). eglInitialize() on an initialised display
    // is a no-op, so each backend may call it.
    if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize failed");
    try {
      start();
    } catch (...) {
      destroyContext();
      throw;
    }
  }
  ~EglBackend() override { shutdown(); }

  std::string name() const override {
    return platform_ == EglPlatform::Surfaceless ? "egl-surfaceless" : "egl-device";
  }

 protected:
  void makeContextCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      fail("eglMakeCurrent failed");
    }
  }

  void destroyContext() override {
    if (context_ != EGL_NO_CONTEXT) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
    }
    display_ = EGL_NO_DISPLAY;
  }

 private:
  void start() {
    const char* ext = eglQueryString(display_, EGL_EXTENSIONS);
    if (!hasExtension(ext, "EGL_KHR_no_config_context") &&
        !hasExtension(ext, "EGL_MESA_configless_context")) {
      throw BackendError(
          "the EGL display has neither EGL_KHR_no_config_context nor "
          "EGL_MESA_configless_context");
    }
    if (!hasExtension(ext, "EGL_KHR_surfaceless_context")) {
      throw BackendError("the EGL display has no EGL_KHR_surfaceless_context");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              3,
                              EGL_CONTEXT_MINOR_VERSION,
                              3,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 3.3 core, no config) failed");
    makeContextCurrent();
    initGl(eglLoader);
  }

  EglPlatform platform_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Backend> createEglBackend(EglPlatform platform, int width, int height) {
  return std::make_unique<EglBackend>(platform, width, height);
}

}  // namespace gamecam::render::detail
