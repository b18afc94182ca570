// Error tables: exact on hand-made profiles, down to the twist between texels at full resolution
// and a fraction of it finer, shared edges once.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "engine/terrain/ErrorBounds.h"
#include "engine/terrain/HeightPyramid.h"
#include "engine/terrain/Terrain.h"
#include "tests/unit/LodFixtures.h"

using namespace tessera::terrain;

namespace {

Heightmap fromRows(int w, int h, std::vector<float> v) { return Heightmap::fromSamples(w, h, std::move(v), {}, "t").value(); }

}  // namespace

TEST(ErrorBoundsTest, ASpikeIsMissedByOneSegmentAndCaughtByTwo) {
    // 3x3 texels with a 10 m spike in the middle of the top edge.
    const Heightmap map = fromRows(3, 3, {0, 10, 0, 0, 0, 0, 0, 0, 0});
    const PatchTree grid = PatchTree::build(3, 3, 2, 1);
    const ErrorBounds e = ErrorBounds::build(grid, map, 4, 1, nullptr, {}, true, ErrorReference::Surface);
    const int top = e.edges[0].alongX(0, 0);
    EXPECT_FLOAT_EQ(e.edge(top, 1), 10.0f);
    EXPECT_FLOAT_EQ(e.edge(top, 2), 0.0f);
    // Finer than a segment per texel only multiples of the edge's 2 texels are candidates: 3 is not
    // (its vertices would miss the texels), 4 puts a vertex on every texel.
    EXPECT_EQ(e.edge(top, 3), std::numeric_limits<float>::infinity());
    EXPECT_EQ(e.edge(top, 4), 0.0f);
    EXPECT_FLOAT_EQ(e.edgeMinMax[static_cast<std::size_t>(top) * 2 + 1], 10.0f);
    // One segment: the grid misses the spike by 10 m and the ring's window bound is looser still.
    EXPECT_GE(e.interior(0, 1), 10.0f);
    EXPECT_GE(e.ringWindowError[0], 10.0f);
    // Two segments make every texel a vertex; what is left is the twist between texels, largest
    // in the cells beside the spike: |0 + 0 - 10 - 0| / 4. Two segments per texel quarter it.
    EXPECT_FLOAT_EQ(e.interior(0, 2), 2.5f);
    EXPECT_FLOAT_EQ(e.interior(0, 4), 2.5f / 4.0f);
    EXPECT_FLOAT_EQ(e.patchBounds[1], 10.0f);
}

// Against the data the same spike: one segment (a plane at 0) misses it by exactly its 10 m, at
// its texel, and by less everywhere between (the data's mesh falls away from it linearly); two
// segments are the data's own base patch, exactly 0; nothing finer is a candidate, edges included.
TEST(ErrorBoundsTest, AgainstTheDataASegmentPerTexelIsExactAndNothingFinerIsACandidate) {
    const Heightmap map = fromRows(3, 3, {0, 10, 0, 0, 0, 0, 0, 0, 0});
    const PatchTree grid = PatchTree::build(3, 3, 2, 1);
    const ErrorBounds e = ErrorBounds::build(grid, map, 4, 1);
    ASSERT_EQ(e.reference, ErrorReference::Data);
    const int top = e.edges[0].alongX(0, 0);
    EXPECT_FLOAT_EQ(e.edge(top, 1), 10.0f);
    EXPECT_EQ(e.edge(top, 2), 0.0f);
    EXPECT_EQ(e.edge(top, 3), std::numeric_limits<float>::infinity());
    EXPECT_EQ(e.edge(top, 4), std::numeric_limits<float>::infinity());
    EXPECT_FLOAT_EQ(e.interior(0, 1), 10.0f);
    EXPECT_EQ(e.interior(0, 2), 0.0f);
    EXPECT_EQ(e.interior(0, 3), std::numeric_limits<float>::infinity());
    EXPECT_EQ(e.interior(0, 4), std::numeric_limits<float>::infinity());
}

TEST(ErrorBoundsTest, OnlyTheRingBoundCatchesAValleyCrossedByTheTransitionRing) {
    // 9x9 texels, one patch: a V-shaped valley h = 10 |x - 4| whose floor runs along x = 4, the
    // middle line of the 2-segment grid. At 2 segments the grid's vertices sit at x = 0, 4, 8 and
    // the surface is planar in each grid cell, so the grid measure is exactly 0: what the table
    // holds at 2 comes from the transition ring alone.
    //
    // The ring does err there. An outer level of 3 on the top edge (vertices at x = 0, 8/3, 16/3,
    // 8) joined to an inner level of 2 (its inner ring the single centre vertex (4, 4)) makes the
    // triangle (8/3, 0), (16/3, 0), (4, 4): 13.33 m at its base, 0 at its apex. At texel (4, 1),
    // a quarter of the way up, it is 10 m above the valley floor, which lies at 0.
    std::vector<float> v(81);
    for (int z = 0; z < 9; ++z)
        for (int x = 0; x < 9; ++x) v[static_cast<std::size_t>(z) * 9 + x] = 10.0f * std::fabs(float(x - 4));
    const ErrorBounds e = ErrorBounds::build(PatchTree::build(9, 9, 8, 1), fromRows(9, 9, v), 8, 1);
    EXPECT_EQ(e.interior(0, 2), 0.0f);
    EXPECT_GE(e.ringWindowError[1], 10.0f);  // patch 0, 2 segments
    // One segment per texel leaves no ring to bound, and the valley has no twist: exact.
    EXPECT_EQ(e.interior(0, 8), 0.0f);
    EXPECT_EQ(e.ringWindowError[7], 0.0f);
    // A sloped plane has no ring error at any level.
    std::vector<float> plane(81);
    for (int z = 0; z < 9; ++z)
        for (int x = 0; x < 9; ++x) plane[static_cast<std::size_t>(z) * 9 + x] = 3.0f * x - 2.0f * z;
    const ErrorBounds p = ErrorBounds::build(PatchTree::build(9, 9, 8, 1), fromRows(9, 9, plane), 8, 1);
    for (int s = 1; s <= 8; ++s) {
        EXPECT_NEAR(p.interior(0, s), 0.0f, 1e-4f) << s;
        EXPECT_NEAR(p.ringWindowError[std::size_t(s) - 1], 0.0f, 1e-4f) << s;
    }
}

