// HUD text through stb_easy_font (glyphs made of quads on integer font units, so
// at an integer scale every edge falls on a pixel edge) and its layout.
#include "hud_text.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gamecam/render/hud_font.h>

#include "srgb.h"

namespace gamecam::render {

namespace detail {

void appendRect(const PixelRect& r, const Eigen::Vector4f& linear, std::vector<ScreenVertex>& out) {
  if (r.empty()) return;
  const Eigen::Vector4f color = displayColor(linear);
  const float x0 = static_cast<float>(r.x), y0 = static_cast<float>(r.y);
  const float x1 = static_cast<float>(r.x + r.width), y1 = static_cast<float>(r.y + r.height);
  const float c[4] = {color[0], color[1], color[2], color[3]};
  const float xy[6][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
  for (const auto& p : xy) out.push_back({{p[0], p[1]}, {c[0], c[1], c[2], c[3]}});
}

std::size_t appendText(const std::string& text, int x, int y, int scale,
                       const Eigen::Vector4f& linear, std::vector<ScreenVertex>& out) {
  const Eigen::Vector4f color = displayColor(linear);
  const std::vector<FontQuad> quads = fontQuads(text);
  const float fs = static_cast<float>(scale);
  for (const FontQuad& q : quads) {
    // stb_easy_font's corner order: top-left, top-right, bottom-right, bottom-left.
    const float px[4][2] = {{q.x0, q.y0}, {q.x1, q.y0}, {q.x1, q.y1}, {q.x0, q.y1}};
    for (int k : {0, 1, 2, 0, 2, 3}) {
      out.push_back({{static_cast<float>(x) + fs * px[k][0], static_cast<float>(y) + fs * px[k][1]},
                     {color[0], color[1], color[2], color[3]}});
    }
  }
  return quads.size();
}

std::size_t appendHud(const Hud& hud, int width, int height, std::vector<ScreenVertex>& out) {
  const HudLayout layout = layoutHud(hud, width, height);
  if (layout.backdrop.empty()) return 0;
  appendRect(layout.backdrop, hud.backdropColor, out);
  std::size_t quads = 0;
  for (std::size_t i = 0; i < hud.lines.size(); ++i) {
    quads += appendText(hud.lines[i].text, layout.lines[i].x, layout.lines[i].y, layout.scale,
                        hud.lines[i].color, out);
  }
  return quads;
}

}  // namespace detail

HudLayout layoutHud(const Hud& hud, int width, int height) {
  HudLayout layout;
  layout.scale = hud.scale > 0 ? hud.scale : std::max(1, (height + 120) / 240);
  const int s = layout.scale;
  if (hud.lines.empty()) return layout;
  const int margin = hud.margin >= 0 ? hud.margin : 3 * s;
  const int padding = hud.padding >= 0 ? hud.padding : 2 * s;
  int textWidth = 0;
  std::vector<int> widths;
  for (const HudLine& line : hud.lines) {
    widths.push_back(fontTextWidth(line.text) * s);
    textWidth = std::max(textWidth, widths.back());
  }
  const int n = static_cast<int>(hud.lines.size());
  PixelRect& b = layout.backdrop;
  b.width = textWidth + 2 * padding;
  b.height = ((n - 1) * kFontLineUnits + kFontInkUnits) * s + 2 * padding;
  const bool right = hud.corner == Corner::TopRight || hud.corner == Corner::BottomRight;
  const bool bottom = hud.corner == Corner::BottomLeft || hud.corner == Corner::BottomRight;
  b.x = right ? width - margin - b.width : margin;
  b.y = bottom ? height - margin - b.height : margin;
  for (int i = 0; i < n; ++i) {
    layout.lines.push_back({b.x + padding, b.y + padding + i * kFontLineUnits * s,
                            widths[static_cast<std::size_t>(i)], kFontInkUnits * s});
  }
  return layout;
}

}  // namespace gamecam::render
