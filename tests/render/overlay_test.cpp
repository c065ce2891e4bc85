// The overlay on real Mesa contexts: HUD text lands where layoutHud() says at
// 640x360 and 1280x720 on a darkening backdrop; the director's view shows its own
// camera inside a border, and debug primitives appear only there.
#include <gtest/gtest.h>

#include <gamecam/render/overlay.h>
#include <gamecam/render/png_io.h>
#include <gamecam/render/renderer.h>

#include "test_scenes.h"

namespace gamecam::render {
namespace {

using testing::pixelAt;
using testing::pixelIs;

/// A renderer with the box scene uploaded.
struct BoxRig {
  std::unique_ptr<Backend> backend;
  std::unique_ptr<Renderer> renderer;
  BoxRig(int w, int h) : backend(createBackend("auto", w, h)) {
    renderer = std::make_unique<Renderer>(*backend);
    renderer->upload(testing::boxScene());
  }
  Image render(const Frame& f) {
    Image image;
    renderer->render(f, image);
    return image;
  }
};

bool isExactly(const std::array<std::uint8_t, 4>& p, int r, int g, int b) {
  return p[0] == r && p[1] == g && p[2] == b;
}

/// The bounding box of pixels exactly (r, g, b); empty when there are none.
PixelRect boundsOf(const Image& image, int r, int g, int b, std::size_t* count = nullptr) {
  int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!isExactly(pixelAt(image, x, y), r, g, b)) continue;
      ++n;
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
  }
  if (count) *count = n;
  return n ? PixelRect{x0, y0, x1 - x0 + 1, y1 - y0 + 1} : PixelRect{};
}

bool inside(const PixelRect& inner, const PixelRect& outer) {
  return inner.x >= outer.x && inner.y >= outer.y &&
         inner.x + inner.width <= outer.x + outer.width &&
         inner.y + inner.height <= outer.y + outer.height;
}

TEST(HudLayout, ScalesTheFontWithTheFramebufferHeight) {
  Hud hud;
  hud.lines = {{"abc", {1, 1, 1, 1}}};
  EXPECT_EQ(layoutHud(hud, 640, 360).scale, 2);
  EXPECT_EQ(layoutHud(hud, 1280, 720).scale, 3);
  EXPECT_EQ(layoutHud(hud, 1920, 1080).scale, 5);
  EXPECT_EQ(layoutHud(hud, 160, 90).scale, 1);
  hud.scale = 3;
  EXPECT_EQ(layoutHud(hud, 1920, 1080).scale, 3);
}

TEST(HudLayout, PlacesTheBackdropInTheChosenCorner) {
  Hud hud;
  hud.lines = {{"TIME 1.00", {1, 1, 1, 1}}, {"MODE", {1, 1, 1, 1}}};
  hud.margin = 10;
  hud.padding = 4;
  hud.scale = 2;
  HudLayout tl = layoutHud(hud, 640, 360);
  EXPECT_EQ(tl.backdrop.x, 10);
  EXPECT_EQ(tl.backdrop.y, 10);
  ASSERT_EQ(tl.lines.size(), 2u);
  EXPECT_EQ(tl.lines[0].x, 14);
  EXPECT_EQ(tl.lines[0].y, 14);
  EXPECT_EQ(tl.lines[1].y, 14 + 24);  // 12 font units per line
  EXPECT_EQ(tl.backdrop.height, 2 * 4 + (12 + 9) * 2);
  EXPECT_GT(tl.lines[0].width, tl.lines[1].width);
  EXPECT_EQ(tl.backdrop.width, tl.lines[0].width + 8);
  hud.corner = Corner::BottomRight;
  HudLayout br = layoutHud(hud, 640, 360);
  EXPECT_EQ(br.backdrop.x + br.backdrop.width, 630);
  EXPECT_EQ(br.backdrop.y + br.backdrop.height, 350);
  hud.lines.clear();
  EXPECT_TRUE(layoutHud(hud, 640, 360).backdrop.empty());
}

