// The HUD font: stb_easy_font's glyph quads as rectangles in font units.
#include <algorithm>

#include <gamecam/render/hud_font.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace gamecam::render {
namespace {

/// stb_easy_font draws byte values 32..126; anything else becomes '?'.
std::vector<char> printable(const std::string& text) {
  std::vector<char> s(text.begin(), text.end());
  for (char& c : s) {
    if (c < 32 || c > 126) c = '?';
  }
  s.push_back('\0');
  return s;
}

}  // namespace

std::vector<FontQuad> fontQuads(const std::string& text) {
  std::vector<char> s = printable(text);
  // ~270 bytes per character according to stb_easy_font.h; 4 vertices x 16 bytes per quad.
  std::vector<float> buffer((s.size() + 1) * 300 / sizeof(float));
  const int quads = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(float)));
  std::vector<FontQuad> out(static_cast<std::size_t>(std::max(quads, 0)));
  for (std::size_t q = 0; q < out.size(); ++q) {
    const float* v = buffer.data() + 16 * q;  // 4 vertices x (x, y, z, rgba8)
    out[q] = {std::min({v[0], v[4], v[8], v[12]}), std::min({v[1], v[5], v[9], v[13]}),
              std::max({v[0], v[4], v[8], v[12]}), std::max({v[1], v[5], v[9], v[13]})};
  }
  return out;
}

int fontTextWidth(const std::string& text) {
  std::vector<char> s = printable(text);
  return stb_easy_font_width(s.data());
}

}  // namespace gamecam::render