TEST(ErrorBoundsTest, EdgesAreNumberedOncePerSharedEdge) {
    const EdgeIds ids{3, 2};
    EXPECT_EQ(ids.count(), 3 * 3 + 4 * 2);
    // Patch (0,0)'s u=1 edge is patch (1,0)'s u=0 edge; its v=1 edge is patch (0,1)'s v=0 edge.
    EXPECT_EQ(ids.ofPatch(0, 0)[2], ids.ofPatch(1, 0)[0]);
    EXPECT_EQ(ids.ofPatch(0, 0)[3], ids.ofPatch(0, 1)[1]);
}

TEST(ErrorBoundsTest, FlatTerrainHasZeroErrorAndAFullResolutionPatchReachesZero) {
    std::vector<float> v(17 * 17);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float((i * 7919) % 13);
    const Heightmap noisy = fromRows(17, 17, v);
    const PatchTree grid = PatchTree::build(17, 17, 16, 1);
    const ErrorBounds e = ErrorBounds::build(grid, noisy, 64, 2, nullptr, {}, true, ErrorReference::Surface);
    for (int id = 0; id < e.edges[0].count(); ++id) {
        EXPECT_GT(e.edge(id, 1), 0.0f);
        EXPECT_EQ(e.edge(id, 16), 0.0f);
    }
    // At one segment per texel and finer, the twist between texels alone, shrinking with the
    // square of the segments per texel.
    float twist = 0.0f;
    for (int z = 0; z < 16; ++z)
        for (int x = 0; x < 16; ++x)
            twist = std::max(twist, std::fabs(noisy.at(x, z) + noisy.at(x + 1, z + 1) - noisy.at(x + 1, z) - noisy.at(x, z + 1)) / 4);
    ASSERT_GT(twist, 0.0f);
    EXPECT_EQ(e.interior(0, 16), twist);
    EXPECT_EQ(e.interior(0, 32), twist / 4);
    EXPECT_EQ(e.interior(0, 64), twist / 16);
    EXPECT_GE(e.buildMs, 0.0);
    const ErrorBounds flat =
        ErrorBounds::build(grid, fromRows(17, 17, std::vector<float>(17 * 17, 5.0f)), 64, 1, nullptr, {}, true, ErrorReference::Surface);
    // Zero wherever measured; finer than a segment per texel, the counts that are not multiples
    // of the 16 texels are no candidates at all.
    for (std::size_t i = 0; i < flat.edgeError.size(); ++i) {
        const int s = int(i % 64) + 1;
        EXPECT_EQ(flat.edgeError[i], s <= 16 || s % 16 == 0 ? 0.0f : std::numeric_limits<float>::infinity()) << s;
        EXPECT_EQ(flat.interiorError[i % flat.interiorError.size()],
                  s <= 16 || s % 16 == 0 ? 0.0f : std::numeric_limits<float>::infinity()) << s;
    }
    EXPECT_EQ(flat.patchBounds[5], std::sin(0.05f));  // a flat patch's normals: the cone's margin only
}

// A tree's coarser levels take even segment counts from their children (2m segments over a patch
// are m over each quarter) and measure the odd ones; both must equal the level measured alone.
// Tolerance: the grid's vertices land on the same points by two float paths (x0 + w i / s), whose
// bilinear samples differ by rounding only: 1e-4 m on heights of tens of metres.
TEST(ErrorBoundsTest, CoarseLevelsEqualTheSameGridMeasuredAlone) {
    std::vector<float> v(97 * 81);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float((i * 7919) % 23) + 0.3f * float(i % 97);
    const Heightmap map = fromRows(97, 81, v);
    const PatchTree tree = PatchTree::build(97, 81, 8, 3);
    // Against the surface: against the data a base patch at a segment per texel is exact (0),
    // which the same patch as a level above the base is not (its diagonals are its own).
    const ErrorBounds all = ErrorBounds::build(tree, map, 64, 2, nullptr, {}, true, ErrorReference::Surface);
    for (int k = 1; k < 3; ++k) {
        const PatchTree alone = PatchTree::build(97, 81, 8 << k, 1);
        const ErrorBounds own = ErrorBounds::build(alone, map, 64, 2, nullptr, {}, true, ErrorReference::Surface);
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        int compared = 0;
        for (int p = 0; p < grid.patchCount(); ++p) {
            if (!tree.complete(k, p % grid.patchesX, p / grid.patchesX)) continue;
            const auto g = static_cast<std::size_t>(tree.patchBase[std::size_t(k)] + p);
            for (std::size_t i = 0; i < 4 * 64; ++i) {
                const float a = all.quarterError[g * 256 + i], b = own.quarterError[std::size_t(p) * 256 + i];
                if (std::isinf(b)) {
                    EXPECT_TRUE(std::isinf(a)) << "level " << k << " patch " << p << " entry " << i;
                } else {
                    EXPECT_NEAR(a, b, 1e-4f) << "level " << k << " patch " << p << " quarter " << i / 64 << " s " << i % 64 + 1;
                    ++compared;
                }
            }
        }
        EXPECT_GT(compared, 500) << "level " << k;
    }
}

