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

    // The policy reads the tables: on a level map every table is 0, so fake the v=0 edge to ask
    // for exactly 3 segments and the strip joining it to an interior of 2 to miss by the valley's
    // 10 m. A camera 100 m from the patch at focal 100 and a target of 2 px: the ring's 10 m would
    // be 10 px, so the interior must rise to 3, where every strip meets the target.
    const auto level = terrain::Heightmap::fromSamples(9, 9, std::vector<float>(81, 40.0f), {}, "level").value();
    terrain::ErrorBounds b = terrain::ErrorBounds::build(grid, level, 64, 1, &rings.value());
    const int bottom = b.edges[0].ofPatch(0, 0)[1];
    for (int l : {1, 2}) b.edgeError[std::size_t(bottom) * b.maxSegments + l - 1] = 1e9f;
    const auto strip = [&](int outer, int inner) -> float& {
        return b.ringError[std::size_t(b.ringBase[0]) + std::size_t(1 * b.ringInner[0] * RingPatterns::pairsPerInner() +
                                                                    RingPatterns::pairRow(outer, inner))];
    };
    strip(3, 2) = 10.0f;
    terrain::LodParams p{terrain::LodPolicy::ErrorBounded, 2.0f, 64.0f, 100.0f, terrain::Spacing::Equal, false};
    terrain::LodView v;
    v.cameraModel = v.cameraWorld = {120.0f, 100.0f, -100.0f};
    const auto levels = [&] { return terrain::computeLevels(grid, terrain::basePatches(grid), level, p, v, &b)[0]; };
    ASSERT_EQ(levels().outer[1], 3.0f);
    EXPECT_EQ(levels().inner[0], 3.0f) << "the quarters meet at 2, the strip (3, 2) does not";
    // Where every strip joining the edge misses (its ring tables up to 7, and at 8 and finer
    // no sub-texel bound for an edge of 3 segments), the interior takes the level of least error,
    // the first of equals: 2, not a segment per texel.
    for (int inner = 2; inner <= b.ringInner[0]; ++inner) strip(3, inner) = 10.0f;
    EXPECT_EQ(levels().inner[0], 2.0f);
    strip(3, 5) = 9.0f;
    EXPECT_EQ(levels().inner[0], 5.0f) << "the least error";
}

