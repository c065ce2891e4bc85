// The HUD's bitmap font (stb_easy_font): glyph rectangles of printable ASCII text,
// in font units (integers, y down), for drawing text on the GPU or into an Image.
#pragma once

#include <string>
#include <vector>

namespace gamecam::render {

/// Font units from the top of a line to the top of the next.
constexpr int kFontLineUnits = 12;
/// Font units from a line's top to the bottom of its descenders.
constexpr int kFontInkUnits = 9;

/// One axis-aligned glyph rectangle, font units from the text's top-left corner.
struct FontQuad {
  float x0 = 0, y0 = 0;  ///< top-left corner
  float x1 = 0, y1 = 0;  ///< bottom-right corner
};

/// The rectangles that draw `text` (bytes outside 32..126 drawn as '?').
std::vector<FontQuad> fontQuads(const std::string& text);

/// The width of `text` in font units.
int fontTextWidth(const std::string& text);

}  // namespace gamecam::render