class HudAtSize : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(HudAtSize, PutsEachLinesTextPixelsInsideItsBoxOnADarkBackdrop) {
  const auto [w, h] = GetParam();
  BoxRig rig(w, h);
  Frame f = testing::boxSceneFrame(w, h);
  const Image plain = rig.render(f);
  f.hud.lines = {{"TIME 12.50 s  MODE THIRD", {0.0f, 1.0f, 0.0f, 1.0f}},
                 {"OCCLUDED", {1.0f, 0.0f, 0.0f, 1.0f}}};
  const Image image = rig.render(f);
  writePng(testing::outputPath("hud_" + std::to_string(w) + "x" + std::to_string(h) + ".png"),
           image);
  const HudLayout layout = layoutHud(f.hud, w, h);

  std::size_t green = 0, red = 0;
  const PixelRect greenBox = boundsOf(image, 0, 255, 0, &green);
  const PixelRect redBox = boundsOf(image, 255, 0, 0, &red);
  // Text pixels of each colour exist, only inside their line's box, and reach
  // its top-left corner (the first glyph's stem) - the text is where asked.
  EXPECT_GT(green, 100u);
  EXPECT_GT(red, 30u);
  EXPECT_TRUE(inside(greenBox, layout.lines[0]));
  EXPECT_TRUE(inside(redBox, layout.lines[1]));
  EXPECT_EQ(greenBox.x, layout.lines[0].x);
  EXPECT_EQ(greenBox.y, layout.lines[0].y);
  EXPECT_EQ(redBox.x, layout.lines[1].x);
  // Glyphs are whole pixels: a T's top bar is `scale` rows of pure colour.
  EXPECT_TRUE(isExactly(pixelAt(image, greenBox.x + 1, greenBox.y + layout.scale - 1), 0, 255, 0));
  // The backdrop darkens the scene to 40 % of its displayed brightness; outside
  // the backdrop nothing changed.
  const PixelRect& b = layout.backdrop;
  const int bx = b.x + 1, by = b.y + b.height - 2;  // a corner free of text
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pixelAt(image, bx, by)[c], 0.4 * pixelAt(plain, bx, by)[c], 1.01) << c;
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (b.contains(x, y)) continue;
      ASSERT_EQ(pixelAt(image, x, y), pixelAt(plain, x, y)) << x << "," << y;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, HudAtSize,
                         ::testing::Values(std::make_pair(640, 360), std::make_pair(1280, 720)),
                         [](const auto& info) {
                           return std::to_string(info.param.first) + "x" +
                                  std::to_string(info.param.second);
                         });

/// The box scene with a director looking at the box from +X (its side face is lit
/// by ambient only, unlike the front face the main view sees).
Frame directorFrame(int w, int h) {
  Frame f = testing::boxSceneFrame(w, h);
  DirectorView& d = f.director;
  d.enabled = true;
  d.borderWidth = 3;
  d.borderColor = {1.0f, 1.0f, 0.0f, 1.0f};
  const PixelRect r = directorViewport(d, w, h);
  d.view.view = lookAt({4.0f, 0.5f, 0.0f}, {0.0f, 0.5f, 0.0f});
  d.view.projection =
      perspective(50.0f, static_cast<float>(r.width) / static_cast<float>(r.height), 0.1f, 100.0f);
  return f;
}

TEST(DirectorView, DrawsItsOwnCameraInsideABorderedCornerRectangle) {
  const int w = 640, h = 360;
  BoxRig rig(w, h);
  Frame f = directorFrame(w, h);
  const Image image = rig.render(f);
  writePng(testing::outputPath("director_view.png"), image);
  const PixelRect r = directorViewport(f.director, w, h);
  EXPECT_EQ(r.width, w / 3);
  EXPECT_EQ(r.height, h / 3);
  EXPECT_EQ(r.x + r.width + 3 + std::max(4, h / 60), w);  // bottom-right, margin outside
  // The border: 3 pixels of pure border colour on every side.
  for (int k = 1; k <= 3; ++k) {
    EXPECT_TRUE(isExactly(pixelAt(image, r.x - k, r.y + r.height / 2), 255, 255, 0)) << k;
    EXPECT_TRUE(isExactly(pixelAt(image, r.x + r.width + k - 1, r.y + 5), 255, 255, 0)) << k;
    EXPECT_TRUE(isExactly(pixelAt(image, r.x + r.width / 2, r.y - k), 255, 255, 0)) << k;
    EXPECT_TRUE(isExactly(pixelAt(image, r.x + 7, r.y + r.height + k - 1), 255, 255, 0)) << k;
  }
  EXPECT_FALSE(isExactly(pixelAt(image, r.x - 4, r.y + r.height / 2), 255, 255, 0));
  // Inside: the box's side face (ambient only) at the picture's centre, sky above.
  const Eigen::Vector3f side = 0.25f * Eigen::Vector3f(0.6f, 0.1f, 0.1f);
  EXPECT_TRUE(pixelIs(image, r.x + r.width / 2, r.y + r.height / 2, side));
  EXPECT_TRUE(pixelIs(image, r.x + r.width / 2, r.y + 3, testing::kSkyColor));
  // The main view is unchanged around it: its front face at the framebuffer centre.
  EXPECT_TRUE(pixelIs(image, w / 2, h / 2, testing::kBoxFaceColor));
}

