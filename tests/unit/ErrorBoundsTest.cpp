// Error tables: exact on hand-made profiles, monotone to zero at full resolution, shared edges once.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/terrain/ErrorBounds.h"

using namespace tessera::terrain;

namespace {

Heightmap fromRows(int w, int h, std::vector<float> v) { return Heightmap::fromSamples(w, h, std::move(v), {}, "t").value(); }

}  // namespace

TEST(ErrorBoundsTest, ASpikeIsMissedByOneSegmentAndCaughtByTwo) {
    // 3x3 texels with a 10 m spike in the middle of the top edge.
    const Heightmap map = fromRows(3, 3, {0, 10, 0, 0, 0, 0, 0, 0, 0});
    const PatchGrid grid = PatchGrid::build(3, 3, 2);
    const ErrorBounds e = ErrorBounds::build(grid, map, 4, 1);
    const int top = e.edges.alongX(0, 0);
    EXPECT_FLOAT_EQ(e.edge(top, 1), 10.0f);
    EXPECT_FLOAT_EQ(e.edge(top, 2), 0.0f);
    // Three segments put vertices at 2/3 and 4/3 texels: heights 6.67 there, so the spike is 3.33 off.
    EXPECT_NEAR(e.edge(top, 3), 10.0f - 20.0f / 3.0f, 1e-5f);
    EXPECT_FLOAT_EQ(e.edgeMinMax[static_cast<std::size_t>(top) * 2 + 1], 10.0f);
    // One segment: the grid misses the spike by 10 m and the ring bound is looser still.
    EXPECT_GE(e.interior(0, 1), 10.0f);
    EXPECT_FLOAT_EQ(e.interior(0, 2), 0.0f);
    EXPECT_FLOAT_EQ(e.patchBounds[1], 10.0f);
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
    const ErrorBounds e = ErrorBounds::build(PatchGrid::build(9, 9, 8), fromRows(9, 9, v), 8, 1);
    EXPECT_GE(e.interior(0, 2), 10.0f);
    // One segment per texel leaves no ring to bound: the floor is exact.
    EXPECT_EQ(e.interior(0, 8), 0.0f);
    // A sloped plane has no ring error at any level.
    std::vector<float> plane(81);
    for (int z = 0; z < 9; ++z)
        for (int x = 0; x < 9; ++x) plane[static_cast<std::size_t>(z) * 9 + x] = 3.0f * x - 2.0f * z;
    const ErrorBounds p = ErrorBounds::build(PatchGrid::build(9, 9, 8), fromRows(9, 9, plane), 8, 1);
    for (int s = 1; s <= 8; ++s) EXPECT_NEAR(p.interior(0, s), 0.0f, 1e-4f) << s;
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
    const PatchGrid grid = PatchGrid::build(17, 17, 16);
    const ErrorBounds e = ErrorBounds::build(grid, noisy, 64, 2);
    for (int id = 0; id < e.edges.count(); ++id) {
        EXPECT_GT(e.edge(id, 1), 0.0f);
        EXPECT_EQ(e.edge(id, 16), 0.0f);
    }
    EXPECT_EQ(e.interior(0, 16), 0.0f);
    EXPECT_GE(e.buildMs, 0.0);
    const ErrorBounds flat = ErrorBounds::build(grid, fromRows(17, 17, std::vector<float>(17 * 17, 5.0f)), 64, 1);
    for (float x : flat.edgeError) EXPECT_EQ(x, 0.0f);
    for (float x : flat.interiorError) EXPECT_EQ(x, 0.0f);
    EXPECT_EQ(flat.patchBounds[5], std::sin(0.05f));  // a flat patch's normals: the cone's margin only
}
