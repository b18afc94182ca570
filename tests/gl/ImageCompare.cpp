// Golden image comparison.
#include "tests/gl/ImageCompare.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace tessera::test {

ImageDifference compareImages(const render::Rgba8Image& a, const render::Rgba8Image& g, int badThreshold) {
    ImageDifference d;
    std::vector<std::pair<int, std::size_t>> perPixel;
    double sum = 0.0;
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int delta = std::abs(int(a.pixels[i * 4 + c]) - int(g.pixels[i * 4 + c]));
            worst = std::max(worst, delta);
            sum += delta;
        }
        d.maxDelta = std::max(d.maxDelta, worst);
        if (worst > badThreshold) ++d.badPixels;
        if (worst > 0) perPixel.emplace_back(worst, i);
    }
    d.meanDelta = pixels ? sum / (3.0 * pixels) : 0.0;
    const std::size_t shown = std::min<std::size_t>(5, perPixel.size());
    std::partial_sort(perPixel.begin(), perPixel.begin() + static_cast<std::ptrdiff_t>(shown), perPixel.end(),
                      [](const auto& x, const auto& y) { return x.first > y.first; });
    for (std::size_t k = 0; k < shown; ++k) {
        const std::size_t i = perPixel[k].second;
        const auto rgb = [&](const render::Rgba8Image& im) {
            return std::to_string(im.pixels[i * 4]) + "," + std::to_string(im.pixels[i * 4 + 1]) + "," +
                   std::to_string(im.pixels[i * 4 + 2]);
        };
        d.worst.push_back(std::to_string(i % a.width) + "," + std::to_string(i / a.width) + ": actual " + rgb(a) +
                          " vs golden " + rgb(g));
    }
    return d;
}

render::Rgba8Image diffImage(const render::Rgba8Image& a, const render::Rgba8Image& g) {
    render::Rgba8Image out{a.width, a.height, std::vector<std::uint8_t>(a.pixels.size(), 255)};
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        if (i % 4 != 3) out.pixels[i] = static_cast<std::uint8_t>(std::min(255, 8 * std::abs(int(a.pixels[i]) - int(g.pixels[i]))));
    return out;
}

}  // namespace tessera::test
