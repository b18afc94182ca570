// Makes the shipped test terrain heightmaps/hills_257.png: a deterministic 16-bit heightfield of
// ridged fBm value noise over a broad massif, with a river valley (no random-number library, so
// every platform writes the same bytes). Usage: tessera-make-heightmap OUT.png [SIZE]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace {

float hash(int x, int y, int seed) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u +
                      static_cast<std::uint32_t>(seed) * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return static_cast<float>((h ^ (h >> 16)) & 0xffffff) / float(0xffffff);
}

float valueNoise(float x, float y, int seed) {
    const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
    const float fx = x - xi, fy = y - yi;
    const float sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
    const float a = hash(xi, yi, seed), b = hash(xi + 1, yi, seed);
    const float c = hash(xi, yi + 1, seed), d = hash(xi + 1, yi + 1, seed);
    return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

float ridgedFbm(float x, float y) {
    float sum = 0, amplitude = 0.5f, frequency = 1, weight = 1;
    for (int octave = 0; octave < 7; ++octave) {
        float n = 1.0f - std::fabs(valueNoise(x * frequency, y * frequency, octave) * 2 - 1);
        n = n * n * weight;
        weight = std::clamp(n * 1.6f, 0.0f, 1.0f);
        sum += n * amplitude;
        frequency *= 2.03f;
        amplitude *= 0.5f;
    }
    return sum;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s OUT.png [SIZE]\n", argv[0]);
        return 2;
    }
    const int size = argc > 2 ? std::stoi(argv[2]) : 257;
    std::vector<float> h(static_cast<std::size_t>(size) * size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float u = float(x) / (size - 1), v = float(y) / (size - 1);
            const float massif = std::exp(-((u - 0.62f) * (u - 0.62f) + (v - 0.38f) * (v - 0.38f)) * 5.0f);
            const float river = std::fabs(v - 0.72f - 0.08f * std::sin(u * 9.0f));
            const float valley = std::clamp(river * 6.0f, 0.0f, 1.0f);
            const float detail = ridgedFbm(u * 5.0f + 3.1f, v * 5.0f + 1.7f);
            h[static_cast<std::size_t>(y) * size + x] = (0.15f + 0.85f * massif) * (0.25f + detail) * valley;
        }
    }
    const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
    std::vector<std::uint16_t> out(h.size());
    for (std::size_t i = 0; i < h.size(); ++i)
        out[i] = static_cast<std::uint16_t>(std::lround((h[i] - *lo) / (*hi - *lo) * 60000.0f));

    auto file = OIIO::ImageOutput::create(argv[1]);
    OIIO::ImageSpec spec(size, size, 1, OIIO::TypeDesc::UINT16);
    if (!file || !file->open(argv[1], spec) || !file->write_image(OIIO::TypeDesc::UINT16, out.data()) ||
        !file->close()) {
        std::fprintf(stderr, "cannot write %s\n", argv[1]);
        return 1;
    }
    std::printf("wrote %s (%dx%d, stored 0..60000)\n", argv[1], size, size);
    return 0;
}
