// The scene renderer on real Mesa contexts: deterministic pixels (twice, across
// backends, across processes), the player glyph, the grid, textures and cut-outs, fog, and
// clear errors for bad scene data.
#include <cstdio>

#include <gtest/gtest.h>

#include <gamecam/render/png_io.h>
#include <gamecam/render/renderer.h>

#include "child_process.h"
#include "test_scenes.h"

namespace gamecam::render {
namespace {

using testing::imageHash;
using testing::pixelAt;
using testing::pixelIs;

Image renderOnce(const std::string& backendName, const SceneData& scene, const Frame& frame, int w,
                 int h) {
  auto backend = createBackend(backendName, w, h);
  Renderer renderer(*backend);
  renderer.upload(scene);
  Image image;
  renderer.render(frame, image);
  return image;
}

std::size_t differingPixels(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    n += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2];
  }
  return n;
}

TEST(Renderer, DrawsTheSameFrameTwiceBitIdentically) {
  const int w = 320, h = 180;
  auto backend = createBackend("auto", w, h);
  Renderer renderer(*backend);
  renderer.upload(testing::richScene());
  Image first, second, other;
  renderer.render(testing::richFrame(w, h), first);
  // Something different in between, so nothing is merely left over.
  renderer.render(testing::boxSceneFrame(w, h), other);
  renderer.render(testing::richFrame(w, h), second);
  writePng(testing::outputPath("rich_frame_320x180.png"), first);
  EXPECT_NE(imageHash(first), imageHash(other));
  EXPECT_EQ(differingPixels(first, second), 0u);
  EXPECT_EQ(first.rgba, second.rgba);
}

TEST(Renderer, EglAndOsmesaFramesAreBitIdentical) {
  if (!osmesaCompiledIn()) GTEST_SKIP() << "built without OSMesa";
  const int w = 640, h = 360;
  const SceneData scene = testing::richScene();
  const Frame frame = testing::richFrame(w, h);
  const Image egl = renderOnce("egl-surfaceless", scene, frame, w, h);
  const Image device = renderOnce("egl-device", scene, frame, w, h);
  const Image osmesa = renderOnce("osmesa", scene, frame, w, h);
  writePng(testing::outputPath("rich_frame_640x360_egl.png"), egl);
  writePng(testing::outputPath("rich_frame_640x360_osmesa.png"), osmesa);
  EXPECT_EQ(differingPixels(egl, osmesa), 0u);
  EXPECT_EQ(egl.rgba, osmesa.rgba);
  EXPECT_EQ(egl.rgba, device.rgba);
}

TEST(Renderer, GivesTheSamePixelsInAnotherProcess) {
  const int w = 320, h = 180;
  const Image here =
      renderOnce("egl-surfaceless", testing::richScene(), testing::richFrame(w, h), w, h);
  char expected[32];
  std::snprintf(expected, sizeof expected, "hash=%016llx",
                static_cast<unsigned long long>(imageHash(here)));
  for (const char* backend : {"egl-surfaceless", "osmesa"}) {
    if (std::string(backend) == "osmesa" && !osmesaCompiledIn()) continue;
    const auto child =
        testing::runChild(GAMECAM_RENDER_PROBE, {backend, "--hash", "320", "180"}, {});
    ASSERT_EQ(child.exitCode, 0) << child.output;
    EXPECT_NE(child.output.find(expected), std::string::npos)
        << backend << " printed:\n"
        << child.output << "expected " << expected;
  }
}