// Patches above the base larger than kFullTableTexels are measured up to kSplitLevel segments (the
// selection splits any that needs more): those entries equal the same grid measured alone, with
// every count, and the rest are infinite.
TEST(ErrorBoundsTest, LargePatchesAreMeasuredUpToTheSplitLevel) {
    const int size = 2 * 4 * kFullTableTexels + 1;
    std::vector<float> v(std::size_t(size) * size);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float((i * 7919) % 23) + 0.3f * float(i % std::size_t(size));
    const Heightmap map = fromRows(size, size, v);
    const PatchTree tree = PatchTree::build(size, size, kFullTableTexels / 2, 4);
    // Without the height pyramid, so that each level samples the map as the one-level trees do.
    const ErrorBounds all = ErrorBounds::build(tree, map, 64, 2, nullptr, {}, false);
    for (int k = 2; k < 4; ++k) {
        const ErrorBounds own = ErrorBounds::build(PatchTree::build(size, size, kFullTableTexels << (k - 1), 1), map, 64, 2);
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        ASSERT_GT(grid.patchTexels, kFullTableTexels);
        for (int p = 0; p < grid.patchCount(); ++p) {
            const auto g = static_cast<std::size_t>(tree.patchBase[std::size_t(k)] + p);
            for (int s = 1; s <= 64; ++s) {
                const std::size_t a = g * 64 + std::size_t(s - 1), b = std::size_t(p) * 64 + std::size_t(s - 1);
                const std::string what = "level " + std::to_string(k) + " patch " + std::to_string(p) + " s " + std::to_string(s);
                if (s > kSplitLevel) {
                    EXPECT_TRUE(std::isinf(all.interiorError[a]) && std::isinf(all.ringWindowError[a])) << what;
                    continue;
                }
                EXPECT_NEAR(all.interiorError[a], own.interiorError[b], 1e-4f) << what;
                EXPECT_NEAR(all.ringWindowError[a], own.ringWindowError[b], 1e-4f) << what;
            }
        }
        const EdgeIds& edges = all.edges[std::size_t(k)];
        for (int id = 0; id < edges.count(); ++id)
            for (int s = 1; s <= 64; ++s) {
                const float a = all.edge(all.edgeId(k, id), s), b = own.edge(id, s);
                if (s > kSplitLevel) {
                    EXPECT_TRUE(std::isinf(a)) << "level " << k << " edge " << id << " s " << s;
                } else {
                    EXPECT_FLOAT_EQ(a, b) << "level " << k << " edge " << id << " s " << s;
                }
            }
    }
}

// The ring tables against a direct measure of the same strips (against the surface every texel
// under each triangle, against the data the clipped triangles of dataGaps()) of a made-up pattern, on every drawable patch of a three-level tree with patches cut short along two
// borders, so batches of several sizes, full and partial, are all checked. The tables measure in a
// different order (stencils, patches a batch at a time), so entries may differ by float rounding:
// 1e-3 m, against heights of up to 300 m whose float spacing is 3e-5 m.
namespace {

// 20 and a bit by 9 and a bit patches of 12 texels: the last column and row are cut short.
constexpr int kBumpyWidth = 12 * 20 + 7, kBumpyHeight = 12 * 9 + 5;

Heightmap bumpyMap(int w, int h) {
    std::vector<float> v(std::size_t(w) * h);
    for (int z = 0; z < h; ++z)
        for (int x = 0; x < w; ++x)
            v[std::size_t(z) * w + x] = 150.0f * std::sin(x * 0.11f) * std::cos(z * 0.07f) + float((x * 7919 + z * 104729) % 17);
    return fromRows(w, h, v);
}

// Every drawable patch of every level of `tree`: at(level, patch, x0, z0, width, depth) in texels.
template <class At>
void forEachPatch(const PatchTree& tree, At at) {
    for (int k = 0; k < tree.levelCount(); ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        for (int p = 0; p < grid.patchCount(); ++p) {
            if (!tree.complete(k, p % grid.patchesX, p / grid.patchesX)) continue;
            const glm::vec2 lo = grid.corners[std::size_t(p) * 4], hi = grid.corners[std::size_t(p) * 4 + 2];
            at(k, p, int(lo.x), int(lo.y), int(hi.x) - int(lo.x), int(hi.y) - int(lo.y));
        }
    }
}

// The largest twist |h00 + h11 - h10 - h01| / 4 of the cells of w x d texels from (x0, z0).
float twistOf(const Heightmap& map, int x0, int z0, int w, int d) {
    float twist = 0.0f;
    for (int z = z0; z < z0 + d; ++z)
        for (int x = x0; x < x0 + w; ++x)
            twist = std::max(twist, std::fabs(map.at(x, z) + map.at(x + 1, z + 1) - map.at(x + 1, z) - map.at(x, z + 1)) * 0.25f);
    return twist;
}

// The gap between a triangle (corners q in texels from the patch's corner (x0, z0), heights at)
// and the data's mesh under either diagonal of every texel cell, found apart from the tables'
// stencils: the triangle clipped to each data triangle it meets (Sutherland-Hodgman), both planar
// there, so the gap is largest at a corner of the clipped polygon. visit(point, gap) for each.
template <class Visit>
void dataGaps(const Heightmap& map, int x0, int z0, int pw, int pd, const std::array<glm::dvec2, 3>& q, const std::array<double, 3>& at,
              Visit visit) {
    const auto cross = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
    const auto planeAt = [&](const std::array<glm::dvec2, 3>& t, const std::array<double, 3>& h, glm::dvec2 p) {
        const double area = cross(t[0], t[1], t[2]);
        return (cross(t[1], t[2], p) * h[0] + cross(t[2], t[0], p) * h[1] + cross(t[0], t[1], p) * h[2]) / area;
    };
    if (cross(q[0], q[1], q[2]) == 0.0) return;
    const int xa = std::max(0, int(std::floor(std::min({q[0].x, q[1].x, q[2].x}))));
    const int xb = std::min(pw - 1, int(std::ceil(std::max({q[0].x, q[1].x, q[2].x}))));
    const int za = std::max(0, int(std::floor(std::min({q[0].y, q[1].y, q[2].y}))));
    const int zb = std::min(pd - 1, int(std::ceil(std::max({q[0].y, q[1].y, q[2].y}))));
    for (int z = za; z <= zb; ++z)
        for (int x = xa; x <= xb; ++x) {
            const auto h = [&](int dx, int dz) { return double(map.at(x0 + x + dx, z0 + z + dz)); };
            const glm::dvec2 c00(x, z), c10(x + 1, z), c01(x, z + 1), c11(x + 1, z + 1);
            const std::array<std::pair<std::array<glm::dvec2, 3>, std::array<double, 3>>, 4> cells{{
                {{c00, c10, c11}, {h(0, 0), h(1, 0), h(1, 1)}},
                {{c00, c11, c01}, {h(0, 0), h(1, 1), h(0, 1)}},
                {{c00, c10, c01}, {h(0, 0), h(1, 0), h(0, 1)}},
                {{c10, c11, c01}, {h(1, 0), h(1, 1), h(0, 1)}},
            }};
            for (const auto& [t, th] : cells) {
                // A triangle clipped by three half-planes keeps at most six corners.
                std::array<glm::dvec2, 8> poly{q[0], q[1], q[2]}, out;
                std::size_t count = 3;
                const double sign = cross(t[0], t[1], t[2]) > 0 ? 1.0 : -1.0;
                for (std::size_t e = 0; e < 3 && count > 0; ++e) {
                    const glm::dvec2 a = t[e], b = t[(e + 1) % 3];
                    std::size_t kept = 0;
                    for (std::size_t i = 0; i < count; ++i) {
                        const glm::dvec2 p = poly[i], n = poly[(i + 1) % count];
                        const double dp = sign * cross(a, b, p), dn = sign * cross(a, b, n);
                        if (dp >= 0) out[kept++] = p;
                        if ((dp >= 0) != (dn >= 0)) out[kept++] = p + (n - p) * (dp / (dp - dn));
                    }
                    poly = out;
                    count = kept;
                }
                for (std::size_t i = 0; i < count; ++i) visit(poly[i], std::fabs(planeAt(q, at, poly[i]) - planeAt(t, th, poly[i])));
            }
        }
}

}  // namespace

