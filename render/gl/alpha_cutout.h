// isAlphaCutout: whether a level texture is a cut-out - its alpha marks holes (tree and fence
// billboards), drawn with an alpha test at kAlphaCutoff instead of as an opaque picture (private).
#pragma once

#include <gamecam/render/scene_data.h>

namespace gamecam::render::detail {

/// The alpha below which a cut-out's texel is a hole (the fragment is discarded): 0.5, i.e.
/// 8-bit alpha below 128.
constexpr float kAlphaCutoff = 0.5f;

/// True when `image` has texels on both sides of kAlphaCutoff: some holes, some surface. A
/// texture whose alpha is everywhere below it is not a cut-out but an unused alpha channel (left
/// at 0 by some exporters), and stays opaque like one whose alpha is everywhere above it.
bool isAlphaCutout(const Image& image);

}  // namespace gamecam::render::detail
