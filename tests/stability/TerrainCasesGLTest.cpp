// Hard terrain: flat, a 1,000 m cliff, a single-texel spike, texel-scale noise, 2 x 2, non-square,
// and the longest maps the texture limit allows. For each: no cracks and unit normals (captured
// vertices, every spacing and policy), and error-bounded LOD within its target.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/math/Perspective.h"
#include "engine/render/Accuracy.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/stability/Watertight.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

constexpr int kWidth = 128, kHeight = 96;

struct Case {
    std::string name;
    int width, height;
    std::function<float(int x, int z)> metres;
};

terrain::Heightmap build(const Case& c) {
    std::vector<float> samples(static_cast<std::size_t>(c.width) * c.height);
    for (int z = 0; z < c.height; ++z)
        for (int x = 0; x < c.width; ++x) samples[static_cast<std::size_t>(z) * c.width + x] = c.metres(x, z);
    return terrain::Heightmap::fromSamples(c.width, c.height, std::move(samples), terrain::squareTexels(1.0, 0.0, 30.0, 16384), c.name).value();
}

std::vector<Case> cases(int maxTextureSize) {
    auto noise = std::make_shared<std::mt19937>(7);
    return {
        {"flat", 65, 65, [](int, int) { return 0.0f; }},
        {"1000 m cliff", 65, 65, [](int x, int) { return x < 32 ? 0.0f : 1000.0f; }},
        {"single-texel spike", 65, 65, [](int x, int z) { return x == 40 && z == 23 ? 1000.0f : 0.0f; }},
        {"texel noise", 65, 65, [noise](int, int) { return float((*noise)() % 5000) * 0.01f; }},
        {"2x2", 2, 2, [](int x, int z) { return float(10 * x + 20 * z); }},
        {"97x33", 97, 33, [](int x, int z) { return float(200.0 * std::sin(x * 0.2) + 3.0 * z); }},
        {"widest", maxTextureSize, 2, [](int x, int z) { return float(x % 97) * 4.0f + float(z); }},
        {"tallest", 2, maxTextureSize, [](int x, int z) { return float(z % 89) * 4.0f + float(x); }},
    };
}

class TerrainCasesGLTest : public test::GlTest {};

TEST_F(TerrainCasesGLTest, HardTerrainIsWatertightWithUnitNormalsAndKeepsItsErrorBound) {
    auto target = gl::OffscreenTarget::create(kWidth, kHeight, 0, true);
    ASSERT_TRUE(target);
    target.value().bind();
    for (const Case& c : cases(test::contextInfo().maxTextureSize)) {
        const terrain::Heightmap map = build(c);
        auto renderer = test::terrainRig(map, 16);
        ASSERT_TRUE(renderer) << c.name << ": " << renderer.error().message;
        auto& r = renderer.value()->renderer;
        math::CameraDesc d = terrain::overviewCamera(map, double(kWidth) / kHeight, 50.0);
        const glm::dvec3 ext = terrain::worldExtent(map);
        if (std::max(ext.x, ext.z) > 100 * std::min(ext.x, ext.z)) {
            // A strip 30 m wide: seen from the overview it is under a pixel, so look along it from close by.
            const glm::dvec3 along = ext.x > ext.z ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
            const glm::dvec3 across = glm::dvec3(1, 0, 1) - along;
            d.eye = along * (ext.x > ext.z ? ext.x : ext.z) * 0.5 - across * 40.0 + glm::dvec3(0, map.maxHeight() + 60.0, 0);
            d.target = d.eye + along * 300.0 + across * 60.0 - glm::dvec3(0, map.maxHeight() + 60.0, 0);
            d.near = 1.0;
        }
        const auto camera = math::Camera::create(d);
        ASSERT_TRUE(camera) << c.name << ": " << camera.error().message;

        for (Spacing spacing : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd})
            for (auto [policy, knob] : {std::pair{LodPolicy::Uniform, 7.4f}, {LodPolicy::Distance, 300.0f},
                                        {LodPolicy::EdgePixels, 3.0f}, {LodPolicy::ErrorBounded, 1.0f}}) {
                render::TerrainSettings s;
                s.key = {render::Shading::Phong, spacing, policy, 0};
                s.knob = knob;
                s.viewportHeight = kHeight;
                test::expectWatertight(r, camera.value(), s,
                                       c.name + " " + std::string(terrain::spacingName(spacing)) + " " +
                                           std::string(terrain::lodPolicyName(policy)));
            }

        // Error-bounded within 1 px of the full-resolution floor (one segment per texel: what no
        // level can improve on, the triangles' own departure from the bilinear surface), the
        // 0.05 px as in PolicyGLTest: float rounding.
        render::TerrainSettings full;
        full.key = {render::Shading::Phong, Spacing::Equal, LodPolicy::Uniform, render::kEffectWorldPosition};
        full.knob = float(r.terrain().tree().basePatchTexels());
        full.viewportHeight = kHeight;
        target.value().clear(0.0f, 0.0f, 0.0f);
        ASSERT_TRUE(r.draw(camera.value(), full));
        const auto floor = render::measureScreenError(target.value().readWorldPosition(), target.value().readDepth(), kWidth, kHeight,
                                                      render::lodView(camera.value(), full), map);
        auto bounded = full;
        bounded.key.policy = LodPolicy::ErrorBounded;
        bounded.key.effects |= render::kEffectCulling;
        bounded.knob = 1.0f;
        target.value().clear(0.0f, 0.0f, 0.0f);
        ASSERT_TRUE(r.draw(camera.value(), bounded));
        const auto e = render::measureScreenError(target.value().readWorldPosition(), target.value().readDepth(), kWidth, kHeight,
                                                  render::lodView(camera.value(), bounded), map);
        // The measure must see the terrain: the reference covers a twentieth of the frame or more
        // (the 30 m strips, seen along their length, cover 5 to 8%; the others over half), and the
        // bounded frame the same pixels but for its silhouette (a pixel row along the horizon or
        // the border, under 2% of the frame).
        EXPECT_GT(floor.coveredPixels, kWidth * kHeight / 20) << c.name;
        EXPECT_LE(std::abs(e.coveredPixels - floor.coveredPixels), kWidth * kHeight / 50)
            << c.name << ": " << e.coveredPixels << " covered pixels against the reference's " << floor.coveredPixels;
        EXPECT_LE(e.maxPx, 1.0 + floor.maxPx + 0.05) << c.name << ": floor " << floor.maxPx << " px";
    }
}

