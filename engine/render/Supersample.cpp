// Box-filtered supersampling resolve.
#include "engine/render/Supersample.h"

#include <algorithm>
#include <cmath>

namespace tessera::render {

std::vector<float> boxDownsample(const std::vector<float>& rgba, int width, int height, int factor) {
    std::vector<float> out(std::size_t(width) * height * 4, 0.0f);
    const int wide = width * factor;
    const float weight = 1.0f / float(factor * factor);
    for (int y = 0; y < height * factor; ++y)
        for (int x = 0; x < wide; ++x)
            for (int c = 0; c < 4; ++c)
                out[(std::size_t(y / factor) * width + x / factor) * 4 + c] += rgba[(std::size_t(y) * wide + x) * 4 + c] * weight;
    return out;
}

Rgba8Image toRgba8(const std::vector<float>& rgba, int width, int height) {
    Rgba8Image image{width, height, std::vector<std::uint8_t>(rgba.size())};
    for (std::size_t i = 0; i < rgba.size(); ++i)
        image.pixels[i] = static_cast<std::uint8_t>(std::lround(std::clamp(rgba[i], 0.0f, 1.0f) * 255.0f));
    return image;
}

}  // namespace tessera::render