// The sub-texel bound (ErrorBounds::subTexel) against the driver's own strips on a rough map:
// for every side of every 8-texel patch and every pair it tabulates (subTexelJoins()), the
// surface under each strip triangle, sampled on a fine grid of each triangle and at its sides'
// crossings of texel lines, stays within the bound.
TEST_F(RingCaptureGLTest, SubTexelStripBoundsCoverTheTessellatorsStrips) {
    constexpr int kSide = 8, kPatches = 4, kSize = kSide * kPatches + 1;
    std::vector<float> v(std::size_t(kSize) * kSize);
    for (int z = 0; z < kSize; ++z)
        for (int x = 0; x < kSize; ++x)
            v[std::size_t(z) * kSize + x] = 40.0f * std::sin(x * 0.9f) * std::cos(z * 0.7f) + float((x * 7919 + z * 104729) % 23);
    const auto map = terrain::Heightmap::fromSamples(kSize, kSize, v, {}, "rough").value();
    const auto tree = terrain::PatchTree::build(kSize, kSize, kSide, 1);
    const int maxLevel = test::contextInfo().maxTessLevel;
    const auto rings = render::captureRingPatterns(test::contextInfo(), kSide - 1, terrain::subTexelJoins(tree, maxLevel));
    ASSERT_TRUE(rings) << rings.error().message;
    // Against the surface: against the data no strip is finer than a segment per texel.
    const auto b = terrain::ErrorBounds::build(tree, map, maxLevel, 1, &rings.value(), {}, true, terrain::ErrorReference::Surface);
    ASSERT_EQ(b.subTexelLevels, 1);
    int compared = 0;
    for (int p = 0; p < kPatches * kPatches; ++p) {
        const float x0 = float(p % kPatches * kSide), z0 = float(p / kPatches * kSide);
        for (int side = 0; side < 4; ++side)
            for (int inner = kSide; inner <= maxLevel; inner += kSide)
                for (int outer = inner == kSide ? 1 : kSide; outer <= maxLevel; outer += inner == kSide ? 1 : kSide) {
                    if (outer == inner) continue;
                    const float strip = b.subTexelStrip(0, p, side, outer, inner, kSide, kSide);
                    ASSERT_TRUE(std::isfinite(strip)) << "every strip of this driver lies on its two lines: " << outer << "/" << inner;
                    // The sides along the edge are the edge's polyline, whose table is measured
                    // for up to a segment per texel and at its multiples.
                    const float edge = b.edge(b.edgeId(0, b.edges[0].ofPatch(p % kPatches, p / kPatches)[std::size_t(side)]), outer);
                    if (std::isinf(edge)) continue;
                    const float bound = std::max(edge, strip);
                    float worst = 0.0f;
                    const auto measure = [&](const terrain::RingTriangle& t, glm::vec2 w) {
                        glm::vec2 q(0.0f);
                        float drawn = 0.0f;
                        for (int i = 0; i < 3; ++i) {
                            const glm::vec2 at = t.uv[std::size_t(i)] * float(kSide);
                            const float weight = i == 0 ? w.x : i == 1 ? w.y : 1.0f - w.x - w.y;
                            q += weight * at;
                            drawn += weight * map.sample(x0 + at.x, z0 + at.y);
                        }
                        worst = std::max(worst, std::fabs(drawn - map.sample(x0 + q.x, z0 + q.y)));
                    };
                    for (const auto& t : *rings.value().strip(side, outer, inner)) {
                        constexpr int kSteps = 16;
                        for (int i = 0; i <= kSteps; ++i)
                            for (int j = 0; i + j <= kSteps; ++j) measure(t, {float(i) / kSteps, float(j) / kSteps});
                        // Where the sides cross texel lines the surface bends: there exactly.
                        for (int e = 0; e < 3; ++e) {
                            const glm::vec2 a = t.uv[std::size_t(e)] * float(kSide), c = t.uv[std::size_t((e + 1) % 3)] * float(kSide);
                            for (int axis = 0; axis < 2; ++axis)
                                for (float line = std::ceil(std::min(a[axis], c[axis])); line < std::max(a[axis], c[axis]); line += 1.0f) {
                                    const float f = (line - a[axis]) / (c[axis] - a[axis]);
                                    // Barycentric weights of a + f (c - a): 1 - f on vertex e, f on the next.
                                    std::array<float, 3> bw{};
                                    bw[std::size_t(e)] = 1.0f - f;
                                    bw[std::size_t((e + 1) % 3)] = f;
                                    measure(t, {bw[0], bw[1]});
                                }
                        }
                    }
                    // The tessellator places vertices in fixed point, up to 2^-16 of the patch
                    // (1.2e-4 texel) from where the edge's table puts them: at slopes of up to
                    // 60 m a texel, 7e-3 m. 1e-2 m covers that and float rounding, far below the
                    // bounds here (tenths to tens of metres).
                    EXPECT_LE(worst, bound + 1e-2f) << "patch " << p << " side " << side << " " << outer << "/" << inner;
                    ++compared;
                }
    }
    // Per side: inner 8 beside outer 1..7 and the multiples of 8, each finer multiple of 8 beside
    // the others.
    EXPECT_EQ(compared, kPatches * kPatches * 4 * (kSide - 1 + maxLevel / kSide - 1 + (maxLevel / kSide - 1) * (maxLevel / kSide - 1)));
    // Not vacuous: an edge of a segment per texel joined to an interior of two per texel bounds
    // under the full-resolution mesh's own error beside it, a quarter of the row's largest twist.
    for (int p = 0; p < kPatches * kPatches; ++p)
        for (int side = 0; side < 4; ++side)
            EXPECT_LT(b.subTexelStrip(0, p, side, kSide, 2 * kSide, kSide, kSide), 0.25f * b.subTexel[std::size_t(p) * 8 + side * 2 + 1])
                << "patch " << p << " side " << side;
}
