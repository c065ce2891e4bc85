// A missing or broken backend gives a clear error that names the variable or
// package to blame: each case breaks the environment of a render_probe child
// process the way it really breaks here.
#include <gtest/gtest.h>

#include <gamecam/render/backend.h>

#include "child_process.h"

namespace gamecam::render {
namespace {

using testing::runChild;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(BackendError, EglWithoutMesasVendorNamesTheVariableAndThePackage) {
  const auto r =
      runChild(GAMECAM_RENDER_PROBE, {"egl"}, {{"__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent"}});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_TRUE(has(r.output, "egl-surfaceless:")) << r.output;
  EXPECT_TRUE(has(r.output, "egl-device:")) << r.output;
  EXPECT_TRUE(has(r.output, "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent is set")) << r.output;
  EXPECT_TRUE(has(r.output, "libegl-mesa0")) << r.output;
}

TEST(BackendError, AutoFallsBackToOsmesaWhenEglIsBrokenAndSaysWhy) {
  const auto r = runChild(GAMECAM_RENDER_PROBE, {"auto"},
                          {{"__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent"}});
  if (!osmesaCompiledIn()) {
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(has(r.output, "libosmesa6-dev")) << r.output;
    return;
  }
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(has(r.output, "backend=osmesa\n")) << r.output;
  EXPECT_TRUE(has(r.output, "renderer=llvmpipe")) << r.output;
  EXPECT_TRUE(has(r.output, "fallback=  egl-surfaceless: EGL has no EGL_MESA_platform_surfaceless"))
      << r.output;
}

TEST(BackendError, EglWithoutTheSoftwareDriverNamesLibglDriversPathAndThePackage) {
  const auto r = runChild(GAMECAM_RENDER_PROBE, {"egl"}, {{"LIBGL_DRIVERS_PATH", "/nonexistent"}});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_TRUE(has(r.output, "eglInitialize failed (EGL_NOT_INITIALIZED)")) << r.output;
  EXPECT_TRUE(has(r.output, "LIBGL_DRIVERS_PATH=/nonexistent is set")) << r.output;
  EXPECT_TRUE(has(r.output, "libgl1-mesa-dri")) << r.output;
}

TEST(BackendError, AnUnknownGalliumDriverFailsEveryBackendCleanlyInsteadOfCrashing) {
  // OSMesa 22.3 itself segfaults with GALLIUM_DRIVER=bogus; the backend refuses first.
  const auto r = runChild(GAMECAM_RENDER_PROBE, {"auto"}, {{"GALLIUM_DRIVER", "bogus"}});
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_TRUE(has(r.output, "no OpenGL backend could start (--backend auto")) << r.output;
  EXPECT_TRUE(has(r.output, "egl-surfaceless:")) << r.output;
  EXPECT_TRUE(has(r.output, "osmesa:")) << r.output;
  EXPECT_TRUE(has(r.output, "GALLIUM_DRIVER=bogus is set")) << r.output;
}

TEST(BackendError, OsmesaAloneWithABrokenDriverVariableSaysWhichVariable) {
  const auto r = runChild(GAMECAM_RENDER_PROBE, {"osmesa"}, {{"GALLIUM_DRIVER", "bogus"}});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_TRUE(has(r.output, osmesaCompiledIn() ? "GALLIUM_DRIVER=bogus" : "libosmesa6-dev"))
      << r.output;
  EXPECT_TRUE(has(r.output, "or try --backend auto")) << r.output;
}

TEST(BackendError, TheProbeStartsNormallyInAnUntouchedEnvironment) {
  // The cases above fail because of what they change, not because the probe cannot run.
  const auto r = runChild(GAMECAM_RENDER_PROBE, {"auto"}, {});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(has(r.output, "backend=egl-surfaceless\n")) << r.output;
  EXPECT_TRUE(has(r.output, "fallback=\n")) << r.output;
}

}  // namespace
}  // namespace gamecam::render
