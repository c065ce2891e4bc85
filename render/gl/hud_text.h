// HUD geometry: stb_easy_font text and rectangles as screen-space triangles
// (private; plain CPU code).
#pragma once

#include <string>
#include <vector>

#include <gamecam/render/hud_font.h>
#include <gamecam/render/overlay.h>

#include "vertex_formats.h"

namespace gamecam::render::detail {

// Screen-space geometry is blended in display (sRGB) space, so a 60 % black backdrop darkens
// the way it looks: its colours are encoded on the CPU (displayColor()) as they are appended.

/// Appends two triangles covering `rect` (colour linear RGBA).
void appendRect(const PixelRect& rect, const Eigen::Vector4f& color,
                std::vector<ScreenVertex>& out);

/// Appends `text` with its top-left corner at pixel (x, y), `scale` pixels per
/// font unit. Returns the number of glyph quads.
std::size_t appendText(const std::string& text, int x, int y, int scale,
                       const Eigen::Vector4f& color, std::vector<ScreenVertex>& out);

/// Appends the backdrop and lines of `hud` laid out by layoutHud(). Returns quads.
std::size_t appendHud(const Hud& hud, int width, int height, std::vector<ScreenVertex>& out);

}  // namespace gamecam::render::detail