// Against the surface an entry is the strip's error at texels, at least the patch's twist floor;
// against the data, the gap between the strip and the data's mesh anywhere (dataGaps()).
class ReferenceTablesTest : public ::testing::TestWithParam<ErrorReference> {};
INSTANTIATE_TEST_SUITE_P(BothReferences, ReferenceTablesTest, ::testing::ValuesIn(kErrorReferences),
                         [](const auto& info) { return std::string(errorReferenceName(info.param)); });

TEST_P(ReferenceTablesTest, RingTablesEqualADirectMeasureOfEachStrip) {
    const Heightmap map = bumpyMap(kBumpyWidth, kBumpyHeight);
    const PatchTree tree = PatchTree::build(kBumpyWidth, kBumpyHeight, 12, 3);
    const RingPatterns rings = tessera::test::madeUpRings(5, 16);
    const ErrorBounds e = ErrorBounds::build(tree, map, 16, 2, &rings, {}, true, GetParam());
    const bool data = GetParam() == ErrorReference::Data;
    ASSERT_TRUE(e.exactRings());
    // The top level's strips sample every other texel, as the evaluation shader does there.
    ASSERT_EQ(e.pyramid, (std::vector<int>{0, 0, 1}));
    int compared = 0;
    forEachPatch(tree, [&](int k, int p, int x0, int z0, int pw, int pd) {
        const float twist = twistOf(map, x0, z0, pw, pd);
        for (int side = 0; side < 4; ++side)
            for (int inner = 1; inner <= rings.maxInner; ++inner)
                for (int outer = std::max(1, inner - kRingBand); outer <= inner + kRingBand; ++outer) {
                    const int pair = rings.pairIndex(outer, inner);
                    const int across = side % 2 == 0 ? pw : pd;
                    const float table = e.ring(k, p, side, outer, inner);
                    if (inner >= across || (inner == 1 && outer != 1)) {
                        EXPECT_TRUE(std::isinf(table)) << "not read, not measured";
                        continue;
                    }
                    float worst = 0.0f;
                    for (const RingTriangle& t : rings.strips[std::size_t(side)][std::size_t(pair)]) {
                        glm::vec2 q[3];
                        float at[3];
                        for (int i = 0; i < 3; ++i) {
                            q[i] = {t.uv[i].x * float(pw), t.uv[i].y * float(pd)};
                            at[i] = pyramidHeight(map, e.pyramid[std::size_t(k)], float(x0) + q[i].x, float(z0) + q[i].y);
                        }
                        if (data) {
                            dataGaps(map, x0, z0, pw, pd, {glm::dvec2(q[0]), glm::dvec2(q[1]), glm::dvec2(q[2])}, {at[0], at[1], at[2]},
                                     [&](glm::dvec2, double gap) { worst = std::max(worst, float(gap)); });
                            continue;
                        }
                        const float area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
                        for (int z = 0; z <= pd; ++z)
                            for (int x = 0; x <= pw; ++x) {
                                const auto l = [&](int i, int j) {
                                    return ((q[j].x - q[i].x) * (float(z) - q[i].y) - (float(x) - q[i].x) * (q[j].y - q[i].y)) / area;
                                };
                                const float l0 = l(1, 2), l1 = l(2, 0), l2 = l(0, 1);
                                if (l0 < -1e-5f || l1 < -1e-5f || l2 < -1e-5f) continue;
                                worst = std::max(worst, std::fabs(map.at(x0 + x, z0 + z) - (l0 * at[0] + l1 * at[1] + l2 * at[2])));
                            }
                    }
                    EXPECT_NEAR(table, data ? worst : std::max(worst, twist), 1e-3f)
                        << "level " << k << " patch " << p << " side " << side << " outer " << outer << " inner " << inner;
                    ++compared;
                }
    });
    EXPECT_GT(compared, 20000);
}

