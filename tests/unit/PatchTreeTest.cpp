// The patch tree and the per-frame selection of its patches: the drawn patches tile the map,
// neighbours stay within one level, and every 2:1 join is read alike by its three patches.
#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "engine/terrain/PatchSelection.h"
#include "tests/unit/LodFixtures.h"

using namespace tessera::terrain;

namespace {

Heightmap ridges(int w, int h) {
    return tessera::test::syntheticMap(
        w, h, [](int x, int z) { return 300.0f * std::sin(x * 0.05f) * std::cos(z * 0.031f) + 20.0f * std::sin(x * 0.9f + z); },
        "ridges");
}

// Flat but for one rough block: error-bounded LOD wants the coarsest patches right beside the
// finest, which only the balancing keeps within one level.
Heightmap roughBlock(int w, int h) {
    return tessera::test::syntheticMap(
        w, h,
        [](int x, int z) { return x >= 260 && x < 300 && z >= 200 && z < 240 ? 100.0f + float((x * 7919 + z * 104729) % 61) : 100.0f; },
        "rough block");
}

// With the view direction, as the renderer gives it.
LodView viewFrom(const glm::vec3& eye, const glm::vec3& target) {
    LodView v = tessera::test::viewFrom(eye, target);
    v.forwardModel = glm::normalize(target - eye);
    return v;
}

// The drawn patch covering each base patch; -1 where none does, -2 where two do.
std::vector<int> coverOf(const PatchTree& tree, const std::vector<PatchNode>& nodes) {
    const PatchGrid& base = tree.levels.front();
    std::vector<int> cover(static_cast<std::size_t>(base.patchCount()), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const int n = 1 << nodes[i].level;
        for (int z = nodes[i].pz * n; z < std::min((nodes[i].pz + 1) * n, base.patchesZ); ++z)
            for (int x = nodes[i].px * n; x < std::min((nodes[i].px + 1) * n, base.patchesX); ++x) {
                int& c = cover[std::size_t(z * base.patchesX + x)];
                c = c == -1 ? int(i) : -2;
            }
    }
    return cover;
}

}  // namespace

TEST(PatchTreeTest, LevelsDoubleAndOnlyWholePatchesAreCompleteAboveTheBase) {
    const PatchTree t = PatchTree::build(1201, 1201, 16, PatchTree::fittingLevels(1201, 1201, 16));
    ASSERT_EQ(t.levelCount(), 7);  // 16 .. 1024 texels: 1024 <= 1200 < 2048
    for (int k = 0; k < t.levelCount(); ++k) EXPECT_EQ(t.levels[std::size_t(k)].patchTexels, 16 << k);
    EXPECT_EQ(t.patchBase[1], 75 * 75);
    // Level 1 has 38 patches a row, the last cut short.
    EXPECT_EQ(t.global(1, 2, 1), 75 * 75 + 38 + 2);
    int complete = 0;
    for (int pz = 0; pz < t.levels[1].patchesZ; ++pz)
        for (int px = 0; px < t.levels[1].patchesX; ++px) complete += t.complete(1, px, pz);
    EXPECT_EQ(complete, 37 * 37);  // 37 * 32 = 1184 <= 1200; the 38th would end at 1216
    EXPECT_TRUE(t.complete(0, 74, 74));
    EXPECT_EQ(PatchTree::fittingLevels(65, 65, 16), 3);  // 16, 32, 64
}

