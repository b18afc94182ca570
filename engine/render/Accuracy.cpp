// Screen-space error and PSNR.
#include "engine/render/Accuracy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "engine/core/Check.h"

namespace tessera::render {

std::vector<float> signedScreenError(const std::vector<float>& world, const terrain::LodView& view,
                                     const terrain::Heightmap& map, double focalPx) {
    const glm::dmat4 worldToModel = glm::inverse(glm::dmat4(view.modelToWorld));
    const glm::dvec3 eye = view.drawEye;
    std::vector<float> out(world.size() / 4, std::numeric_limits<float>::quiet_NaN());
    for (std::size_t i = 0; i + 3 < world.size(); i += 4) {
        if (world[i + 3] != 1.0f) continue;
        const glm::dvec3 p(world[i], world[i + 1], world[i + 2]);
        const glm::dvec3 local = glm::dvec3(worldToModel * glm::dvec4(p, 1.0));
        const double truth = map.sample(static_cast<float>(local.x / map.texelSize()),
                                        static_cast<float>(local.z / map.texelSize()));
        const double distance = std::max(glm::length(p - eye), 1e-6);
        out[i / 4] = static_cast<float>((local.y - truth) * focalPx / distance);
    }
    return out;
}

ScreenError measureScreenError(const std::vector<float>& world, const terrain::LodView& view,
                               const terrain::Heightmap& map, double focalPx) {
    std::vector<double> errors;
    for (float e : signedScreenError(world, view, map, focalPx))
        if (!std::isnan(e)) errors.push_back(std::fabs(e));
    ScreenError e;
    e.coveredPixels = static_cast<int>(errors.size());
    if (errors.empty()) return e;
    double sum = 0.0;
    for (double x : errors) sum += x;
    e.meanPx = sum / static_cast<double>(errors.size());
    const std::size_t p99 = std::min(errors.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * errors.size())) - 1);
    std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(p99), errors.end());
    e.p99Px = errors[p99];
    e.maxPx = *std::max_element(errors.begin(), errors.end());
    return e;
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