// The regular grid's tables (measured a batch of patches of one size at a time, or taken from the
// children's) against a direct measure of each patch: against the surface, at every texel of a
// quarter, the larger error of the two triangulations of its grid cell, at least the quarter's
// twist; against the data, both triangulations of every cell clipped to the data's (dataGaps()). Three levels of a tree
// whose last column and row are cut short, so batches of several sizes, full and partial.
TEST_P(ReferenceTablesTest, GridTablesEqualADirectMeasureOfEachPatch) {
    const Heightmap map = bumpyMap(kBumpyWidth, kBumpyHeight);
    const PatchTree tree = PatchTree::build(kBumpyWidth, kBumpyHeight, 12, 3);
    const ErrorBounds e = ErrorBounds::build(tree, map, 16, 2, nullptr, {}, true, GetParam());
    const bool data = GetParam() == ErrorReference::Data;
    // The top level's 48 texels sample every other texel (HeightPyramid.h): 24 lattice cells a side.
    ASSERT_EQ(e.pyramid, (std::vector<int>{0, 0, 1}));
    int compared = 0;
    forEachPatch(tree, [&](int k, int p, int x0, int z0, int pw, int pd) {
        const auto g = static_cast<std::size_t>(tree.patchBase[std::size_t(k)] + p);
        const int level = e.pyramid[std::size_t(k)];
        for (int s = 1; s <= std::min(16, std::max(pw, pd)); ++s) {
            // Grid vertex (i, j), sampled as the evaluation shader does, and the height of the
            // triangle (a, b, c) of grid vertices at texel (x, z). Off the map's lattice every
            // quarter also takes the farthest any vertex lies from the map (PatchBatch.h).
            float departure = 0.0f;
            const auto vertex = [&](int i, int j) {
                const glm::vec2 q(float(pw) * float(i) / float(s), float(pd) * float(j) / float(s));
                const float h = pyramidHeight(map, level, float(x0) + q.x, float(z0) + q.y);
                departure = std::max(departure, std::fabs(h - map.sample(float(x0) + q.x, float(z0) + q.y)));
                return glm::vec3(q.x, h, q.y);
            };
            const auto onTriangle = [](glm::vec3 a, glm::vec3 b, glm::vec3 c, float x, float z) {
                const float area = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
                const float wb = ((x - a.x) * (c.z - a.z) - (c.x - a.x) * (z - a.z)) / area;
                const float wc = ((b.x - a.x) * (z - a.z) - (x - a.x) * (b.z - a.z)) / area;
                return a.y + wb * (b.y - a.y) + wc * (c.y - a.y);
            };
            for (int j = 0; j <= s; ++j)
                for (int i = 0; i <= s; ++i) vertex(i, j);
            std::array<float, 4> worst{departure, departure, departure, departure};
            const auto inQuarter = [&](int q, double x, double z) {
                return (q & 1 ? x >= pw / 2 : x <= pw / 2) && (q & 2 ? z >= pd / 2 : z <= pd / 2);
            };
            if (data) {
                // Both triangulations of every grid cell against the data's mesh, no departure.
                worst = {};
                for (int j = 0; j < s; ++j)
                    for (int i = 0; i < s; ++i) {
                        const std::array<glm::vec3, 4> c{vertex(i, j), vertex(i + 1, j), vertex(i, j + 1), vertex(i + 1, j + 1)};
                        for (const auto& [a, b, d] : {std::array{0, 1, 3}, std::array{0, 3, 2}, std::array{0, 1, 2}, std::array{1, 3, 2}}) {
                            const auto at = [&](int n) { return glm::dvec2(c[std::size_t(n)].x, c[std::size_t(n)].z); };
                            dataGaps(map, x0, z0, pw, pd, {at(a), at(b), at(d)},
                                     {c[std::size_t(a)].y, c[std::size_t(b)].y, c[std::size_t(d)].y}, [&](glm::dvec2 p, double gap) {
                                         for (int q = 0; q < 4; ++q)
                                             if (inQuarter(q, p.x, p.y)) worst[std::size_t(q)] = std::max(worst[std::size_t(q)], float(gap));
                                     });
                        }
                    }
            }
            for (int z = 0; z <= pd && !data; ++z)
                for (int x = 0; x <= pw; ++x) {
                    const float u = float(x) / float(pw) * float(s), v = float(z) / float(pd) * float(s);
                    const int i = std::min(int(u), s - 1), j = std::min(int(v), s - 1);
                    const glm::vec3 v00 = vertex(i, j), v10 = vertex(i + 1, j), v01 = vertex(i, j + 1), v11 = vertex(i + 1, j + 1);
                    const float fu = u - float(i), fv = v - float(j), fx = float(x), fz = float(z);
                    const float a = fu >= fv ? onTriangle(v00, v10, v11, fx, fz) : onTriangle(v00, v11, v01, fx, fz);
                    const float c = fu + fv <= 1.0f ? onTriangle(v00, v10, v01, fx, fz) : onTriangle(v11, v01, v10, fx, fz);
                    const float h = map.at(x0 + x, z0 + z), err = std::max(std::fabs(h - a), std::fabs(h - c));
                    for (int q = 0; q < 4; ++q)
                        if (inQuarter(q, x, z)) worst[std::size_t(q)] = std::max(worst[std::size_t(q)], err);
                }
            for (int q = 0; q < 4; ++q) {
                const int qx = q & 1 ? x0 + pw / 2 : x0, qz = q & 2 ? z0 + pd / 2 : z0;
                const int qw = q & 1 ? pw - pw / 2 : pw / 2, qd = q & 2 ? pd - pd / 2 : pd / 2;
                const float twist = twistOf(map, qx, qz, qw, qd);
                // Tolerance: the direct measure interpolates by barycentric weights, the tables
                // by differences along the cell; against heights up to about 170 m (float
                // spacing 1.5e-5 m) the two round apart by far less than 1e-3 m.
                const float table = e.quarterError[(g * 4 + std::size_t(q)) * 16 + std::size_t(s) - 1];
                const std::string what = "level " + std::to_string(k) + " patch " + std::to_string(p) + " quarter " +
                                         std::to_string(q) + " s " + std::to_string(s);
                // Against the data a base patch at a segment per texel is the data itself.
                const bool itself = data && k == 0 && s == pw && s == pd;
                const float expected = itself ? 0.0f : data ? worst[std::size_t(q)] : std::max(worst[std::size_t(q)], twist);
                EXPECT_NEAR(table, expected, 1e-3f) << what;
                ++compared;
            }
        }
    });
    EXPECT_GT(compared, 5000);
}

