// Each backend starts a real Mesa context, renders a known scene and reads it
// back the right way up; names, sizes and bad requests give clear errors.
#include <gtest/gtest.h>

#include <gamecam/render/backend.h>
#include <gamecam/render/png_io.h>
#include <gamecam/render/renderer.h>

#include "test_scenes.h"

namespace gamecam::render {
namespace {

using testing::boxScene;
using testing::boxSceneFrame;
using testing::kBoxFaceColor;
using testing::kGroundColor;
using testing::kSkyColor;
using testing::pixelIs;

std::unique_ptr<Backend> startOrSkip(const std::string& name, int w, int h) {
  if (name == "osmesa" && !osmesaCompiledIn()) return nullptr;
  return createBackend(name, w, h);
}

class EachBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(EachBackend, StartsAnOpenGl33CoreContextOnLlvmpipe) {
  auto backend = startOrSkip(GetParam(), 64, 48);
  if (!backend) GTEST_SKIP() << "built without OSMesa";
  EXPECT_EQ(backend->name(), GetParam());
  EXPECT_EQ(backend->width(), 64);
  EXPECT_EQ(backend->height(), 48);
  EXPECT_NE(backend->glVersion().find("Core Profile"), std::string::npos) << backend->glVersion();
  EXPECT_NE(backend->glRenderer().find("llvmpipe"), std::string::npos) << backend->glRenderer();
  EXPECT_TRUE(backend->fallbackReason().empty());
}

TEST_P(EachBackend, RendersTheBoxSceneWithSkyBoxAndGroundWhereExpected) {
  const int w = 160, h = 90;
  auto backend = startOrSkip(GetParam(), w, h);
  if (!backend) GTEST_SKIP() << "built without OSMesa";
  Renderer renderer(*backend);
  renderer.upload(boxScene());
  Image image;
  renderer.render(boxSceneFrame(w, h), image);
  writePng(testing::outputPath("box_scene_" + GetParam() + ".png"), image);

  ASSERT_EQ(image.width, w);
  ASSERT_EQ(image.height, h);
  ASSERT_EQ(image.rgba.size(), static_cast<std::size_t>(w * h * 4));
  // The box's front face fills the centre; the sky is above it, the ground below.
  EXPECT_TRUE(pixelIs(image, w / 2, h / 2, kBoxFaceColor)) << "centre";
  EXPECT_TRUE(pixelIs(image, w / 2 - 10, h / 2 + 8, kBoxFaceColor)) << "inside the face";
  EXPECT_TRUE(pixelIs(image, w / 2, 3, kSkyColor)) << "top";
  EXPECT_TRUE(pixelIs(image, 3, h / 2 - 2, kSkyColor)) << "left, above the horizon";
  EXPECT_TRUE(pixelIs(image, w / 2, h - 3, kGroundColor)) << "bottom";
  EXPECT_TRUE(pixelIs(image, 3, h / 2 + 3, kGroundColor)) << "left, below the horizon";
  // Every pixel is opaque.
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
}

TEST_P(EachBackend, ReadsBackTheTopRowFirst) {
  // Only the top half of the framebuffer is a viewport; the rest keeps the clear
  // colour (the sky's horizon colour).
  const int w = 64, h = 64;
  auto backend = startOrSkip(GetParam(), w, h);
  if (!backend) GTEST_SKIP() << "built without OSMesa";
  Renderer renderer(*backend);
  renderer.upload(boxScene());
  Frame f = boxSceneFrame(w, h / 2);
  f.main.viewport = {0, 0, w, h / 2};
  f.environment.sky.horizonColor = {0.0f, 1.0f, 0.0f};  // the clear colour
  f.environment.ground.enabled = false;
  Image image;
  renderer.render(f, image);
  EXPECT_TRUE(pixelIs(image, w / 2, h / 4, kBoxFaceColor)) << "the picture is on top";
  EXPECT_TRUE(pixelIs(image, w / 2, 3 * h / 4, {0.0f, 1.0f, 0.0f})) << "clear colour below";
}

TEST_P(EachBackend, ReadsTheSamePixelsTopDownAsByCopyingRows) {
  const int w = 96, h = 54;
  auto backend = startOrSkip(GetParam(), w, h);
  if (!backend) GTEST_SKIP() << "built without OSMesa";
  EXPECT_TRUE(backend->readsTopDown()) << "Mesa offers GL_MESA_pack_invert";
  Renderer renderer(*backend);
  renderer.upload(boxScene());
  Image topDown, copied;
  renderer.render(boxSceneFrame(w, h), topDown);
  backend->setReadsTopDown(false);
  EXPECT_FALSE(backend->readsTopDown());
  backend->readPixels(copied);
  backend->setReadsTopDown(true);
  EXPECT_TRUE(backend->readsTopDown());
  ASSERT_EQ(copied.rgba.size(), topDown.rgba.size());
  EXPECT_TRUE(copied.rgba == topDown.rgba);
  EXPECT_TRUE(pixelIs(copied, w / 2, 3, kSkyColor)) << "top";
  EXPECT_TRUE(pixelIs(copied, w / 2, h - 3, kGroundColor)) << "bottom";
}

INSTANTIATE_TEST_SUITE_P(Backends, EachBackend,
                         ::testing::Values("egl-surfaceless", "egl-device", "osmesa"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(CreateBackend, AutoPrefersEglSurfaceless) {
  auto backend = createBackend("auto", 32, 32);
  EXPECT_EQ(backend->name(), "egl-surfaceless");
}

TEST(CreateBackend, EglMeansSurfacelessFirst) {
  EXPECT_EQ(createBackend("egl", 32, 32)->name(), "egl-surfaceless");
}

TEST(CreateBackend, RejectsAnUnknownNameListingTheValidOnes) {
  try {
    createBackend("vulkan", 32, 32);
    FAIL() << "no error";
  } catch (const BackendError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'vulkan'"), std::string::npos) << msg;
    for (const auto& n : backendNames()) EXPECT_NE(msg.find(n), std::string::npos) << msg;
  }
}

TEST(CreateBackend, RejectsAnEmptyFramebuffer) {
  EXPECT_THROW(createBackend("egl", 0, 32), BackendError);
  EXPECT_THROW(createBackend("egl", 32, -1), BackendError);
}

TEST(CreateBackend, OsmesaWithoutOsmesaInTheBuildSaysHowToGetIt) {
  if (osmesaCompiledIn()) {
    EXPECT_EQ(createBackend("osmesa", 16, 16)->name(), "osmesa");
    return;
  }
  try {
    createBackend("osmesa", 16, 16);
    FAIL() << "no error";
  } catch (const BackendError& e) {
    EXPECT_NE(std::string(e.what()).find("libosmesa6-dev"), std::string::npos) << e.what();
  }
}

TEST(Backend, SeveralBackendsLiveInOneProcessAndSwitch) {
  auto a = createBackend("egl-surfaceless", 32, 32);
  auto b = createBackend(osmesaCompiledIn() ? "osmesa" : "egl-device", 48, 32);
  auto c = createBackend("egl-surfaceless", 40, 30);
  Renderer ra(*a), rb(*b), rc(*c);
  const SceneData scene = boxScene();
  ra.upload(scene);
  rb.upload(scene);
  rc.upload(scene);
  Image ia, ib, ic;
  for (int round = 0; round < 2; ++round) {
    ra.render(boxSceneFrame(32, 32), ia);
    rb.render(boxSceneFrame(48, 32), ib);
    rc.render(boxSceneFrame(40, 30), ic);
    EXPECT_TRUE(pixelIs(ia, 16, 16, kBoxFaceColor));
    EXPECT_TRUE(pixelIs(ib, 24, 16, kBoxFaceColor));
    EXPECT_TRUE(pixelIs(ic, 20, 15, kBoxFaceColor));
  }
  // Shutting one EGL backend down leaves the other on the same display working.
  a->shutdown();
  rc.render(boxSceneFrame(40, 30), ic);
  EXPECT_TRUE(pixelIs(ic, 20, 15, kBoxFaceColor));
  EXPECT_THROW(a->makeCurrent(), BackendError);
}

}  // namespace
}  // namespace gamecam::render
