// Accuracy of a rendered frame against the full-resolution truth:
// - screen-space error of every covered pixel: the pixel distance between the projections of the
//   drawn point and the reference point below or above it (the data's mesh or the bilinear
//   surface at the same x, z: terrain::ReferenceHeights), through the drawing camera itself, so
//   off-axis magnification is counted;
// - a reprojection guard: a pixel whose world point does not project back into its own pixel is
//   an artefact (not a surface point of that pixel); artefacts are counted and reported apart;
// - coverage against the reference frame: holes and the silhouette's displacement;
// - PSNR of a shaded frame against the reference.
#pragma once

#include <vector>

#include "engine/render/ImageFile.h"
#include "engine/terrain/DataMesh.h"
#include "engine/terrain/LodPolicy.h"

namespace tessera::render {

/// A world point may land this far outside its own pixel's square (in pixels) and still count as
/// that pixel's: the fragment's interpolated position is the surface point seen through the pixel
/// centre, exact up to float rounding of positions (about 1e-7 of the distance: 1e-4 px here).
inline constexpr double kReprojectionTolerancePx = 0.01;
/// Along the ray, its camera depth must match the depth buffer's to this fraction: 24-bit depth
/// resolves about 2^-23 * depth / near of the depth, 1e-4 at 1000 times the near distance (the
/// benchmark's farthest, with near at 1/1000 of the map), float reversed-Z far better.
inline constexpr double kReprojectionDepthTolerance = 2e-3;

struct ScreenError {
    double maxPx = 0.0, p999Px = 0.0, p99Px = 0.0, meanPx = 0.0;  // over measured pixels
    int coveredPixels = 0;   // world alpha 1
    int measuredPixels = 0;  // covered and projecting back into their own pixel
    int artefactPixels = 0;  // covered but projecting elsewhere: not in the statistics above
    int firstArtefact = -1;  // its pixel index (row-major, top row first); -1: none
    double artefactMaxPx = 0.0;  // the largest error an artefact would have reported
};

/// Per pixel of a frame: the signed screen-space error (positive: the drawn surface above the
/// truth), NaN where nothing is drawn; `artefact` marks pixels failing the reprojection guard.
struct PixelErrors {
    std::vector<float> signedPx;
    std::vector<bool> artefact;
};

/// worldRgba: OffscreenTarget::readWorldPosition() of a frame (width x height, top row first)
/// drawn with kEffectWorldPosition, in the frame's shader world; depth: readDepth() of the same
/// frame, or empty to skip the check along the ray; view: render::lodView() of that
/// frame, whose worldToClip is the drawing camera's when no LOD camera was set.
/// A pixel is an artefact when its world point projects outside its own pixel, lies at another
/// depth along its ray than the depth buffer's, or lies outside the patch that drew it (world
/// alpha 2: the rasterizer extrapolated the attributes of a sliver triangle seen edge-on far
/// away, which on llvmpipe slides the point along the ray, tens of kilometres off its triangle,
/// with a depth to match; Puget Sound's overview has one such pixel in a frame).
PixelErrors pixelErrors(const std::vector<float>& worldRgba, const std::vector<float>& depth, int width, int height,
                        const terrain::LodView& view, const terrain::ReferenceHeights& truth);
/// Max, nearest-rank p99.9 and p99, and mean over the pixels that are covered and not artefacts.
ScreenError summarize(const PixelErrors& errors);
/// summarize(pixelErrors(...)).
ScreenError measureScreenError(const std::vector<float>& worldRgba, const std::vector<float>& depth, int width,
                               int height, const terrain::LodView& view, const terrain::ReferenceHeights& truth);

/// Coverage of a frame against the full-resolution reference of the same camera.
struct CoverageDiff {
    int missing = 0;  // the reference covers the pixel, the frame does not
    int extra = 0;    // the frame covers it, the reference does not
    /// Missing pixels enclosed by the surface: not connected (side by side, through pixels the
    /// frame leaves uncovered) to any pixel both frames leave uncovered. A crack or a missing patch
    /// inside the terrain, not a silhouette; must be zero. A crack open to the sky counts as
    /// silhouette (the shared-edge tests catch those).
    int holes = 0;
    /// The silhouette's displacement: at each differing pixel (not a hole), the shorter of the
    /// runs of differing pixels through it along its row and its column; the largest, in pixels.
    int silhouettePx = 0;
};
CoverageDiff compareCoverage(const std::vector<float>& frameWorld, const std::vector<float>& referenceWorld, int width,
                             int height);

/// 10 log10(255^2 / MSE) over RGB; +infinity for identical images. Sizes must match.
double psnr(const Rgba8Image& image, const Rgba8Image& reference);

}  // namespace tessera::render