TEST(DirectorView, DrawsDebugPrimitivesOnlyInsideItsPicture) {
  const int w = 640, h = 360;
  BoxRig rig(w, h);
  Frame f = directorFrame(w, h);
  DebugPrimitives& dbg = f.director.debug;
  DebugPolyline line;
  line.points = {{0.0f, 1.6f, -20.0f}, {0.0f, 1.6f, 20.0f}};  // in both views' sight
  line.color = {1.0f, 0.0f, 1.0f, 1.0f};
  dbg.lines.push_back(line);
  dbg.spheres.push_back({{0.0f, 0.5f, 0.0f}, 1.2f, {1.0f, 0.0f, 1.0f, 1.0f}});
  dbg.boxes.push_back({{0.0f, 1.3f, 1.5f}, {0.1f, 0.1f, 0.1f}, {1.0f, 0.0f, 1.0f, 1.0f}, true});
  DebugFrustum frustum;
  frustum.view = f.main.view;
  frustum.color = {1.0f, 0.0f, 1.0f, 1.0f};
  dbg.frustums.push_back(frustum);
  const Image image = rig.render(f);
  writePng(testing::outputPath("director_debug.png"), image);
  const PixelRect r = directorViewport(f.director, w, h);
  std::size_t magenta = 0;
  const PixelRect where = boundsOf(image, 255, 0, 255, &magenta);
  EXPECT_GT(magenta, 200u);
  EXPECT_TRUE(inside(where, r)) << where.x << "," << where.y << " " << where.width << "x"
                                << where.height;
  EXPECT_EQ(rig.renderer->stats().debugSegments, 1u + 3u * 48u /*sphere*/ + 10u /*frustum*/);
  // Without the director, the same frame has no debug pixels at all.
  f.director.enabled = false;
  std::size_t none = 0;
  boundsOf(rig.render(f), 255, 0, 255, &none);
  EXPECT_EQ(none, 0u);
}

TEST(DirectorView, FadesTheDebugLinePartsHiddenBehindGeometry) {
  const int w = 640, h = 360;
  BoxRig rig(w, h);
  Frame f = directorFrame(w, h);
  DebugPolyline line;  // behind the box as the director sees it (from +X)
  line.points = {{-1.0f, 0.5f, -3.0f}, {-1.0f, 0.5f, 3.0f}};
  line.color = {0.0f, 1.0f, 1.0f, 1.0f};
  f.director.debug.lines.push_back(line);
  f.director.debug.lineWidth = 3.0f;
  const Image image = rig.render(f);
  const PixelRect r = directorViewport(f.director, w, h);
  const int cy = r.y + r.height / 2;
  // Behind the box: box colour blended with 35 % line colour; beside it: pure line.
  const auto hidden = pixelAt(image, r.x + r.width / 2, cy);
  EXPECT_GT(hidden[1], 60);
  EXPECT_LT(hidden[1], 230);
  bool pureSomewhere = false;
  for (int x = r.x; x < r.x + r.width / 4; ++x) {
    for (int y = cy - 3; y <= cy + 3; ++y)
      pureSomewhere |= isExactly(pixelAt(image, x, y), 0, 255, 255);
  }
  EXPECT_TRUE(pureSomewhere);
  f.director.debug.hiddenAlpha = 0.0f;
  const Image noHidden = rig.render(f);
  EXPECT_TRUE(pixelIs(noHidden, r.x + r.width / 2, cy, 0.25f * Eigen::Vector3f(0.6f, 0.1f, 0.1f)));
}

