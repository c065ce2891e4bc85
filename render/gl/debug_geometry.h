// Turns the director view's DebugPrimitives into line segments and lit box
// triangles (private; plain CPU code).
#pragma once

#include <vector>

#include <gamecam/render/overlay.h>

#include "vertex_formats.h"

namespace gamecam::render::detail {

/// Appends two LineVertex per segment: polylines, sphere great circles, wire
/// boxes and frustum glyphs. Returns the number of segments appended.
std::size_t appendDebugSegments(const DebugPrimitives& debug, std::vector<LineVertex>& out);

/// Appends 36 vertices (12 outward-wound triangles) per solid box.
void appendSolidBoxes(const DebugPrimitives& debug, std::vector<ColoredSurfaceVertex>& out);

/// Segments used for each sphere great circle.
constexpr int kSphereCircleSegments = 48;

}  // namespace gamecam::render::detail
