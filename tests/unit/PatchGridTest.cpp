// Patch grid layout: counts, border patches, shared corners.
#include <gtest/gtest.h>

#include "engine/terrain/PatchGrid.h"

using tessera::terrain::PatchGrid;

TEST(PatchGridTest, PowerOfTwoPlusOneMapTilesExactly) {
    const PatchGrid g = PatchGrid::build(257, 257, 64);
    EXPECT_EQ(g.patchesX, 4);
    EXPECT_EQ(g.patchesZ, 4);
    ASSERT_EQ(g.corners.size(), 64u);
    EXPECT_EQ(g.corners[0], glm::vec2(0, 0));
    EXPECT_EQ(g.corners[2], glm::vec2(64, 64));
    EXPECT_EQ(g.corners.back(), glm::vec2(192, 256));
}

TEST(PatchGridTest, BorderPatchesAreCutShortAtTheMapEdge) {
    const PatchGrid g = PatchGrid::build(100, 70, 64);
    EXPECT_EQ(g.patchesX, 2);
    EXPECT_EQ(g.patchesZ, 2);
    // Last patch: x 64..99, z 64..69.
    EXPECT_EQ(g.corners[3 * 4 + 2], glm::vec2(99, 69));
}

TEST(PatchGridTest, NeighboursShareEdgeCornersExactly) {
    const PatchGrid g = PatchGrid::build(129, 129, 32);
    // Patch 0's u=1 edge (corners 1, 2) is patch 1's u=0 edge (corners 0, 3).
    EXPECT_EQ(g.corners[1], g.corners[4 + 0]);
    EXPECT_EQ(g.corners[2], g.corners[4 + 3]);
    // Patch 0's v=1 edge (corners 3, 2) is the patch below's v=0 edge (corners 0, 1).
    const std::size_t below = static_cast<std::size_t>(g.patchesX) * 4;
    EXPECT_EQ(g.corners[3], g.corners[below + 0]);
    EXPECT_EQ(g.corners[2], g.corners[below + 1]);
}

TEST(PatchGridTest, TwoByTwoMapIsOnePatch) {
    const PatchGrid g = PatchGrid::build(2, 2, 64);
    EXPECT_EQ(g.patchCount(), 1);
    EXPECT_EQ(g.corners[2], glm::vec2(1, 1));
}
