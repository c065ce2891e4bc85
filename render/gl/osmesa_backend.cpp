// OSMesa backend: Mesa's off-screen library, loaded with dlopen(RTLD_LOCAL) so its
// own gl* exports never clash with EGL's; an OpenGL 3.3 core context made current
// on a 1x1 client buffer, drawing into the Backend's FBO like the EGL backends.
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <string>

#include <GL/osmesa.h>

#include "backend_factories.h"

namespace gamecam::render::detail {
namespace {

using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
using DestroyContext = void (*)(OSMesaContext);
using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcAddress = OSMESAproc (*)(const char*);

/// libOSMesa's entry points. The library stays loaded for the process's life:
/// Mesa does not support unloading, and leak reports need its symbols.
struct OsmesaLibrary {
  CreateContextAttribs createContextAttribs = nullptr;
  DestroyContext destroyContext = nullptr;
  MakeCurrent makeCurrent = nullptr;
  GetProcAddress getProcAddress = nullptr;
};

const OsmesaLibrary& library() {
  static const OsmesaLibrary lib = [] {
    OsmesaLibrary l;
    const std::string path = std::string(GAMECAM_RENDER_LIBDIR) + "/libOSMesa.so.8";
    void* h = nullptr;
    std::string errors;
    for (const char* name : {"libOSMesa.so.8", path.c_str(), "libOSMesa.so"}) {
      h = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (h) break;
      errors += std::string(dlerror()) + "; ";
    }
    if (!h) throw BackendError("cannot load libOSMesa.so.8 (" + errors + "install libosmesa6)");
    l.createContextAttribs =
        reinterpret_cast<CreateContextAttribs>(dlsym(h, "OSMesaCreateContextAttribs"));
    l.destroyContext = reinterpret_cast<DestroyContext>(dlsym(h, "OSMesaDestroyContext"));
    l.makeCurrent = reinterpret_cast<MakeCurrent>(dlsym(h, "OSMesaMakeCurrent"));
    l.getProcAddress = reinterpret_cast<GetProcAddress>(dlsym(h, "OSMesaGetProcAddress"));
    if (!l.createContextAttribs || !l.destroyContext || !l.makeCurrent || !l.getProcAddress) {
      throw BackendError(
          "libOSMesa lacks OSMesaCreateContextAttribs/OSMesaMakeCurrent/"
          "OSMesaGetProcAddress (Mesa older than 11.2?)");
    }
    return l;
  }();
  return lib;
}

using GlProc = void (*)();
GlProc osmesaLoader(const char* name) { return library().getProcAddress(name); }

/// OSMesa 22.3 crashes inside OSMesaCreateContextAttribs when GALLIUM_DRIVER
/// names a driver it does not have: refuse before that happens.
void checkGalliumDriver() {
  const char* v = std::getenv("GALLIUM_DRIVER");
  if (!v || !*v || std::strcmp(v, "llvmpipe") == 0 || std::strcmp(v, "softpipe") == 0) return;
  throw BackendError(std::string("GALLIUM_DRIVER=") + v +
                     " is not a driver OSMesa has (llvmpipe, softpipe); unset it");
}

class OsmesaBackend final : public Backend {
 public:
  OsmesaBackend(int width, int height) : Backend(width, height) {
    checkGalliumDriver();
    const OsmesaLibrary& lib = library();
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = lib.createContextAttribs(attribs, nullptr);
    if (!context_) throw BackendError("OSMesaCreateContextAttribs(OpenGL 3.3 core) failed");
    try {
      makeContextCurrent();
      initGl(osmesaLoader);
    } catch (...) {
      destroyContext();
      throw;
    }
  }
  ~OsmesaBackend() override { shutdown(); }

  std::string name() const override { return "osmesa"; }

 protected:
  void makeContextCurrent() override {
    // Everything is drawn into the FBO; the client buffer only satisfies OSMesa.
    if (!library().makeCurrent(context_, clientBuffer_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw BackendError("OSMesaMakeCurrent failed");
    }
  }

  void destroyContext() override {
    if (context_) {
      library().destroyContext(context_);
      context_ = nullptr;
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char clientBuffer_[4] = {0, 0, 0, 0};
};

}  // namespace

std::unique_ptr<Backend> createOsmesaBackend(int width, int height) {
  return std::make_unique<OsmesaBackend>(width, height);
}

}  // namespace gamecam::render::detail
