// The edges pass under multisampling: the edge data is multisampled with the frame and read at one
// sample, so the lines of a 4x frame are those of the single-sampled frame, drawn over its
// antialiased surface.
#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;

namespace {

constexpr int kWidth = 192, kHeight = 144;

class EdgesGLTest : public test::GlTest {};

// The frame of `effects` (Gooch, distance LOD) at `samples`, resolved to 8 bits.
std::vector<std::uint8_t> frame(test::TerrainRig& rig, const math::Camera& camera, std::uint32_t effects, int samples) {
    render::TerrainSettings s;
    s.key = {render::Shading::Gooch, terrain::Spacing::FractionalOdd, terrain::LodPolicy::Distance, effects};
    s.knob = 128.0f;
    s.viewportHeight = kHeight;
    s.shading.lightPosition = terrain::northWestLight(rig.terrain.heightmap());
    auto target = gl::OffscreenTarget::create(kWidth, kHeight, samples, false, false, effects & render::kEffectEdges);
    EXPECT_TRUE(target) << target.error().message;
    if (!target) return {};
    target.value().bind();
    target.value().clear(0.62f, 0.74f, 0.86f);
    const auto drawn = rig.renderer.draw(camera, s);
    EXPECT_TRUE(drawn) << drawn.error().message;
    return target.value().readRgba8();
}

// Pixels the edges pass darkened: a channel sum at least 60 below the frame without it (a line is
// black at up to full coverage; 60 of 765 is well past the 8-bit rounding of the same surface).
std::vector<char> lines(const std::vector<std::uint8_t>& with, const std::vector<std::uint8_t>& without) {
    std::vector<char> dark(with.size() / 4, 0);
    for (std::size_t i = 0; i < dark.size(); ++i) {
        const int a = with[i * 4] + with[i * 4 + 1] + with[i * 4 + 2], b = without[i * 4] + without[i * 4 + 1] + without[i * 4 + 2];
        dark[i] = b - a >= 60;
    }
    return dark;
}

// The share of `a`'s line pixels with one of `b`'s within a pixel (its 3 x 3 neighbourhood).
double nearShare(const std::vector<char>& a, const std::vector<char>& b) {
    int lines = 0, near = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            if (!a[std::size_t(y * kWidth + x)]) continue;
            ++lines;
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dx = -1; dx <= 1 && !found; ++dx) {
                    const int u = x + dx, v = y + dy;
                    found = u >= 0 && v >= 0 && u < kWidth && v < kHeight && b[std::size_t(v * kWidth + u)];
                }
            near += found;
        }
    return lines ? double(near) / lines : 0.0;
}

}  // namespace

TEST_F(EdgesGLTest, EdgesUnderMsaaDrawTheSingleSampledFramesLines) {
    auto map = terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", terrain::squareTexels(0.02, 0.0, 30.0, 16384));
    ASSERT_TRUE(map) << map.error().message;
    auto rig = test::terrainRig(map.value(), 64);
    ASSERT_TRUE(rig) << rig.error().message;
    const auto camera = math::Camera::create(terrain::overviewCamera(map.value(), double(kWidth) / kHeight, 50.0)).value();
    const auto single = lines(frame(*rig.value(), camera, render::kEffectEdges, 0), frame(*rig.value(), camera, 0, 0));
    const auto multi = lines(frame(*rig.value(), camera, render::kEffectEdges, 4), frame(*rig.value(), camera, 0, 4));
    int ms = 0;
    for (char c : multi) ms += c;
    // The pass ran under 4x: lines along the silhouette and the ridges, not a stray pixel.
    EXPECT_GT(ms, kWidth * kHeight / 100) << "no lines under msaa 4";
    // The same lines: sample 0 of a 4x pixel lies an eighth to three eighths of a pixel off its
    // centre, so a line may move by a pixel across its edge, not further; and a silhouette pixel
    // the sky partly covers is darkened by less than a whole line. Measured 0.913 of the 4x
    // frame's line pixels near the single-sampled frame's, 0.993 the other way.
    EXPECT_GE(nearShare(multi, single), 0.85);
    EXPECT_GE(nearShare(single, multi), 0.95);
}