/// Whether `rect` of `a` and `b` holds the same pixels.
bool samePixels(const Image& a, const Image& b, const PixelRect& rect) {
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      if (pixelAt(a, x, y) != pixelAt(b, x, y)) return false;
    }
  }
  return true;
}

TEST(DirectorView, ShowsThePictureDrawnLastWhenNotToRedraw) {
  const int w = 640, h = 360;
  BoxRig rig(w, h);
  const Frame first = directorFrame(w, h);
  const Image drawn = rig.render(first);
  EXPECT_TRUE(rig.renderer->stats().directorDrawn);
  const std::size_t trianglesDrawn = rig.renderer->stats().triangles;
  const PixelRect r = directorViewport(first.director, w, h);

  // The next frame's director looks from above the front; kept, the picture is the first's,
  // pixel for pixel, while the main view and the border are drawn anew.
  Frame next = directorFrame(w, h);
  next.director.view.view = lookAt({3.0f, 3.0f, 3.0f}, {0.0f, 0.5f, 0.0f});
  next.main.view = lookAt({0.0f, 0.5f, 4.5f}, {0.0f, 0.5f, 0.0f});
  next.director.redraw = false;
  const Image kept = rig.render(next);
  EXPECT_FALSE(rig.renderer->stats().directorDrawn);
  EXPECT_LT(rig.renderer->stats().triangles, trianglesDrawn);
  EXPECT_TRUE(samePixels(kept, drawn, r));
  EXPECT_FALSE(samePixels(kept, drawn, {0, 0, w, r.y - 4}));  // the main view moved
  EXPECT_TRUE(isExactly(pixelAt(kept, r.x - 2, r.y + r.height / 2), 255, 255, 0));

  // Redrawn, the frame is what a renderer that kept nothing draws for it; kept again, that.
  next.director.redraw = true;
  const Image redrawn = rig.render(next);
  EXPECT_TRUE(rig.renderer->stats().directorDrawn);
  EXPECT_FALSE(samePixels(redrawn, drawn, r));
  BoxRig fresh(w, h);
  EXPECT_TRUE(samePixels(redrawn, fresh.render(next), {0, 0, w, h}));
  next.director.redraw = false;
  EXPECT_TRUE(samePixels(rig.render(next), redrawn, {0, 0, w, h})) << "keeps the last one drawn";
}

TEST(DirectorView, DrawsThePictureWhenNoneOfItsSizeIsKept) {
  const int w = 640, h = 360;
  BoxRig rig(w, h);
  Frame f = directorFrame(w, h);
  f.director.redraw = false;  // nothing kept yet: drawn
  const Image first = rig.render(f);
  EXPECT_TRUE(rig.renderer->stats().directorDrawn);
  BoxRig fresh(w, h);
  Frame drawn = f;
  drawn.director.redraw = true;
  EXPECT_TRUE(samePixels(first, fresh.render(drawn), {0, 0, w, h}));
  f.director.view.viewport = {10, 10, 160, 90};  // another size: drawn again
  rig.render(f);
  EXPECT_TRUE(rig.renderer->stats().directorDrawn);
  rig.render(f);
  EXPECT_FALSE(rig.renderer->stats().directorDrawn);
}

TEST(Overlay, RichFrameAt1280x720) {
  // Everything at once at 720p, saved for a look; the HUD text is white and the
  // OCCLUDED flag red as the game asks.
  const int w = 1280, h = 720;
  auto backend = createBackend("auto", w, h);
  Renderer renderer(*backend);
  renderer.upload(testing::richScene());
  const Frame f = testing::richFrame(w, h);
  Image image;
  renderer.render(f, image);
  writePng(testing::outputPath("rich_frame_1280x720.png"), image);
  const HudLayout layout = layoutHud(f.hud, w, h);
  EXPECT_EQ(layout.scale, 3);
  std::size_t white = 0, flag = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto p = pixelAt(image, x, y);
      ASSERT_EQ(p[3], 255) << "every pixel stays opaque, " << x << "," << y;
      if (!layout.backdrop.contains(x, y)) continue;
      white += isExactly(p, 255, 255, 255);
      flag += layout.lines[3].contains(x, y) &&
              isExactly(p, 255, testing::srgbByte(0.1f), testing::srgbByte(0.05f));
    }
  }
  EXPECT_GT(white, 3000u);
  EXPECT_GT(flag, 300u);
}

}  // namespace
}  // namespace gamecam::render