// The hard cases with their heights in tiles of at most 24 texels (a 65-texel map in 3 x 3 of 23,
// 97 x 33 in 5 x 2 of 21 x 17), under patches of 16 and a tree from 16 up, so that patches and
// 2:1 joins straddle the tiles' seams: watertight with unit normals, the same levels and
// triangles as the map in one texture, and the same surface.
TEST_F(TerrainCasesGLTest, TiledHeightsAreWatertightAndDrawTheSurfaceOfOneTexture) {
    auto target = gl::OffscreenTarget::create(kWidth, kHeight, 0, true);
    ASSERT_TRUE(target);
    target.value().bind();
    constexpr int kLimit = 24;
    int seams = 0;
    for (const Case& c : cases(test::contextInfo().maxTextureSize)) {
        if (c.width <= kLimit && c.height <= kLimit) continue;
        if (c.width > 1000 || c.height > 1000) continue;  // the strips: a 16,384-texel side in tiles of 24 passes the layer limit
        const terrain::Heightmap map = build(c);
        const auto camera = math::Camera::create(terrain::overviewCamera(map, double(kWidth) / kHeight, 50.0));
        ASSERT_TRUE(camera);
        // The same texels filtered at coordinates normalised by a tile's size instead of the map's:
        // a sample may then take the next step of the filter's weights along x and along z, 1/256
        // of a texel where they have the 8 bits of fraction common in GL implementations, so a
        // height may move by 1/256 of the steepest rise between texels on each axis (llvmpipe's
        // move by at most 6e-5 of it, measured on texel noise).
        float rise = 0.0f;
        for (int z = 0; z < map.height(); ++z)
            for (int x = 0; x < map.width(); ++x) {
                if (x + 1 < map.width()) rise = std::max(rise, std::fabs(map.at(x + 1, z) - map.at(x, z)));
                if (z + 1 < map.height()) rise = std::max(rise, std::fabs(map.at(x, z + 1) - map.at(x, z)));
            }
        const double tolerance = 2.0 * rise / 256.0 + 1e-6 * std::max(std::fabs(map.minHeight()), std::fabs(map.maxHeight()));
        for (int levels : {1, 0}) {
            auto whole = test::terrainRig(map, 16, levels);
            auto tiled = test::terrainRig(map, 16, levels, nullptr, kLimit);
            ASSERT_TRUE(whole && tiled) << c.name;
            ASSERT_TRUE(tiled.value()->renderer.heightTiles().tiled()) << c.name;
            seams += tiled.value()->renderer.heightTiles().layers() > 1;
            for (Spacing spacing : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd})
                for (auto [policy, knob] : {std::pair{LodPolicy::Uniform, 7.4f}, {LodPolicy::Distance, 300.0f},
                                            {LodPolicy::EdgePixels, 3.0f}, {LodPolicy::ErrorBounded, 1.0f}}) {
                    const std::string what = c.name + " tiled, " + std::to_string(levels) + " levels, " +
                                             std::string(terrain::spacingName(spacing)) + " " + std::string(terrain::lodPolicyName(policy));
                    render::TerrainSettings s;
                    s.key = {render::Shading::Phong, spacing, policy,
                             render::kEffectWorldPosition | render::kEffectCulling | render::kEffectLevelCapture};
                    s.knob = knob;
                    s.viewportHeight = kHeight;
                    test::expectWatertight(tiled.value()->renderer, camera.value(), s, what);
                    target.value().clear(0.0f, 0.0f, 0.0f);
                    const auto one = whole.value()->renderer.draw(camera.value(), s);
                    const auto reference = target.value().readWorldPosition();
                    target.value().clear(0.0f, 0.0f, 0.0f);
                    const auto many = tiled.value()->renderer.draw(camera.value(), s);
                    const auto world = target.value().readWorldPosition();
                    ASSERT_TRUE(one && many) << what;
                    EXPECT_EQ(many.value().counts.primitivesGenerated, one.value().counts.primitivesGenerated) << what;
                    EXPECT_EQ(many.value().counts.primitivesGenerated, many.value().predictedFromLevels.value_or(-1)) << what;
                    // The world position of every pixel both frames cover.
                    double worst = 0.0;
                    int covered = 0, differing = 0;
                    for (std::size_t i = 0; i < world.size(); i += 4) {
                        if (world[i + 3] == 0.0f || reference[i + 3] == 0.0f) {
                            differing += (world[i + 3] == 0.0f) != (reference[i + 3] == 0.0f);
                            continue;
                        }
                        ++covered;
                        for (int k = 0; k < 3; ++k) worst = std::max(worst, double(std::fabs(world[i + k] - reference[i + k])));
                    }
                    EXPECT_GT(covered, kWidth * kHeight / 20) << what;
                    EXPECT_LE(worst, tolerance) << what;
                    // Heights that moved by the tolerance may move a silhouette by a pixel here and there.
                    EXPECT_LE(differing, kWidth * kHeight / 500) << what;
                }
        }
    }
    EXPECT_GT(seams, 0);
}

}  // namespace
