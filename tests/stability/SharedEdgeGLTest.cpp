// Watertightness to the last bit: transform feedback captures every tessellated vertex, and the
// vertices on each shared edge are bit-identical in the two patches, for every spacing mode and LOD
// policy over several cameras. Each edge also carries the segment count's vertices.
#include <array>
#include <cstring>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

using Bits = std::array<std::uint32_t, 3>;

Bits bits(const glm::vec3& v) {
    Bits b;
    std::memcpy(b.data(), &v, sizeof b);
    return b;
}

struct Case {
    LodPolicy policy;
    float knob;
};

class SharedEdgeGLTest : public test::GlTest, public ::testing::WithParamInterface<Spacing> {};

}  // namespace

TEST_P(SharedEdgeGLTest, SharedEdgeVerticesAreBitIdenticalInBothPatches) {
    const auto map = terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", {0.02, 0.0, 30.0, 16384}).value();
    auto renderer = render::TerrainRenderer::create(map, test::contextInfo(), 32);
    ASSERT_TRUE(renderer) << renderer.error().message;
    auto target = gl::OffscreenTarget::create(96, 72, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    const auto& grid = renderer.value().grid();
    const float texel = map.texelSize();
    const glm::dvec3 e = terrain::worldExtent(map);

    const Case cases[] = {{LodPolicy::Uniform, 11.3f}, {LodPolicy::Distance, 160.0f}, {LodPolicy::EdgePixels, 3.0f},
                          {LodPolicy::ErrorBounded, 2.0f}};
    const glm::dvec3 eyes[] = {{-0.25 * e.x, 2500.0, 1.25 * e.z}, {0.3 * e.x, 900.0, 0.7 * e.z}, {0.55 * e.x, 1400.0, 0.45 * e.z}};
    for (const Case& c : cases) {
        for (const glm::dvec3& eye : eyes) {
            math::CameraDesc d = terrain::overviewCamera(map, 4.0 / 3.0, 50.0);
            d.eye = eye;
            const auto camera = math::Camera::create(d).value();
            render::TerrainSettings s;
            s.key = {render::Shading::Phong, GetParam(), c.policy, render::kEffectVertexCapture | render::kEffectLevelCapture};
            s.knob = c.knob;
            s.viewportHeight = 72;
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            const auto stats = renderer.value().draw(camera, s);
            ASSERT_TRUE(stats) << stats.error().message;
            const auto levels = renderer.value().capturedLevels();
            const auto vertices = renderer.value().capturedVertices(stats.value().counts.primitivesGenerated);

            // Per patch, the distinct vertices on each of its four sides ([0] u=0, [1] v=0, [2] u=1, [3] v=1).
            std::vector<std::array<std::set<Bits>, 4>> sides(static_cast<std::size_t>(grid.patchCount()));
            std::size_t offset = 0;
            for (int p = 0; p < grid.patchCount(); ++p) {
                const auto count = static_cast<std::size_t>(
                    terrain::predictQuadTriangles(levels[static_cast<std::size_t>(p)], GetParam(), renderer.value().maxLevel()) * 3);
                const glm::vec2 lo = grid.corners[static_cast<std::size_t>(p) * 4], hi = grid.corners[static_cast<std::size_t>(p) * 4 + 2];
                for (std::size_t i = offset; i < offset + count; ++i) {
                    const glm::vec3& v = vertices[i];
                    if (v.x == lo.x * texel) sides[static_cast<std::size_t>(p)][0].insert(bits(v));
                    if (v.z == lo.y * texel) sides[static_cast<std::size_t>(p)][1].insert(bits(v));
                    if (v.x == hi.x * texel) sides[static_cast<std::size_t>(p)][2].insert(bits(v));
                    if (v.z == hi.y * texel) sides[static_cast<std::size_t>(p)][3].insert(bits(v));
                }
                offset += count;
            }
            ASSERT_EQ(offset, vertices.size());
            const std::string where = std::string(terrain::lodPolicyName(c.policy)) + " eye " + std::to_string(eye.x);
            for (int pz = 0; pz < grid.patchesZ; ++pz)
                for (int px = 0; px < grid.patchesX; ++px) {
                    const auto p = static_cast<std::size_t>(pz * grid.patchesX + px);
                    const auto segments = terrain::quadSegments(levels[p], GetParam(), renderer.value().maxLevel());
                    // Equal spacing: exactly segments + 1 distinct vertices. Fractional spacing: the two
                    // short segments of a level just above a step can round to zero length in the
                    // tessellator's fixed point, merging up to two vertices.
                    const int merged = GetParam() == Spacing::Equal ? 0 : 2;
                    for (int side = 0; side < 4; ++side) {
                        const int n = static_cast<int>(sides[p][side].size()), expected = segments.outer[side] + 1;
                        EXPECT_TRUE(n <= expected && n >= expected - merged)
                            << where << " patch " << p << " side " << side << ": " << n << " vertices, " << expected << " expected";
                    }
                    if (px + 1 < grid.patchesX) {
                        EXPECT_EQ(sides[p][2], sides[p + 1][0]) << where << " patch " << p << " east";
                    }
                    if (pz + 1 < grid.patchesZ) {
                        EXPECT_EQ(sides[p][3], sides[p + static_cast<std::size_t>(grid.patchesX)][1])
                            << where << " patch " << p << " south";
                    }
                }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllSpacings, SharedEdgeGLTest,
                         ::testing::Values(Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd),
                         [](const auto& info) { return std::string(terrain::spacingName(info.param)); });
