// The driver's transition rings: captured strips tile the patch's border as the tessellator does,
// their exact error catches a valley that only a ring crosses, and the error-bounded policy raises
// the interior level when a ring misses the target.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/render/RingCapture.h"
#include "engine/terrain/ErrorBounds.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/PatchSelection.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;
using terrain::RingPatterns;

namespace {

class RingCaptureGLTest : public test::GlTest {};

double area(const terrain::RingTriangle& t) {
    const glm::vec2 a = t.uv[1] - t.uv[0], b = t.uv[2] - t.uv[0];
    return std::fabs(double(a.x) * b.y - double(a.y) * b.x) * 0.5;
}

// 9x9 texels, one patch of 8: the V valley h = 10 |x - 4| of ErrorBoundsTest, along z.
terrain::Heightmap valley() {
    std::vector<float> v(81);
    for (int z = 0; z < 9; ++z)
        for (int x = 0; x < 9; ++x) v[std::size_t(z) * 9 + x] = 10.0f * std::fabs(float(x - 4));
    return terrain::Heightmap::fromSamples(9, 9, v, {}, "valley").value();
}

}  // namespace

TEST_F(RingCaptureGLTest, StripsAreTheTessellatorsTrianglesBesideEachEdge) {
    const auto rings = render::captureRingPatterns(test::contextInfo(), 8);
    ASSERT_TRUE(rings) << rings.error().message;
    const RingPatterns& r = rings.value();
    for (int side = 0; side < 4; ++side)
        for (int inner = 2; inner <= 8; ++inner)
            for (int outer = inner - terrain::kRingBand; outer <= inner + terrain::kRingBand; ++outer) {
                if (r.pairIndex(outer, inner) < 0) continue;
                const auto& strip = r.strips[side][std::size_t(r.pairIndex(outer, inner))];
                // A triangle on every segment of the edge, and together exactly the trapezoid
                // between the edge and the inner ring's side (1/inner in, 1 - 2/inner long), cut
                // off by the diagonals to the corners: no triangle missing, none twice.
                EXPECT_GE(static_cast<int>(strip.size()), outer) << side << " " << outer << "/" << inner;
                double sum = 0.0;
                for (const auto& t : strip) sum += area(t);
                // The tessellator places points in 16.16 fixed point: coordinates to 2^-16, areas
                // to about 1e-5.
                EXPECT_NEAR(sum, (1.0 - 1.0 / inner) / inner, 1e-5) << side << " " << outer << "/" << inner;
            }
    // Where the edge equals the interior, the strip is the regular grid's border row of cells:
    // two triangles a cell but one in each corner cell, each a right triangle of 1/(2 s^2).
    const auto& regular = r.strips[1][std::size_t(r.pairIndex(6, 6))];
    EXPECT_EQ(regular.size(), 2u * 6u - 2u);
    for (const auto& t : regular) EXPECT_NEAR(area(t), 1.0 / 72.0, 1e-5);
}

TEST_F(RingCaptureGLTest, TheExactRingCatchesTheValleyAndThePolicyRaisesTheInteriorForIt) {
    const auto rings = render::captureRingPatterns(test::contextInfo(), 7);
    ASSERT_TRUE(rings) << rings.error().message;
    const auto map = valley();
    const auto grid = terrain::PatchTree::build(9, 9, 8, 1);
    const auto bounds = terrain::ErrorBounds::build(grid, map, 64, 1, &rings.value());
    ASSERT_TRUE(bounds.exactRings());
    // At 2 segments the grid measure is exactly 0 (the grid's vertices sit on the valley floor
    // and its walls are planar); an outer level of 3 on the v=0 edge joined to it leaves a strip
    // triangle over the floor, 10 m above it at texel (4, 1) (ErrorBoundsTest works it out).
    EXPECT_EQ(bounds.interior(0, 2), 0.0f);
    const auto ring = [&](int side, int outer, int inner) {
        return bounds.ring(0, 0, side, outer, inner);
    };
    EXPECT_GE(ring(1, 3, 2), 10.0f - 1e-4f);
    EXPECT_EQ(ring(1, 2, 2), 0.0f) << "the regular strip is the grid's, planar on both walls";

    // Make the v=0 edge ask for exactly 3 segments (its own table says 2 would do: fake 1 and 2
    // as missing and 3 as exact), so that it joins the interior's 2 through the ring above. A camera 100 m from the
    // patch at focal 100 and a target of 2 px: the ring's 10 m would be 10 px, so the interior
    // must rise until every strip meets the target too.
    terrain::ErrorBounds b = bounds;
    const int bottom = b.edges[0].ofPatch(0, 0)[1];
    for (int level : {1, 2}) b.edgeError[std::size_t(bottom) * b.maxSegments + level - 1] = 1e9f;
    b.edgeError[std::size_t(bottom) * b.maxSegments + 2] = 0.0f;
    terrain::LodParams p{terrain::LodPolicy::ErrorBounded, 2.0f, 64.0f, 100.0f, terrain::Spacing::Equal, false};
    terrain::LodView v;
    v.cameraModel = v.cameraWorld = {120.0f, 100.0f, -100.0f};
    const terrain::QuadLevels l = terrain::computeLevels(grid, terrain::basePatches(grid), map, p, v, &b)[0];
    ASSERT_EQ(l.outer[1], 3.0f);
    EXPECT_GT(l.inner[0], 2.0f) << "the interior alone meets the target at 2; the ring does not";
    for (int side = 0; side < 4; ++side) {
        if (int(l.outer[std::size_t(side)]) != int(l.inner[0]) && l.inner[0] < 8.0f) {
            EXPECT_LT(ring(side, int(l.outer[std::size_t(side)]), int(l.inner[0])), 1e-3f) << side;
        }
    }
}
