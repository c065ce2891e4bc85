// The one place that fills glad's GL function pointers, from the current backend's
// own proc-address function (private to gamecam_render).
#pragma once

#include <glad/gl.h>

namespace gamecam::render::detail {

/// A GL entry point and the function that looks one up by name.
using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char*);

/// Points glad at `loader` unless it already is. Returns the GL version glad saw
/// (GLAD_VERSION_MAJOR * 10 + minor), 0 when loading failed.
int loadGl(GlProcLoader loader);

/// Forgets which loader is active (after its library's contexts are gone).
void forgetGlLoader(GlProcLoader loader);

}  // namespace gamecam::render::detail