TEST(PatchTreeTest, SelectionTilesTheMapWithNeighboursWithinOneLevelAndConsistentJoins) {
    const PatchTree tree = PatchTree::build(513, 385, 16, PatchTree::fittingLevels(513, 385, 16));
    const PatchGrid& base = tree.levels.front();
    int joins = 0, mixedFrames = 0, beyondRings = 0;
    for (const Heightmap& map : {ridges(513, 385), roughBlock(513, 385)}) {
        const ErrorBounds bounds = ErrorBounds::build(tree, map, 64, 2);
        for (LodPolicy policy : {LodPolicy::Distance, LodPolicy::EdgePixels, LodPolicy::ErrorBounded})
            for (Spacing spacing : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd})
                for (const glm::vec3 eye :
                     {glm::vec3(-500, 900, 2000), glm::vec3(2500, 400, 1900), glm::vec3(2560, 6000, 1920)}) {
                    const float knob = policy == LodPolicy::Distance ? 40.0f : policy == LodPolicy::EdgePixels ? 4.0f : 1.0f;
                    const LodParams p{policy, knob, 64.0f, 400.0f, spacing, false, 1.2f};
                    const LevelPicker picker(tree, map, p, viewFrom(eye, {2560, 0, 1920}), &bounds);
                    const auto nodes = selectPatches(tree, picker);
                    const std::string what = std::string(lodPolicyName(policy)) + " " + std::string(spacingName(spacing)) +
                                             " eye x " + std::to_string(eye.x);
                    const auto cover = coverOf(tree, nodes);
                    ASSERT_EQ(std::count(cover.begin(), cover.end(), -1), 0) << what << ": a base patch nobody draws";
                    ASSERT_EQ(std::count(cover.begin(), cover.end(), -2), 0) << what << ": a base patch drawn twice";
                    int levelsSeen = 0;
                    for (std::size_t i = 0; i < nodes.size(); ++i) {
                        const PatchNode& n = nodes[i];
                        levelsSeen |= 1 << n.level;
                        EXPECT_TRUE(tree.complete(n.level, n.px, n.pz)) << what;
                        if (policy == LodPolicy::ErrorBounded && tree.levels[std::size_t(n.level)].patchTexels > kFullTableTexels) {
                            // Such levels are tabulated up to kSplitLevel (ErrorBounds.h): what is drawn reads no further.
                            ++beyondRings;
                            const QuadLevels l = picker.levels(n);
                            EXPECT_LE(l.inner[0], float(kSplitLevel)) << what;
                            for (int side = 0; side < 4; ++side)
                                if (n.join[std::size_t(side)] == 0) {
                                    EXPECT_LE(l.outer[std::size_t(side)], float(kSplitLevel)) << what;
                                }
                        }
                        if (i > 0) {
                            EXPECT_LE(n.level, nodes[i - 1].level) << what << ": coarse patches are drawn first";
                        }
                        const int s = 1 << n.level;
                        const int x0 = n.px * s, z0 = n.pz * s;
                        const int x1 = std::min(x0 + s, base.patchesX) - 1, z1 = std::min(z0 + s, base.patchesZ) - 1;
                        const int across[4][4] = {{x0 - 1, z0, x0 - 1, z1},
                                                  {x0, z0 - 1, x1, z0 - 1},
                                                  {x1 + 1, z0, x1 + 1, z1},
                                                  {x0, z1 + 1, x1, z1 + 1}};
                        for (int side = 0; side < 4; ++side) {
                            const int* a = across[side];
                            if (a[0] < 0 || a[1] < 0 || a[2] >= base.patchesX || a[3] >= base.patchesZ) {
                                EXPECT_EQ(n.join[std::size_t(side)], 0) << what << ": a join on the map's border";
                                continue;
                            }
                            const PatchNode& first = nodes[std::size_t(cover[std::size_t(a[1] * base.patchesX + a[0])])];
                            const PatchNode& last = nodes[std::size_t(cover[std::size_t(a[3] * base.patchesX + a[2])])];
                            EXPECT_LE(std::abs(first.level - n.level), 1) << what << ": neighbours two levels apart";
                            const int j = n.join[std::size_t(side)], opposite = (side + 2) % 4;
                            if (first.level == n.level) {
                                EXPECT_EQ(j, 0) << what;
                            } else if (first.level == n.level - 1) {
                                // The coarse side: exactly its two fine sides' vertices, and drawable.
                                ++joins;
                                const int f = -first.join[std::size_t(opposite)];
                                EXPECT_EQ(last.join[std::size_t(opposite)], -f) << what;
                                EXPECT_GE(f, 1) << what;
                                EXPECT_EQ(j, spacing == Spacing::FractionalOdd ? 2 * f + 1 : 2 * f) << what;
                                EXPECT_LE(j, levelRange(spacing, 64).last) << what;
                                if (spacing != Spacing::Equal) {
                                    EXPECT_EQ(f % 2, spacing == Spacing::FractionalOdd ? 1 : 0) << what;
                                }
                            } else {
                                EXPECT_LT(j, 0) << what << ": a fine side without its join level";
                            }
                        }
                    }
                    mixedFrames += std::popcount(unsigned(levelsSeen)) >= 3;
                }
    }
    EXPECT_GT(joins, 100);
    EXPECT_GT(beyondRings, 0) << "error-bounded patches of more than kFullTableTexels";
    // 27 of the 54 frames when written: the checks above must see deep trees, not just 2:1 grids.
    EXPECT_GE(mixedFrames, 10) << "frames with three or more patch sizes";
}