TEST(Renderer, DrawsThePlayerCapsuleWithItsFacingMarker) {
  const int w = 200, h = 200;
  Frame f = testing::boxSceneFrame(w, h);
  // Look down at the player from above: body colour at its centre, the marker
  // (nose and ground arrow) on the +X side it faces, nothing on the -X side.
  f.main.view = lookAt({0.0f, 8.0f, 0.001f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f});
  f.main.projection = perspective(30.0f, 1.0f, 0.1f, 100.0f);
  f.environment.light.sunDirection = {0.0f, -1.0f, 0.0f};
  f.player.visible = true;
  f.player.feetPosition = {0.0f, 0.0f, 0.0f};
  f.player.yawDeg = 0.0f;
  f.player.bodyColor = {0.0f, 0.0f, 1.0f};
  f.player.markerColor = {1.0f, 1.0f, 0.0f};
  SceneData empty;
  Image facingX = renderOnce("auto", empty, f, w, h);
  writePng(testing::outputPath("player_from_above_yaw0.png"), facingX);
  f.player.yawDeg = 90.0f;  // forward (cos 90, 0, sin 90) = +Z: towards the bottom of the image
  Image facingZ = renderOnce("auto", empty, f, w, h);
  writePng(testing::outputPath("player_from_above_yaw90.png"), facingZ);

  auto isBody = [](const std::array<std::uint8_t, 4>& p) { return p[2] > 150 && p[0] < 60; };
  auto isMarker = [](const std::array<std::uint8_t, 4>& p) {
    return p[0] > 150 && p[1] > 150 && p[2] < 80;
  };
  EXPECT_TRUE(isBody(pixelAt(facingX, w / 2, h / 2)));
  // The image's +X is world +X, its down is world +Z (up vector -Z).
  int markerRight = 0, markerLeft = 0, markerDown = 0, markerUp = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (isMarker(pixelAt(facingX, x, y))) (x > w / 2 ? markerRight : markerLeft)++;
      if (isMarker(pixelAt(facingZ, x, y))) (y > h / 2 ? markerDown : markerUp)++;
    }
  }
  EXPECT_GT(markerRight, 50);
  EXPECT_EQ(markerLeft, 0);
  EXPECT_GT(markerDown, 50);
  EXPECT_EQ(markerUp, 0);
}

TEST(Renderer, PaintsGridLinesOnTheGroundThatMoveWithTheWorld) {
  const int w = 200, h = 120;
  Frame f = testing::boxSceneFrame(w, h);
  f.main.view = lookAt({0.3f, 3.0f, 3.0f}, {0.3f, 0.0f, 0.0f});
  f.environment.grid.enabled = true;
  f.environment.grid.minorStrength = 0.5f;
  SceneData empty;
  const Image withGrid = renderOnce("auto", empty, f, w, h);
  f.environment.grid.enabled = false;
  const Image plain = renderOnce("auto", empty, f, w, h);
  f.environment.grid.enabled = true;
  f.main.view = lookAt({0.55f, 3.0f, 3.0f}, {0.55f, 0.0f, 0.0f});  // moved by a quarter line
  const Image moved = renderOnce("auto", empty, f, w, h);
  writePng(testing::outputPath("grid_ground.png"), withGrid);
  // Without the grid the ground is one colour; with it, some pixels are darker
  // lines, and they are elsewhere once the camera moves sideways.
  std::size_t darker = 0;
  for (int y = h / 2; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      EXPECT_TRUE(pixelIs(plain, x, y, testing::kGroundColor)) << x << "," << y;
      darker += pixelAt(withGrid, x, y)[0] + 4 < pixelAt(plain, x, y)[0];
    }
  }
  EXPECT_GT(darker, static_cast<std::size_t>(w));
  EXPECT_GT(differingPixels(withGrid, moved), static_cast<std::size_t>(w));
}

TEST(Renderer, ModulatesMaterialColoursWithTheirTextures) {
  const int w = 120, h = 120;
  SceneData scene = testing::boxScene();
  Image tex;
  tex.width = 8;
  tex.height = 8;
  // Top half white, bottom half black (rows top first); uv v = 0 is the bottom.
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const std::uint8_t v = y < 4 ? 255 : 0;
      tex.rgba.insert(tex.rgba.end(), {v, v, v, 255});
    }
  }
  scene.textures.push_back(tex);
  scene.materials[0].textureIndex = 0;
  Frame f = testing::boxSceneFrame(w, h);
  const Image image = renderOnce("auto", scene, f, w, h);
  writePng(testing::outputPath("textured_box.png"), image);
  // The front face's v runs bottom (0) to top (1): dark at the bottom, lit red on top.
  const auto top = pixelAt(image, w / 2, h / 2 - 12);
  const auto bottom = pixelAt(image, w / 2, h / 2 + 12);
  EXPECT_TRUE(pixelIs(image, w / 2, h / 2 - 12, testing::kBoxFaceColor, 2))
      << int(top[0]) << " " << int(top[1]) << " " << int(top[2]);
  EXPECT_LT(bottom[0], 30) << int(bottom[0]);
}

