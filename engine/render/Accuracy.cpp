// Screen-space error, coverage and PSNR.
#include "engine/render/Accuracy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/matrix.hpp>

#include "engine/core/Check.h"

namespace tessera::render {
namespace {

// Alpha 1: covered; 2: covered by a fragment the shader saw outside its own patch.
bool covered(const std::vector<float>& world, std::size_t pixel) { return world[pixel * 4 + 3] >= 1.0f; }
bool outsideItsPatch(const std::vector<float>& world, std::size_t pixel) { return world[pixel * 4 + 3] == 2.0f; }

// Nearest rank: the smallest value with at least q of the values at or below it.
double quantile(std::vector<double>& v, double q) {
    const auto rank = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * double(v.size()))) - 1);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
    return v[rank];
}

}  // namespace

PixelErrors pixelErrors(const std::vector<float>& world, const std::vector<float>& depth, int width, int height,
                        const terrain::LodView& view, const terrain::ReferenceHeights& reference) {
    TESSERA_CHECK(world.size() == std::size_t(width) * height * 4 && (depth.empty() || depth.size() * 4 == world.size()),
                  "pixelErrors(): %zu values and %zu depths for %dx%d", world.size(), depth.size(), width, height);
    // Camera depth from window depth: clip z = a Z + b and clip w = c Z for a perspective matrix.
    const glm::dmat4 projection(view.cameraToScreen), rotation(view.worldToCamera);
    const double a = projection[2][2], b = projection[3][2], c = projection[2][3];
    const auto cameraDepth = [&](double window) {
        const double ndc = view.reversedZ ? window : window * 2.0 - 1.0;
        return b / (ndc * c - a);
    };
    const glm::dmat4 modelToWorld(view.modelToWorld), worldToModel = glm::inverse(modelToWorld);
    const glm::dmat4 worldToClip(view.worldToClip);
    // Clip space to pixels, y from the bottom as GL's window coordinates.
    const auto toPixels = [&](const glm::dvec4& clip) {
        const double w = std::max(clip.w, 1e-9);
        return glm::dvec2((clip.x / w * 0.5 + 0.5) * width, (clip.y / w * 0.5 + 0.5) * height);
    };
    PixelErrors out{std::vector<float>(std::size_t(width) * height, std::numeric_limits<float>::quiet_NaN()),
                    std::vector<bool>(std::size_t(width) * height, false)};
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            const std::size_t i = std::size_t(row) * width + col;
            if (!covered(world, i)) continue;
            const glm::dvec4 drawn(world[i * 4], world[i * 4 + 1], world[i * 4 + 2], 1.0);
            const glm::dvec3 local(worldToModel * drawn);
            const double truth = reference.at(local.x, local.z);
            const glm::dvec4 surface = modelToWorld * glm::dvec4(local.x, truth, local.z, 1.0);
            const glm::dvec2 p = toPixels(worldToClip * drawn), q = toPixels(worldToClip * surface);
            const double bottom = double(height - 1 - row), t = kReprojectionTolerancePx;
            out.artefact[i] = outsideItsPatch(world, i) ||
                              !(p.x >= col - t && p.x <= col + 1 + t && p.y >= bottom - t && p.y <= bottom + 1 + t);
            if (!depth.empty()) {
                const double expected = cameraDepth(depth[i]), z = (rotation * drawn).z;
                out.artefact[i] = out.artefact[i] || std::fabs(z - expected) > kReprojectionDepthTolerance * expected;
            }
            const double e = glm::length(p - q);
            out.signedPx[i] = static_cast<float>(local.y >= truth ? e : -e);
        }
    return out;
}

ScreenError measureScreenError(const std::vector<float>& world, const std::vector<float>& depth, int width, int height,
                               const terrain::LodView& view, const terrain::ReferenceHeights& reference) {
    return summarize(pixelErrors(world, depth, width, height, view, reference));
}

ScreenError summarize(const PixelErrors& px) {
    ScreenError e;
    std::vector<double> errors;
    for (std::size_t i = 0; i < px.signedPx.size(); ++i) {
        if (std::isnan(px.signedPx[i])) continue;
        ++e.coveredPixels;
        const double v = std::fabs(px.signedPx[i]);
        if (px.artefact[i]) {
            if (e.firstArtefact < 0) e.firstArtefact = static_cast<int>(i);
            ++e.artefactPixels;
            e.artefactMaxPx = std::max(e.artefactMaxPx, v);
        } else {
            errors.push_back(v);
        }
    }
    e.measuredPixels = static_cast<int>(errors.size());
    if (errors.empty()) return e;
    double sum = 0.0;
    for (double x : errors) sum += x;
    e.meanPx = sum / double(errors.size());
    e.maxPx = *std::max_element(errors.begin(), errors.end());
    e.p99Px = quantile(errors, 0.99);
    e.p999Px = quantile(errors, 0.999);
    return e;
}

CoverageDiff compareCoverage(const std::vector<float>& frame, const std::vector<float>& reference, int width,
                             int height) {
    TESSERA_CHECK(frame.size() == reference.size() && frame.size() == std::size_t(width) * height * 4,
                  "compareCoverage(): %zu and %zu values for %dx%d", frame.size(), reference.size(), width, height);
    const auto at = [&](const std::vector<float>& w, int x, int y) {
        return x >= 0 && y >= 0 && x < width && y < height && covered(w, std::size_t(y) * width + x);
    };
    const auto differs = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < width && y < height && at(frame, x, y) != at(reference, x, y);
    };
    // Flood from the background both frames share through everything the frame leaves uncovered.
    std::vector<bool> open(std::size_t(width) * height, false);
    std::vector<int> stack;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (!at(frame, x, y) && !at(reference, x, y)) {
                open[std::size_t(y) * width + x] = true;
                stack.push_back(y * width + x);
            }
    while (!stack.empty()) {
        const int i = stack.back(), x = i % width, y = i / width;
        stack.pop_back();
        constexpr int kSides[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& s : kSides) {
            const int nx = x + s[0], ny = y + s[1];
            if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
            const std::size_t n = std::size_t(ny) * width + nx;
            if (open[n] || at(frame, nx, ny)) continue;
            open[n] = true;
            stack.push_back(ny * width + nx);
        }
    }
    const auto hole = [&](int x, int y) { return !at(frame, x, y) && !open[std::size_t(y) * width + x]; };
    const auto run = [&](int x, int y, int dx, int dy) {
        int n = 1;
        for (int k = 1; differs(x + k * dx, y + k * dy); ++k) ++n;
        for (int k = 1; differs(x - k * dx, y - k * dy); ++k) ++n;
        return n;
    };
    CoverageDiff d;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (!differs(x, y)) continue;
            (at(frame, x, y) ? d.extra : d.missing) += 1;
            if (hole(x, y)) {
                ++d.holes;
                continue;
            }
            d.silhouettePx = std::max(d.silhouettePx, std::min(run(x, y, 1, 0), run(x, y, 0, 1)));
        }
    return d;
}

double psnr(const Rgba8Image& image, const Rgba8Image& reference) {
    TESSERA_CHECK(image.width == reference.width && image.height == reference.height, "psnr(): %dx%d vs %dx%d",
                  image.width, image.height, reference.width, reference.height);
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        if (i % 4 == 3) continue;
        const double d = double(image.pixels[i]) - double(reference.pixels[i]);
        sum += d * d;
        ++n;
    }
    if (sum == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (sum / static_cast<double>(n)));
}

}  // namespace tessera::render
