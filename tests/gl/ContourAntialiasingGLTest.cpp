// The contour lines' analytic prefiltering against a 16x supersampled reference: the lines alone
// (a frame with contours minus the same frame without), point-sampled and prefiltered at the
// output size, against the point-sampled lines at 4x the size in each direction box-filtered down
// (16 samples a pixel: the lines' true coverage, to within 1/16). Uniform LOD, so every size draws
// the same triangles and only the lines' sampling differs.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/Supersample.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;

namespace {

constexpr int kWidth = 192, kHeight = 144, kSuper = 4;

class ContourAntialiasingGLTest : public test::GlTest {};

// The frame at `scale` times the size, its 8-bit RGBA as floats in 0..1, rows top to bottom.
std::vector<float> frame(render::TerrainRenderer& r, const math::Camera& camera, bool contours, bool prefilter, int scale) {
    auto target = gl::OffscreenTarget::create(kWidth * scale, kHeight * scale, 0);
    EXPECT_TRUE(target) << target.error().message;
    target.value().bind();
    target.value().clear(0.62f, 0.74f, 0.86f);
    render::TerrainSettings s;
    s.key = {render::Shading::Phong, terrain::Spacing::Equal, terrain::LodPolicy::Uniform,
             contours ? std::uint32_t(render::kEffectContours) : 0u};
    s.knob = 16.0f;
    s.viewportHeight = kHeight * scale;
    s.params.contourInterval = 40.0f;
    s.params.contourWidthPx = 1.0f * float(scale);  // the same lines in metres at every size
    s.params.contourPrefilter = prefilter;
    EXPECT_TRUE(r.draw(camera, s));
    const std::vector<std::uint8_t> rgba = target.value().readRgba8();
    std::vector<float> out(rgba.size());
    for (std::size_t i = 0; i < rgba.size(); ++i) out[i] = rgba[i] / 255.0f;
    return out;
}

// Lines only: with minus without, per channel.
std::vector<float> lines(const std::vector<float>& with, const std::vector<float>& without) {
    std::vector<float> d(with.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = with[i] - without[i];
    return d;
}

// Over the colour channels (alpha is 1 everywhere, so the lines leave it at 0).
double meanAbs(const std::vector<float>& a, const std::vector<float>& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (i % 4 != 3) sum += std::fabs(a[i] - b[i]);
    return sum / double(a.size() / 4 * 3);
}

}  // namespace

TEST_F(ContourAntialiasingGLTest, PrefilteredLinesAreCloserToTheSupersampledReference) {
    const terrain::Heightmap map = test::shippedHills();
    auto renderer = test::terrainRig(map, 32);
    ASSERT_TRUE(renderer) << renderer.error().message;
    // The overview looks across the map to its far edge, where lines crowd together.
    const auto camera = math::Camera::create(terrain::overviewCamera(map, double(kWidth) / kHeight, 50.0)).value();
    auto& r = renderer.value()->renderer;
    const auto reference = render::boxDownsample(lines(frame(r, camera, true, false, kSuper), frame(r, camera, false, false, kSuper)),
                                                 kWidth, kHeight, kSuper);
    const auto plain = frame(r, camera, false, false, 1);
    const double point = meanAbs(lines(frame(r, camera, true, false, 1), plain), reference);
    const double prefiltered = meanAbs(lines(frame(r, camera, true, true, 1), plain), reference);
    const double ink = meanAbs(reference, std::vector<float>(reference.size(), 0.0f));
    std::printf("contour lines: mean |reference| %.5f, error point-sampled %.5f, prefiltered %.5f (%.2fx)\n", ink, point,
                prefiltered, point / prefiltered);
    ASSERT_GT(ink, 0.005) << "the frame shows too few contour lines to compare";
    // Point sampling misses or doubles a line's pixels wherever its width is not whole pixels. The
    // prefilter is exact for h linear across the pixel; what is left is where it is not (curved or
    // occluded far away, derivatives shared by a 2x2 quad of pixels) and 8-bit rounding. On this
    // llvmpipe the prefilter's error is 2.09x smaller; 1.5x leaves room for another rasterizer's
    // derivatives and rounding, and fails if the prefilter does no better than point sampling.
    EXPECT_LT(prefiltered * 1.5, point);
}
