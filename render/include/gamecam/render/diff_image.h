// The diff image of a golden comparison: differences highlighted over a dimmed greyscale
// copy of the expected image, so a reader sees both what changed and where it is.
#pragma once

#include <gamecam/render/image_compare.h>
#include <gamecam/render/scene_data.h>

namespace gamecam::render {

/// Builds the diff image (the size of both inputs). Per pixel, with d the largest channel
/// delta and t = tolerance.channelThreshold:
///  * d == 0: the expected pixel in greyscale, dimmed to 40..130 of 255;
///  * 0 < d <= t (tolerated noise): the same grey with a blue cast, so a reviewer sees where
///    it is without it hiding the real differences;
///  * d > t (a real difference): magenta just above the threshold, shading to pure red at
///    d = 255 (square-root ramp, so small failing deltas are still clearly visible).
/// The worst window of the block-local limit (from compareImages()) is outlined in yellow
/// when it holds any differing pixel.
/// Throws std::invalid_argument when the sizes differ (there is nothing to overlay).
Image makeDiffImage(const Image& actual, const Image& expected,
                    const CompareTolerance& tolerance = {});

}  // namespace gamecam::render
