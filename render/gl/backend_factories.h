// Constructors of the concrete backends and the environment diagnosis used by
// createBackend() (private to gamecam_render).
#pragma once

#include <memory>
#include <string>

#include <gamecam/render/backend.h>

namespace gamecam::render::detail {

/// Which EGL platform display to open.
enum class EglPlatform { Surfaceless, Device };

/// Starts an EGL context on `platform`; throws BackendError with a one-line reason.
std::unique_ptr<Backend> createEglBackend(EglPlatform platform, int width, int height);

/// Starts an OSMesa context (dlopen of libOSMesa); throws BackendError with a
/// one-line reason. Only defined when built with OSMesa.
std::unique_ptr<Backend> createOsmesaBackend(int width, int height);

/// Lines explaining what in the environment likely broke EGL / OSMesa (set
/// variables, missing files and the Debian packages that provide them).
std::string diagnoseEgl();
std::string diagnoseOsmesa();

}  // namespace gamecam::render::detail
