// The accuracy measure behind the benchmark's headline: screen-space error of hand-placed surface
// points against the bilinear heightfield, its statistics, and PSNR.
#include <cmath>
#include <limits>
#include <vector>

#include <glm/ext/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/render/Accuracy.h"

using namespace tessera;

namespace {

// A 3x3 map on 10 m texels rising 2 m per texel eastwards: bilinear height at world x is x / 5.
terrain::Heightmap ramp() {
    return terrain::Heightmap::fromSamples(3, 3, {0, 2, 4, 0, 2, 4, 0, 2, 4}, {1.0, 0.0, 10.0, 16}, "ramp").value();
}

// World-position pixels: (x, y, z, 1) covered, anything with alpha 0 not.
std::vector<float> pixels(const std::vector<glm::vec4>& points) {
    std::vector<float> out;
    for (const glm::vec4& p : points) out.insert(out.end(), {p.x, p.y, p.z, p.w});
    return out;
}

terrain::LodView viewFrom(const glm::vec3& eye, const glm::mat4& modelToWorld = glm::mat4(1.0f)) {
    terrain::LodView v;
    v.modelToWorld = modelToWorld;
    v.drawEye = eye;
    return v;
}

}  // namespace

TEST(AccuracyTest, SignedErrorIsHeightAboveTheBilinearSurfaceTimesFocalOverDistance) {
    const glm::vec3 eye(0.0f, 100.0f, 0.0f);
    // (5, 1, 5): truth 1, so 0 px. (15, 5, 10): truth 3, 2 m above. (20, 0, 20): truth 4, 4 m below.
    const auto world = pixels({{5, 1, 5, 1}, {15, 5, 10, 1}, {20, 0, 20, 1}, {7, 7, 7, 0}});
    const auto e = render::signedScreenError(world, viewFrom(eye), ramp(), 500.0);
    ASSERT_EQ(e.size(), 4u);
    EXPECT_NEAR(e[0], 0.0, 1e-6);
    EXPECT_NEAR(e[1], 2.0 * 500.0 / glm::length(glm::vec3(15, 5, 10) - eye), 1e-4);
    EXPECT_NEAR(e[2], -4.0 * 500.0 / glm::length(glm::vec3(20, 0, 20) - eye), 1e-4);
    EXPECT_TRUE(std::isnan(e[3])) << "an uncovered pixel has no error";
}

TEST(AccuracyTest, TheModelMatrixIsUndoneBeforeTheLookUp) {
    // The same points as drawn camera-relative: the world is the model moved by -eye.
    const glm::vec3 eye(1000.0f, 100.0f, -500.0f);
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), -eye);
    const glm::vec3 model(15, 5, 10);
    const auto world = pixels({glm::vec4(glm::vec3(m * glm::vec4(model, 1.0f)), 1.0f)});
    const auto e = render::signedScreenError(world, viewFrom(glm::vec3(0.0f), m), ramp(), 500.0);
    EXPECT_NEAR(e[0], 2.0 * 500.0 / glm::length(model - eye), 1e-3);
}

TEST(AccuracyTest, StatisticsAreMaxNearestRankP99AndMeanOfCoveredPixels) {
    // 100 covered pixels 1..100 m above a flat map, each 1000 m from the eye at focal 1000: errors
    // of exactly 1..100 px; and 20 uncovered pixels that must not count.
    const auto flat = terrain::Heightmap::fromSamples(2, 2, {0, 0, 0, 0}, {1.0, 0.0, 1e6, 16}, "flat").value();
    std::vector<glm::vec4> points;
    for (int i = 1; i <= 100; ++i) {
        const float h = float(i);
        // At horizontal distance sqrt(1000^2 - (1000 - h)^2) from the eye at height 1000, so
        // that the point is exactly 1000 m away.
        points.push_back({std::sqrt(1e6f - (1000.0f - h) * (1000.0f - h)), h, 0.0f, 1.0f});
    }
    for (int i = 0; i < 20; ++i) points.push_back({0, 5000, 0, 0});
    const auto e = render::measureScreenError(pixels(points), viewFrom({0, 1000, 0}), flat, 1000.0);
    EXPECT_EQ(e.coveredPixels, 100);
    EXPECT_NEAR(e.maxPx, 100.0, 1e-2);
    EXPECT_NEAR(e.p99Px, 99.0, 1e-2);  // nearest rank: the 99th of 100 sorted values
    EXPECT_NEAR(e.meanPx, 50.5, 1e-2);
    const auto none = render::measureScreenError(pixels({{0, 0, 0, 0}}), viewFrom({0, 1, 0}), flat, 1000.0);
    EXPECT_EQ(none.coveredPixels, 0);
    EXPECT_EQ(none.maxPx, 0.0);
}

TEST(AccuracyTest, PsnrOfIdenticalImagesIsInfiniteAndOfAKnownErrorExact) {
    const render::Rgba8Image a{2, 1, {10, 20, 30, 255, 40, 50, 60, 255}};
    EXPECT_EQ(render::psnr(a, a), std::numeric_limits<double>::infinity());
    render::Rgba8Image b = a;
    b.pixels[0] = 10 + 51;  // one of 6 colour channels off by 51; alpha is not compared
    b.pixels[3] = 0;
    const double mse = 51.0 * 51.0 / 6.0;
    EXPECT_NEAR(render::psnr(b, a), 10.0 * std::log10(255.0 * 255.0 / mse), 1e-9);
}