/// boxScene() behind a 2 x 1.5 m white billboard (a thin box 1 m in front of the box's face)
/// whose 8 x 8 texture is white with alpha `leftAlpha` in its left half, 255 in its right half.
SceneData billboardScene(std::uint8_t leftAlpha) {
  SceneData scene = testing::boxScene();
  Image tex;
  tex.width = tex.height = 8;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      tex.rgba.insert(tex.rgba.end(), {255, 255, 255, x < 4 ? leftAlpha : std::uint8_t(255)});
    }
  }
  scene.textures.push_back(tex);
  Material white;
  white.name = "billboard";
  white.textureIndex = 0;
  scene.materials.push_back(white);
  testing::addBox(scene, {0.0f, 0.75f, 1.5f}, {1.0f, 0.75f, 0.01f}, 1, "billboard");
  return scene;
}

TEST(Renderer, ShowsWhatLiesBehindTheHolesOfACutOutTexture) {
  const int w = 120, h = 120;
  const Frame f = testing::boxSceneFrame(w, h);
  auto backend = createBackend("auto", w, h);
  Image cutout[2];
  for (const bool prepass : {true, false}) {
    Renderer renderer(*backend, RendererSettings{prepass});
    renderer.upload(billboardScene(0));
    renderer.render(f, cutout[prepass]);
  }
  writePng(testing::outputPath("cutout_billboard.png"), cutout[1]);
  const Image& image = cutout[1];
  // Left of the centre the billboard's hole shows the box, right of it its opaque white half.
  const auto left = pixelAt(image, w / 2 - 8, h / 2);
  EXPECT_TRUE(pixelIs(image, w / 2 - 8, h / 2, testing::kBoxFaceColor, 2))
      << int(left[0]) << " " << int(left[1]) << " " << int(left[2]);
  EXPECT_TRUE(pixelIs(image, w / 2 + 8, h / 2, Eigen::Vector3f(1, 1, 1), 2));
  EXPECT_EQ(pixelAt(image, w / 2 + 8, h / 2)[3], 255) << "what is left of a cut-out is opaque";
  EXPECT_EQ(differingPixels(cutout[0], cutout[1]), 0u) << "the depth pre-pass leaves no hole";

  // An alpha channel that is 0 everywhere is unused, not a hole: drawn opaque.
  SceneData unused = billboardScene(0);
  for (std::size_t i = 3; i < unused.textures[0].rgba.size(); i += 4)
    unused.textures[0].rgba[i] = 0;
  const Image opaque = renderOnce("auto", unused, f, w, h);
  EXPECT_TRUE(pixelIs(opaque, w / 2 - 8, h / 2, Eigen::Vector3f(1, 1, 1), 2));
  EXPECT_TRUE(pixelIs(opaque, w / 2 + 8, h / 2, Eigen::Vector3f(1, 1, 1), 2));
}

TEST(Renderer, FadesDistantSurfacesIntoTheFogColour) {
  const int w = 160, h = 90;
  Frame f = testing::boxSceneFrame(w, h);
  f.environment.fog.start = 0.5f;
  f.environment.fog.end = 2.0f;  // the box is 3.5 m away: entirely fogged
  const Image image = renderOnce("auto", testing::boxScene(), f, w, h);
  EXPECT_TRUE(pixelIs(image, w / 2, h / 2, testing::kSkyColor));
}

TEST(Renderer, UploadNamesTheMeshWithAnIndexOutOfRange) {
  auto backend = createBackend("auto", 16, 16);
  Renderer renderer(*backend);
  SceneData scene = testing::boxScene();
  scene.meshes[0].name = "north wall";
  scene.meshes[0].indices[7] = 999;
  try {
    renderer.upload(scene);
    FAIL() << "no error";
  } catch (const SceneDataError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("north wall"), std::string::npos) << msg;
    EXPECT_NE(msg.find("indices[7] = 999"), std::string::npos) << msg;
  }
}