TEST(PatchTreeTest, UniformLodAndOneLevelTreesDrawTheBaseGrid) {
    const Heightmap map = ridges(129, 129);
    const PatchTree tree = PatchTree::build(129, 129, 16, 3);
    const LodParams p{LodPolicy::Uniform, 4.0f, 64.0f, 400.0f, Spacing::Equal, false, 1.2f};
    const auto nodes = selectPatches(tree, LevelPicker(tree, map, p, viewFrom({600, 3000, 600}, {640, 0, 640}), nullptr));
    EXPECT_EQ(nodes.size(), 64u);
    EXPECT_TRUE(std::all_of(nodes.begin(), nodes.end(), [](const PatchNode& n) { return n.level == 0; }));
    // Distance LOD from far away draws the four coarsest patches alone.
    const LodParams far{LodPolicy::Distance, 8.0f, 64.0f, 400.0f, Spacing::Equal, false, 1.2f};
    const auto coarse = selectPatches(tree, LevelPicker(tree, map, far, viewFrom({600, 30000, 600}, {640, 0, 640}), nullptr));
    ASSERT_EQ(coarse.size(), 4u);
    EXPECT_TRUE(std::all_of(coarse.begin(), coarse.end(), [](const PatchNode& n) { return n.level == 2; }));
}

// With exact rings (made-up patterns), patches over kFullTableTexels are tabulated up to
// kSplitLevel only: the selection splits any whose joins leave no inner level within that meeting
// the target, so no drawn patch takes the unverified fall-back.
TEST(PatchTreeTest, DrawnPatchesOverTheFullTablesKeepAVerifiedInnerLevel) {
    const PatchTree tree = PatchTree::build(385, 385, 12, PatchTree::fittingLevels(385, 385, 12));
    ASSERT_EQ(tree.levels.back().patchTexels, 384);
    const RingPatterns rings = tessera::test::madeUpRings(24, 64);
    int checked = 0;
    for (const Heightmap& map : {ridges(385, 385), roughBlock(385, 385)}) {
        const ErrorBounds bounds = ErrorBounds::build(tree, map, 64, 2, &rings);
        ASSERT_TRUE(bounds.exactRings(3)) << "96 texels";
        for (const float knob : {0.5f, 1.0f, 2.0f})
            for (const glm::vec3 eye : {glm::vec3(-500, 900, 2000), glm::vec3(1900, 300, 1900), glm::vec3(1920, 6000, 1920)}) {
                const LodParams p{LodPolicy::ErrorBounded, knob, 64.0f, 400.0f, Spacing::Equal, false, 1.2f};
                const LevelPicker picker(tree, map, p, viewFrom(eye, {1920, 0, 1920}), &bounds);
                for (const PatchNode& n : selectPatches(tree, picker)) {
                    if (tree.levels[std::size_t(n.level)].patchTexels <= kFullTableTexels) continue;
                    ++checked;
                    EXPECT_LE(picker.levels(n).inner[0], float(kSplitLevel))
                        << map.name() << " knob " << knob << " eye x " << eye.x << " patch " << n.level << "/" << n.px << "," << n.pz;
                }
            }
    }
    EXPECT_GT(checked, 20);
    // Such a patch on a flat map, the coarse side of a join whose fine sides take 30 segments:
    // no inner level up to kSplitLevel joins 60 on one side to 1 on the others.
    const Heightmap flat = tessera::test::syntheticMap(385, 385, [](int, int) { return 5.0f; }, "flat");
    const ErrorBounds bounds = ErrorBounds::build(tree, flat, 64, 2, &rings);
    const LodParams p{LodPolicy::ErrorBounded, 1.0f, 64.0f, 400.0f, Spacing::Equal, false, 1.2f};
    const LevelPicker picker(tree, flat, p, viewFrom({1920, 6000, 1920}, {1920, 0, 1920}), &bounds);
    const PatchNode alone{3, 1, 1, {0, 0, 0, 0}}, joined{3, 1, 1, {0, 0, 60, 0}};
    EXPECT_FALSE(picker.unverified(alone));
    EXPECT_GT(picker.levels(joined).inner[0], float(kSplitLevel));
    EXPECT_TRUE(picker.unverified(joined));
}

