// Fills glad's GL function pointers from one backend's proc-address function.
#include "gl_loader.h"

namespace gamecam::render::detail {
namespace {
GlProcLoader g_active = nullptr;
int g_version = 0;

GLADapiproc callActive(const char* name) { return g_active(name); }
}  // namespace

int loadGl(GlProcLoader loader) {
  if (loader == g_active && g_version != 0) return g_version;
  g_active = loader;
  const int v = gladLoadGL(callActive);
  g_version = v ? GLAD_VERSION_MAJOR(v) * 10 + GLAD_VERSION_MINOR(v) : 0;
  if (!v) g_active = nullptr;
  return g_version;
}

void forgetGlLoader(GlProcLoader loader) {
  if (g_active == loader) {
    g_active = nullptr;
    g_version = 0;
  }
}

}  // namespace gamecam::render::detail