TEST(Renderer, UploadRejectsAMaterialOrTextureThatDoesNotExist) {
  auto backend = createBackend("auto", 16, 16);
  Renderer renderer(*backend);
  SceneData scene = testing::boxScene();
  scene.meshes[0].materialIndex = 3;
  EXPECT_THROW(renderer.upload(scene), SceneDataError);
  scene = testing::boxScene();
  scene.materials[0].textureIndex = 0;
  EXPECT_THROW(renderer.upload(scene), SceneDataError);
  scene.textures.push_back(Image{2, 2, {1, 2, 3}, "broken.png"});
  EXPECT_THROW(renderer.upload(scene), SceneDataError);
}

TEST(Renderer, RejectsAFrameWithNonFiniteMatrices) {
  auto backend = createBackend("auto", 16, 16);
  Renderer renderer(*backend);
  Frame f = testing::boxSceneFrame(16, 16);
  f.main.view(0, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(renderer.draw(f), std::invalid_argument);
}

TEST(Renderer, CountsTheSceneTrianglesItUploaded) {
  auto backend = createBackend("auto", 16, 16);
  Renderer renderer(*backend, RendererSettings{true, false});  // pre-pass, no culling
  const SceneData scene = testing::benchmarkScene(20000);
  renderer.upload(scene);
  EXPECT_EQ(renderer.sceneTriangles(), scene.triangleCount());
  Image image;
  renderer.render(testing::benchmarkFrame(scene, 16, 16), image);
  // Without culling: depth pre-pass and shading pass per batch (the two untextured
  // materials share one, the textured one has its own), capsule and marker,
  // ground, sky.
  EXPECT_EQ(renderer.stats().drawCalls, 2u + 2u + 2u + 1u + 1u);
  EXPECT_GT(renderer.stats().triangles, 2 * scene.triangleCount());
}

TEST(Renderer, SkipsLevelChunksOutsideTheViewWithoutChangingAPixel) {
  const int w = 320, h = 180;
  const SceneData scene = testing::benchmarkScene(60000);
  const Frame frame = testing::benchmarkFrame(scene, w, h);
  auto backend = createBackend("auto", w, h);
  Image culled, all;
  std::size_t culledTriangles = 0, allTriangles = 0;
  {
    Renderer renderer(*backend, RendererSettings{false, true});
    renderer.upload(scene);
    renderer.render(frame, culled);
    culledTriangles = renderer.stats().triangles;
  }
  {
    Renderer renderer(*backend, RendererSettings{false, false});
    renderer.upload(scene);
    renderer.render(frame, all);
    allTriangles = renderer.stats().triangles;
  }
  writePng(testing::outputPath("benchmark_scene_320x180.png"), culled);
  EXPECT_LT(culledTriangles, allTriangles * 6 / 10);
  EXPECT_GT(culledTriangles, allTriangles / 10);
  EXPECT_GT(allTriangles, scene.triangleCount());
  EXPECT_EQ(differingPixels(culled, all), 0u);
}

TEST(Renderer, DrawsTheSamePixelsWithAndWithoutTheDepthPrepass) {
  const int w = 640, h = 360;
  const SceneData rich = testing::richScene(), busy = testing::benchmarkScene(30000);
  const std::pair<const SceneData*, Frame> cases[] = {{&rich, testing::richFrame(w, h)},
                                                      {&busy, testing::benchmarkFrame(busy, w, h)}};
  auto backend = createBackend("auto", w, h);
  for (const auto& [scene, frame] : cases) {
    Image with, without;
    {
      Renderer renderer(*backend, RendererSettings{true});
      renderer.upload(*scene);
      renderer.render(frame, with);
    }
    {
      Renderer renderer(*backend, RendererSettings{false});
      renderer.upload(*scene);
      renderer.render(frame, without);
    }
    EXPECT_EQ(differingPixels(with, without), 0u) << scene->triangleCount() << " triangles";
  }
}

}  // namespace
}  // namespace gamecam::render
