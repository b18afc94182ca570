// Supersampling's resolve: a frame drawn at `factor` times the size in each direction, box-filtered
// down (each output pixel the mean of its factor x factor samples), on the CPU after read-back.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/render/ImageFile.h"

namespace tessera::render {

/// rgba: (width * factor) x (height * factor) RGBA floats, rows top to bottom; the result is
/// width x height RGBA floats.
std::vector<float> boxDownsample(const std::vector<float>& rgba, int width, int height, int factor);
/// RGBA floats in [0, 1] to 8 bits, rounded to nearest.
Rgba8Image toRgba8(const std::vector<float>& rgba, int width, int height);

}  // namespace tessera::render
