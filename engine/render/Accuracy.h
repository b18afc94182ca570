// Accuracy of a rendered frame: the screen-space geometric error of every covered pixel (vertical
// distance to the true bilinear heightfield, projected to pixels at the point's distance), and the
// PSNR of a shaded frame against a reference.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>

#include "engine/terrain/LodPolicy.h"
#include "engine/render/ImageFile.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::render {

struct ScreenError {
    double maxPx = 0.0;
    double p99Px = 0.0;
    double meanPx = 0.0;
    int coveredPixels = 0;
};

/// worldRgba: OffscreenTarget::readWorldPosition() of a frame drawn with kEffectWorldPosition, in
/// the frame's shader world (view: TerrainRenderer::lodView() of that frame).
/// focalPx = viewport height / (2 tan(fovY / 2)).
ScreenError measureScreenError(const std::vector<float>& worldRgba, const terrain::LodView& view,
                               const terrain::Heightmap& map, double focalPx);

/// The same per pixel and signed (surface above the truth positive), NaN where nothing is drawn.
std::vector<float> signedScreenError(const std::vector<float>& worldRgba, const terrain::LodView& view,
                                     const terrain::Heightmap& map, double focalPx);

/// 10 log10(255^2 / MSE) over RGB; +infinity for identical images. Sizes must match.
double psnr(const Rgba8Image& image, const Rgba8Image& reference);

}  // namespace tessera::render