// Tables built with exact rings leave out the window bounds on the levels that have rings (only
// the fractional spacings read them there) and measure them on demand, to the same numbers as
// tables built without rings; the terrain does so when a fractional frame asks.
TEST(ErrorBoundsTest, WindowBoundsOnLevelsWithRingsAreMeasuredOnDemand) {
    const int size = 12 * 17 + 3;  // one whole patch of 192 texels, above the levels with rings
    const Heightmap map = bumpyMap(size, size);
    const PatchTree tree = PatchTree::build(size, size, 12, 5);
    const RingPatterns rings = tessera::test::madeUpRings(5, 16);
    const ErrorBounds full = ErrorBounds::build(tree, map, 16, 2);
    ErrorBounds lazy = ErrorBounds::build(tree, map, 16, 2, &rings);
    ASSERT_EQ(full.windowsFrom, 0);
    ASSERT_EQ(lazy.windowsFrom, 4) << "12 to 96 texels have rings";
    ASSERT_EQ(lazy.ringWindowError.size(), full.ringWindowError.size());
    const std::size_t ringed = std::size_t(tree.patchBase[4]) * 16;
    int measured = 0;
    for (std::size_t i = 0; i < full.ringWindowError.size(); ++i) {
        if (i < ringed && !std::isinf(full.ringWindowError[i])) {
            ASSERT_TRUE(std::isinf(lazy.ringWindowError[i])) << i << ": not measured yet";
            ++measured;
        }
        if (i >= ringed) {
            ASSERT_EQ(lazy.ringWindowError[i], full.ringWindowError[i]) << i;
        }
    }
    EXPECT_GT(measured, 1000);
    lazy.addWindows(tree, map, 2);
    EXPECT_EQ(lazy.windowsFrom, 0);
    EXPECT_EQ(lazy.ringWindowError, full.ringWindowError);

    auto terrain = Terrain::create(map, 12, 5, 16).value();
    terrain.addRings(rings);
    const int version = terrain.boundsVersion();
    const LodParams equal{LodPolicy::ErrorBounded, 1.0f, 16.0f, 400.0f, Spacing::Equal, false, 1.2f};
    LodParams fractional = equal;
    fractional.spacing = Spacing::FractionalEven;
    EXPECT_EQ(terrain.errorTables(equal).windowsFrom, 4) << "an equally spaced frame reads no window bound where there are rings";
    EXPECT_EQ(terrain.boundsVersion(), version);
    EXPECT_EQ(terrain.errorTables(fractional).ringWindowError, full.ringWindowError);
    EXPECT_GT(terrain.boundsVersion(), version) << "so that a GPU copy is made again";
}

// A hand-made strip beside the v=0 edge of an 8-texel patch, inner level 8 (the ring a texel in):
// one triangle from the edge's texels 0 and 4 to the ring at texel 2. Its side along the edge is
// the edge's polyline (its table's), not counted; each crossing side spans 2 texels over one
// kink, its hat (1)(1) / 2 = 0.5 per unit of slope change, and bends with the twist by
// w X / 4 = 1 * 2 / 4.
TEST(ErrorBoundsTest, SubTexelCoefficientsOfAStrip) {
    const std::vector<RingTriangle> strip{{{glm::vec2(0.0f, 0.0f), glm::vec2(0.5f, 0.0f), glm::vec2(0.25f, 0.125f)}}};
    const StripCoefficients c = RingPatterns::coefficientsOf(strip, 1, 8, 8);
    EXPECT_FLOAT_EQ(c.bend, 0.5f);
    EXPECT_FLOAT_EQ(c.twist, 0.5f);
    // At inner level 16 the ring lies half a texel in: the same triangle has a vertex off both lines.
    EXPECT_TRUE(std::isinf(RingPatterns::coefficientsOf(strip, 1, 16, 8).bend));
    EXPECT_TRUE(std::isinf(RingPatterns::coefficientsOf({}, 1, 8, 8).twist)) << "no strip captured";
    // Side 0 (u=0) runs along v: the same triangle turned.
    const std::vector<RingTriangle> turned{{{glm::vec2(0.0f, 0.0f), glm::vec2(0.0f, 0.5f), glm::vec2(0.125f, 0.25f)}}};
    const StripCoefficients t = RingPatterns::coefficientsOf(turned, 0, 8, 8);
    EXPECT_FLOAT_EQ(t.bend, 0.5f);
    EXPECT_FLOAT_EQ(t.twist, 0.5f);
}

