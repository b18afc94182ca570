// Watertightness to the last bit: transform feedback captures every tessellated vertex, and the
// vertices on each shared edge must be the same bits in both patches, for every spacing mode,
// every LOD policy and several cameras.
#include <bit>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"
#include "tests/stability/Watertight.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

struct Case {
    LodPolicy policy;
    float knob;
};

class SharedEdgeGLTest : public test::GlTest, public ::testing::WithParamInterface<Spacing> {};

}  // namespace

namespace {

// levels: the patch tree's (1: the fixed grid of 32-texel patches; 0: sizes 16 up to the map, so
// that frames mix sizes and every 2:1 join is checked as well, and must occur in each case).
// Returns the drawn patches that sampled the height pyramid, and the joins whose fine side sampled
// a coarser pyramid level than its own.
struct PyramidCounts {
    int patches = 0, joins = 0;
};
PyramidCounts expectWatertightEverywhere(const terrain::Heightmap& map, Spacing spacing, const std::vector<Case>& cases, int levels = 1) {
    PyramidCounts counts;
    auto renderer = test::terrainRig(map, levels == 1 ? 32 : 16, levels);
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return counts;
    auto target = gl::OffscreenTarget::create(96, 72, 0);
    EXPECT_TRUE(target);
    if (!target) return counts;
    target.value().bind();
    const glm::dvec3 e = terrain::worldExtent(map);

    const glm::dvec3 eyes[] = {{-0.25 * e.x, 2500.0, 1.25 * e.z}, {0.3 * e.x, 900.0, 0.7 * e.z}, {0.55 * e.x, 1400.0, 0.45 * e.z}};
    for (const Case& c : cases) {
        int joins = 0, sizes = 0;
        const std::vector<int>& sampled = renderer.value()->renderer.pyramid().ofTreeLevel;
        for (const glm::dvec3& eye : eyes) {
            math::CameraDesc d = terrain::overviewCamera(map, 4.0 / 3.0, 50.0);
            d.eye = eye;
            render::TerrainSettings s;
            s.key = {render::Shading::Phong, spacing, c.policy, 0};
            s.knob = c.knob;
            s.viewportHeight = 72;
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            const std::string where = std::string(terrain::lodPolicyName(c.policy)) + " eye " + std::to_string(eye.x);
            test::expectWatertight(renderer.value()->renderer, math::Camera::create(d).value(), s, where);
            for (const terrain::PatchNode& n : renderer.value()->renderer.drawnPatches()) {
                sizes |= 1 << n.level;
                for (int j : n.join) joins += j > 0;
                if (levels == 1) continue;
                counts.patches += sampled[std::size_t(n.level)] > 0;
                for (int j : n.join) counts.joins += j < 0 && sampled[std::size_t(n.level) + 1] > sampled[std::size_t(n.level)];
            }
        }
        if (levels == 1) continue;
        EXPECT_GT(joins, 0) << terrain::lodPolicyName(c.policy) << ": no 2:1 join in any frame";
        EXPECT_GE(std::popcount(unsigned(sizes)), 2) << terrain::lodPolicyName(c.policy) << ": one patch size only";
    }
    return counts;
}

}  // namespace

TEST_P(SharedEdgeGLTest, SharedEdgeVerticesAreBitIdenticalInBothPatches) {
    expectWatertightEverywhere(test::shippedHills(), GetParam(),
                               {{LodPolicy::Uniform, 11.3f}, {LodPolicy::Distance, 160.0f}, {LodPolicy::EdgePixels, 3.0f},
                                {LodPolicy::ErrorBounded, 2.0f}});
}

// Texels 30 m east by 45 m south: the x and z spacings take different paths through the
// evaluation shader and the policies, and every shared edge must still match bit for bit.
TEST_P(SharedEdgeGLTest, NonSquareTexelsShareEdgesBitForBit) {
    expectWatertightEverywhere(test::shippedHillsNonSquare(), GetParam(),
                               {{LodPolicy::EdgePixels, 3.0f}, {LodPolicy::ErrorBounded, 2.0f}});
}

// A hierarchy of patch sizes: sides where a patch meets two of half its size share every vertex
// with them bit for bit, through the evaluation shader's placement along the join.
TEST_P(SharedEdgeGLTest, MixedPatchSizesJoinBitForBit) {
    const PyramidCounts counts = expectWatertightEverywhere(
        test::shippedHills(), GetParam(),
        {{LodPolicy::Distance, 25.0f}, {LodPolicy::Distance, 40.0f}, {LodPolicy::EdgePixels, 3.0f}, {LodPolicy::ErrorBounded, 2.0f},
         {LodPolicy::ErrorBounded, 6.0f}},
        0);
    // Its 128- and 256-texel patches sample pyramid levels 1 and 2 (terrain/HeightPyramid.h).
    // Distance at 40 joins 64-texel patches to 128-texel ones at 9 segments, whose vertices lie
    // off level 1's lattice: a fine side sampling its own level there fails the join.
    EXPECT_GT(counts.patches, 0) << "no patch sampled the height pyramid";
    EXPECT_GT(counts.joins, 0) << "no join's fine side sampled a coarser pyramid level";
    expectWatertightEverywhere(test::shippedHillsNonSquare(), GetParam(), {{LodPolicy::ErrorBounded, 6.0f}}, 0);
}

INSTANTIATE_TEST_SUITE_P(AllSpacings, SharedEdgeGLTest,
                         ::testing::Values(Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd),
                         [](const auto& info) { return std::string(terrain::spacingName(info.param)); });
