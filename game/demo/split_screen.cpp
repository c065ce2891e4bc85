// The split screen: tile layout, tile copies, labels painted on the CPU in the HUD font.
#include "split_screen.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <gamecam/render/hud_font.h>

namespace gamecam::game {

namespace {

/// Font units between a label's backdrop edge and its text.
constexpr int kPadUnits = 2;

render::PixelRect clip(const render::PixelRect& r, int width, int height) {
  const int x0 = std::max(r.x, 0), y0 = std::max(r.y, 0);
  const int x1 = std::min(r.x + r.width, width), y1 = std::min(r.y + r.height, height);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// Sets the pixels of `rect` (clipped) to `rgb`, opaque.
void fillRect(render::Image& image, const render::PixelRect& rect,
              const Eigen::Matrix<std::uint8_t, 3, 1>& rgb) {
  paintRect(image, rect, rgb, 1.0f);
}

}  // namespace

void paintRect(render::Image& image, const render::PixelRect& rect,
               const Eigen::Matrix<std::uint8_t, 3, 1>& color, float alpha) {
  const render::PixelRect r = clip(rect, image.width, image.height);
  const float a = std::clamp(alpha, 0.0f, 1.0f);
  for (int y = r.y; y < r.y + r.height; ++y) {
    std::uint8_t* p = image.rgba.data() + (std::size_t(y) * image.width + r.x) * 4;
    for (int x = 0; x < r.width; ++x, p += 4) {
      for (int c = 0; c < 3; ++c) {
        p[c] = static_cast<std::uint8_t>(a * float(color[c]) + (1.0f - a) * float(p[c]) + 0.5f);
      }
      p[3] = 255;
    }
  }
}

void paintText(render::Image& image, const std::string& text, int x, int y, int scale,
               const Eigen::Matrix<std::uint8_t, 3, 1>& color) {
  for (const render::FontQuad& q : render::fontQuads(text)) {
    // glyph quads lie on integer font units, so at an integer scale they fill whole pixels
    const render::PixelRect r{
        x + static_cast<int>(q.x0) * scale, y + static_cast<int>(q.y0) * scale,
        static_cast<int>(q.x1 - q.x0) * scale, static_cast<int>(q.y1 - q.y0) * scale};
    fillRect(image, r, color);
  }
}

SplitScreenLayout splitScreenLayout(const std::vector<std::string>& labels, int width, int height) {
  const int n = static_cast<int>(labels.size());
  if (n < kMinTiles || n > kMaxTiles) {
    throw std::invalid_argument("split screen: " + std::to_string(n) + " tiles; it shows " +
                                std::to_string(kMinTiles) + " to " + std::to_string(kMaxTiles));
  }
  if (width < 64 || height < 64) {
    throw std::invalid_argument("split screen: " + std::to_string(width) + "x" +
                                std::to_string(height) +
                                " is too small for tiles of at least 32x32; use --size 640x360 "
                                "or larger");
  }
  SplitScreenLayout l;
  l.width = width;
  l.height = height;
  const int tw = width / 2, th = height / 2;
  l.labelScale = std::max(1, th / 90);  // 4 for 360-pixel tiles: letters 28 pixels high
  if (n == 2) {
    const int y = (height - th) / 2;
    l.tiles = {{0, y, tw, th}, {tw, y, tw, th}};
  } else {
    l.tiles = {{0, 0, tw, th}, {tw, 0, tw, th}};
    if (n == 3) l.tiles.push_back({(width - tw) / 2, th, tw, th});
    if (n == 4) {
      l.tiles.push_back({0, th, tw, th});
      l.tiles.push_back({tw, th, tw, th});
    }
  }
  if (n == 2) l.caption = {0, l.tiles[0].y + th, width, height - l.tiles[0].y - th};
  if (n == 3) l.caption = {0, th, (width - tw) / 2, height - th};
  const int s = l.labelScale;
  for (int i = 0; i < n; ++i) {
    const render::PixelRect& t = l.tiles[std::size_t(i)];
    render::PixelRect box;
    box.width =
        std::min(t.width, (render::fontTextWidth(labels[std::size_t(i)]) + 2 * kPadUnits) * s);
    box.height = (render::kFontInkUnits + 2 * kPadUnits) * s;
    const int gap = 3 * s;
    if (n == 2 && t.y >= box.height + gap) {  // centred in the band above the tile
      box.x = t.x + (t.width - box.width) / 2;
      box.y = t.y - gap - box.height;
    } else {  // the tile's top-right corner
      box.x = t.x + t.width - gap - box.width;
      box.y = t.y + gap;
    }
    l.labels.push_back(box);
  }
  return l;
}

SplitScreen::SplitScreen(const std::vector<std::string>& labels,
                         const std::vector<Eigen::Vector3f>& colors, int width, int height)
    : layout_(splitScreenLayout(labels, width, height)), labels_(labels), colors_(colors) {
  if (colors_.size() != labels_.size()) {
    throw std::invalid_argument("split screen: one label colour per label");
  }
  image_.width = width;
  image_.height = height;
  image_.rgba.assign(std::size_t(width) * height * 4, 0);
  for (std::size_t i = 3; i < image_.rgba.size(); i += 4) image_.rgba[i] = 255;
}

void SplitScreen::place(int index, const render::Image& tile) {
  const render::PixelRect& t = layout_.tiles.at(std::size_t(index));
  if (tile.width != t.width || tile.height != t.height ||
      tile.rgba.size() != std::size_t(t.width) * t.height * 4) {
    throw std::invalid_argument("split screen: a tile picture is " + std::to_string(tile.width) +
                                "x" + std::to_string(tile.height) + ", the tiles are " +
                                std::to_string(t.width) + "x" + std::to_string(t.height));
  }
  const std::size_t row = std::size_t(t.width) * 4;
  for (int y = 0; y < t.height; ++y) {
    std::memcpy(image_.rgba.data() + (std::size_t(t.y + y) * image_.width + t.x) * 4,
                tile.rgba.data() + std::size_t(y) * row, row);
  }
  // a dark edge, so touching tiles read as separate pictures
  const int e = std::max(1, layout_.height / 720);
  const Eigen::Matrix<std::uint8_t, 3, 1> edge(16, 16, 16);
  fillRect(image_, {t.x, t.y, t.width, e}, edge);
  fillRect(image_, {t.x, t.y + t.height - e, t.width, e}, edge);
  fillRect(image_, {t.x, t.y, e, t.height}, edge);
  fillRect(image_, {t.x + t.width - e, t.y, e, t.height}, edge);

  // the label: the name in its colour on a dark backdrop
  const render::PixelRect& box = layout_.labels[std::size_t(index)];
  const int s = layout_.labelScale;
  paintRect(image_, box, Eigen::Matrix<std::uint8_t, 3, 1>(0, 0, 0), 0.7f);
  const Eigen::Vector3f& c = colors_[std::size_t(index)];
  Eigen::Matrix<std::uint8_t, 3, 1> rgb;
  for (int k = 0; k < 3; ++k) {
    const float v = std::clamp(c[k], 0.0f, 1.0f);  // linear -> sRGB
    const float srgb = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    rgb[k] = static_cast<std::uint8_t>(srgb * 255.0f + 0.5f);
  }
  paintText(image_, labels_[std::size_t(index)], box.x + kPadUnits * s, box.y + kPadUnits * s, s,
            rgb);
}

void SplitScreen::setCaption(const std::vector<std::string>& lines) {
  const render::PixelRect& area = layout_.caption;
  if (area.empty()) return;
  fillRect(image_, area, Eigen::Matrix<std::uint8_t, 3, 1>(0, 0, 0));
  const int s = std::max(1, layout_.labelScale / 2);
  const int lineHeight = render::kFontLineUnits * s;
  int y = area.y + 3 * s;
  for (const std::string& line : lines) {
    if (y + lineHeight > area.y + area.height) break;
    paintText(image_, line, area.x + 3 * s, y, s, Eigen::Matrix<std::uint8_t, 3, 1>(200, 205, 210));
    y += lineHeight;
  }
}

}  // namespace gamecam::game