// The sub-texel tables' per-side roughness against a direct measure: the largest slope change
// along each edge at its inner texels and the largest twist of the texel row beside it.
TEST(ErrorBoundsTest, SubTexelRoughnessEqualsADirectMeasureOfEachSide) {
    const Heightmap map = bumpyMap(4 * 7 + 1, 4 * 5 + 1);
    const PatchTree tree = PatchTree::build(4 * 7 + 1, 4 * 5 + 1, 4, 2);
    const RingPatterns rings = tessera::test::madeUpRings(5, 16);
    const ErrorBounds e = ErrorBounds::build(tree, map, 16, 2, &rings);
    ASSERT_EQ(e.subTexelLevels, 2) << "patches of 4 and 8 texels take a segment per texel at most 16";
    int compared = 0;
    forEachPatch(tree, [&](int k, int p, int x0, int z0, int pw, int pd) {
        for (int side = 0; side < 4; ++side) {
            const bool alongZ = side % 2 == 0;
            const int n = alongZ ? pd : pw;
            const int line = side == 0 ? x0 : side == 1 ? z0 : side == 2 ? x0 + pw : z0 + pd;  // the edge's texel line
            const int row = side < 2 ? line : line - 1;                                          // its cells' low line
            const auto h = [&](int i, int across) { return alongZ ? map.at(across, z0 + i) : map.at(x0 + i, across); };
            float bend = 0.0f, twist = 0.0f;
            for (int i = 1; i < n; ++i) bend = std::max(bend, std::fabs(h(i - 1, line) - 2.0f * h(i, line) + h(i + 1, line)));
            for (int i = 0; i < n; ++i) twist = std::max(twist, std::fabs(h(i, row) + h(i + 1, row + 1) - h(i + 1, row) - h(i, row + 1)));
            const std::size_t at = std::size_t(tree.patchBase[std::size_t(k)] + p) * 8 + std::size_t(side) * 2;
            // Sums of heights up to 160 m taken in another order: an ulp or two of them apart.
            EXPECT_NEAR(e.subTexel[at], bend, 1e-4f) << "level " << k << " patch " << p << " side " << side;
            EXPECT_NEAR(e.subTexel[at + 1], twist, 1e-4f) << "level " << k << " patch " << p << " side " << side;
            ++compared;
        }
    });
    EXPECT_EQ(compared, (7 * 5 + 3 * 2) * 4) << "every side of both levels' drawable patches (8 texels: where all four children are)";
}

// Every drawable patch of a tree, measured at the base and merged above it: its heights are the
// least and largest of its texels, and every texel's normal lies in its cone less the 0.05 rad
// margin kept for the shader's filtered normals. Merged cones may be wider than the patch's own,
// but on these hills (slopes up to 30 degrees, 30 m texels) every level's stay under a
// hemisphere, so that back faces can still be culled; patch bounds alone (culling without
// tables) are the same bounds.
TEST(ErrorBoundsTest, PatchBoundsHoldEveryTexelAtEveryLevel) {
    std::vector<float> v(std::size_t(12 * 16 + 1) * (12 * 8 + 1));
    for (int z = 0; z <= 12 * 8; ++z)
        for (int x = 0; x <= 12 * 16; ++x) v[std::size_t(z) * (12 * 16 + 1) + x] = 150.0f * std::sin(x * 0.11f) * std::cos(z * 0.07f);
    const Heightmap map = Heightmap::fromSamples(12 * 16 + 1, 12 * 8 + 1, std::move(v), squareTexels(1.0, 0.0, 30.0), "hills").value();
    const PatchTree tree = PatchTree::build(map.width(), map.height(), 12, 0);
    ASSERT_GE(tree.levelCount(), 4);
    const ErrorBounds e = ErrorBounds::build(tree, map, 64, 2), bounds = ErrorBounds::buildPatchBounds(tree, map, 2);
    int checked = 0;
    forEachPatch(tree, [&](int k, int p, int x0, int z0, int w, int d) {
        const float* b = &e.patchBounds[static_cast<std::size_t>(tree.patchBase[std::size_t(k)] + p) * 8];
        for (int i = 0; i < 8; ++i) EXPECT_EQ(b[i], bounds.patchBounds[static_cast<std::size_t>(tree.patchBase[std::size_t(k)] + p) * 8 + i]);
        float lo = map.at(x0, z0), hi = lo;
        const glm::vec3 axis(b[2], b[3], b[4]);
        ASSERT_LE(b[5], 1.0f) << "level " << k << " patch " << p;
        const float alpha = std::asin(b[5]) - 0.05f;
        for (int z = z0; z <= z0 + d; ++z)
            for (int x = x0; x <= x0 + w; ++x) {
                lo = std::min(lo, map.at(x, z));
                hi = std::max(hi, map.at(x, z));
                // 1e-4 rad: acos and the normalisations in float.
                EXPECT_LE(std::acos(std::min(1.0f, glm::dot(axis, map.normalAt(x, z)))), alpha + 1e-4f)
                    << "level " << k << " patch " << p << " texel " << x << "," << z;
            }
        EXPECT_EQ(b[0], lo);
        EXPECT_EQ(b[1], hi);
        ++checked;
    });
    EXPECT_GT(checked, 128 + 32 + 8);
}

// Each level's texels are gathered a round at a time (BuildLimits::roundFloats), so that the
// gathers hold a bounded part of the map, not all of it: rounds of a single batch give every
// table, entry for entry, that one round of the whole level gives. Patches of 12 and a tree of 3
// sizes, so every level has several batches and sizes (the shorter patches along the far sides).
TEST(ErrorBoundsTest, TablesDoNotDependOnTheRoundsTheirTexelsAreGatheredIn) {
    const Heightmap map = bumpyMap(kBumpyWidth, kBumpyHeight);
    const PatchTree tree = PatchTree::build(kBumpyWidth, kBumpyHeight, 12, 3);
    const RingPatterns rings = tessera::test::madeUpRings(5, 16);
    const ErrorBounds whole = ErrorBounds::build(tree, map, 16, 2, &rings, {std::numeric_limits<std::size_t>::max()});
    const ErrorBounds single = ErrorBounds::build(tree, map, 16, 2, &rings, {1});
    ASSERT_TRUE(whole.exactRings());
    EXPECT_EQ(single.edgeError, whole.edgeError);
    EXPECT_EQ(single.interiorError, whole.interiorError);
    EXPECT_EQ(single.quarterError, whole.quarterError);
    EXPECT_EQ(single.ringError, whole.ringError);
    EXPECT_EQ(single.ringWindowError, whole.ringWindowError);
    EXPECT_EQ(single.patchBounds, whole.patchBounds);
    EXPECT_EQ(single.subTexel, whole.subTexel);
}