// 169 texels leave cut-short patches above the base, which are never drawn: the side facing one is
// always a join to finer patches. On a flat map seen from far away every whole patch needs one
// segment, so error-bounded LOD must draw the coarsest cover there is, as distance LOD does, and
// not refine the whole patches beside the cut-short ones on their account.
TEST(PatchTreeTest, CutShortPatchesDoNotRefineTheirNeighbours) {
    const Heightmap map = tessera::test::syntheticMap(169, 169, [](int, int) { return 50.0f; }, "flat");
    const PatchTree tree = PatchTree::build(169, 169, 16, 3);
    const ErrorBounds bounds = ErrorBounds::build(tree, map, 64, 1);
    const LodView view = viewFrom({800, 40000, 800}, {840, 0, 840});
    const LodParams bounded{LodPolicy::ErrorBounded, 1.0f, 64.0f, 400.0f, Spacing::Equal, false, 1.2f};
    const LodParams distance{LodPolicy::Distance, 8.0f, 64.0f, 400.0f, Spacing::Equal, false, 1.2f};
    const auto expected = selectPatches(tree, LevelPicker(tree, map, distance, view, nullptr));
    const auto nodes = selectPatches(tree, LevelPicker(tree, map, bounded, view, &bounds));
    // 169 = 10 whole base patches and a cut one: 2 x 2 of 64 texels, then 32s and 16s along the cut.
    const auto atLevel = [](const std::vector<PatchNode>& n, int level) {
        return std::count_if(n.begin(), n.end(), [&](const PatchNode& p) { return p.level == level; });
    };
    ASSERT_EQ(atLevel(expected, 2), 4);
    for (int level = 0; level < 3; ++level) EXPECT_EQ(atLevel(nodes, level), atLevel(expected, level)) << "patches of level " << level;
    EXPECT_TRUE(nodes == expected) << "the same patches, joins and order";
}

// A culled patch draws nothing, so it asks nothing of a join: a rough coarse patch behind the
// camera leaves the flat fine patches in front of it at one segment along their side.
TEST(PatchTreeTest, ACulledCoarsePatchAsksNothingOfItsJoin) {
    const Heightmap map = tessera::test::syntheticMap(
        129, 129, [](int x, int z) { return x < 32 ? 40.0f * float((x * 7919 + z * 104729) % 13) : 0.0f; }, "rough west");
    const PatchTree tree = PatchTree::build(129, 129, 16, 2);
    const ErrorBounds bounds = ErrorBounds::build(tree, map, 64, 1);
    for (const bool cull : {false, true}) {
        const LodParams p{LodPolicy::ErrorBounded, 1.0f, 64.0f, 400.0f, Spacing::Equal, cull, 1.2f};
        // At x = 350 m looking east: the coarse patch over x < 320 m lies behind the camera.
        const LevelPicker picker(tree, map, p, viewFrom({350, 60, 640}, {1200, 0, 640}), &bounds);
        const PatchNode coarse{1, 0, 2, {0, 0, 0, 0}};
        if (cull) {
            ASSERT_TRUE(picker.culled(1, 0, 2));
            ASSERT_FALSE(picker.culled(0, 2, 4));
            EXPECT_EQ(picker.fineJoinLevel(coarse, 2), 1);
        } else {
            EXPECT_GT(picker.fineJoinLevel(coarse, 2), 4) << "the rough patch's own interior, when it is drawn";
        }
    }
}
