// Image comparison for golden tests: max and mean channel difference, count of bad pixels, the
// worst pixels listed, and a diff image to look at.
#pragma once

#include <string>
#include <vector>

#include "engine/render/ImageFile.h"

namespace tessera::test {

struct ImageDifference {
    int maxDelta = 0;         // largest channel difference, 0..255
    double meanDelta = 0.0;   // mean channel difference over RGB
    int badPixels = 0;        // pixels with any channel differing by more than the threshold
    std::vector<std::string> worst;  // "x,y: actual r,g,b vs golden r,g,b" for the worst few
};

/// Sizes must match (checked by the caller).
ImageDifference compareImages(const render::Rgba8Image& actual, const render::Rgba8Image& golden, int badThreshold);
/// |actual - golden| per channel, scaled by 8 so small differences show.
render::Rgba8Image diffImage(const render::Rgba8Image& actual, const render::Rgba8Image& golden);

}  // namespace tessera::test