// Past BuildLimits::summedTexels a patch's window bounds add up each window's moments from the
// map instead of reading them from summed-area sums. Both fit the window's plane in double; its
// coefficients go to float for the residuals, as every entry is, so the bounds may differ by a
// few float roundings of the heights (6e-8 of their magnitude each): allowed 1e-6 of the largest
// height. Without rings, so that every level's windows are measured.
TEST(ErrorBoundsTest, WindowBoundsDoNotDependOnWhetherTheMomentsAreSummed) {
    const Heightmap map = bumpyMap(kBumpyWidth, kBumpyHeight);
    const PatchTree tree = PatchTree::build(kBumpyWidth, kBumpyHeight, 12, 3);
    const ErrorBounds summed = ErrorBounds::build(tree, map, 16, 2, nullptr, {.summedTexels = std::numeric_limits<std::size_t>::max()});
    const ErrorBounds added = ErrorBounds::build(tree, map, 16, 2, nullptr, {.summedTexels = 0});
    ASSERT_EQ(added.ringWindowError.size(), summed.ringWindowError.size());
    const float tolerance = 1e-6f * std::max(std::fabs(map.minHeight()), std::fabs(map.maxHeight()));
    int finite = 0;
    float largest = 0.0f;
    for (std::size_t i = 0; i < summed.ringWindowError.size(); ++i) {
        const float a = summed.ringWindowError[i], b = added.ringWindowError[i];
        if (std::isinf(a)) {
            EXPECT_TRUE(std::isinf(b)) << i;
            continue;
        }
        ++finite;
        largest = std::max(largest, a);
        EXPECT_NEAR(b, a, tolerance) << i;
    }
    EXPECT_GT(finite, 1000);
    EXPECT_GT(largest, 1000.0f * tolerance) << "bounds that could tell the two apart";
    EXPECT_EQ(added.interiorError, summed.interiorError);
}

namespace {

// Every table of two builds, entry for entry (bit equality: NaN never occurs, infinities compare).
void expectSameTables(const ErrorBounds& a, const ErrorBounds& b, const std::string& what) {
    EXPECT_EQ(a.edgeError, b.edgeError) << what;
    EXPECT_EQ(a.edgeMinMax, b.edgeMinMax) << what;
    EXPECT_EQ(a.edgeShift, b.edgeShift) << what;
    EXPECT_EQ(a.interiorError, b.interiorError) << what;
    EXPECT_EQ(a.quarterError, b.quarterError) << what;
    EXPECT_EQ(a.quarterMinMax, b.quarterMinMax) << what;
    EXPECT_EQ(a.ringWindowError, b.ringWindowError) << what;
    EXPECT_EQ(a.ringError, b.ringError) << what;
    EXPECT_EQ(a.subTexel, b.subTexel) << what;
    EXPECT_EQ(a.patchBounds, b.patchBounds) << what;
}

bool sameTables(const ErrorBounds& a, const ErrorBounds& b) {
    return a.edgeError == b.edgeError && a.edgeMinMax == b.edgeMinMax && a.edgeShift == b.edgeShift && a.interiorError == b.interiorError &&
           a.quarterError == b.quarterError && a.quarterMinMax == b.quarterMinMax && a.ringWindowError == b.ringWindowError &&
           a.ringError == b.ringError && a.subTexel == b.subTexel && a.patchBounds == b.patchBounds;
}

}  // namespace

// A streamed tile replaces the heights of one rectangle: remeasuring it gives the tables of a build
// on the new map, bit for bit, on every level (rings, windows, sub-texel roughness and patch bounds
// included, both references); a rectangle two texels short of the change does not, so the test
// sees a region that misses what the new heights enter.
TEST_P(ReferenceTablesTest, RemeasuringAChangedRegionEqualsABuildOnTheNewMap) {
    const PatchTree tree = PatchTree::build(kBumpyWidth, kBumpyHeight, 12, 3);
    const RingPatterns rings = tessera::test::madeUpRings(5, 16);
    const Heightmap before = bumpyMap(kBumpyWidth, kBumpyHeight);
    // Not on a patch boundary: texels 50..131 x 30..77 rise by a ridge.
    const TexelRect changed{50, 30, 131, 77};
    const auto inside = [&](int x, int z) { return x >= changed.x0 && x <= changed.x1 && z >= changed.z0 && z <= changed.z1; };
    std::vector<float> raised(before.metres().begin(), before.metres().end());
    for (int z = 0; z < kBumpyHeight; ++z)
        for (int x = 0; x < kBumpyWidth; ++x)
            if (inside(x, z)) raised[std::size_t(z) * kBumpyWidth + x] += 40.0f * std::sin(0.3f * float(x + z));
    const Heightmap after = fromRows(kBumpyWidth, kBumpyHeight, std::move(raised));
    for (const bool exact : {false, true}) {
        const RingPatterns* r = exact ? &rings : nullptr;
        const ErrorBounds target = ErrorBounds::build(tree, after, 16, 2, r, {}, true, GetParam());
        ErrorBounds streamed = ErrorBounds::build(tree, before, 16, 2, r, {}, true, GetParam());
        ASSERT_FALSE(sameTables(streamed, target)) << "the change reaches the tables";
        ErrorBounds missed = streamed;
        EXPECT_GE(streamed.remeasure(tree, after, changed, r, 2), 0.0);
        expectSameTables(streamed, target, exact ? "with exact rings" : "window bounds only");
        missed.remeasure(tree, after, {changed.x0 + 2, changed.z0 + 2, changed.x1 - 2, changed.z1 - 2}, r, 2);
        EXPECT_FALSE(sameTables(missed, target)) << "a region short of the change leaves entries of the old heights";
    }
    ErrorBounds bounds = ErrorBounds::buildPatchBounds(tree, before, 2);
    bounds.remeasure(tree, after, changed, nullptr, 2);
    EXPECT_EQ(bounds.patchBounds, ErrorBounds::buildPatchBounds(tree, after, 2).patchBounds) << "the patch bounds alone";
}
