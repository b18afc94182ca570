// A quadtree of patch sizes over one map: level k is a PatchGrid of basePatchTexels << k texels,
// so the four patches under a level-k patch are level k-1's (2px..2px+1, 2pz..2pz+1). Above the
// base level only patches wholly inside the map are drawn (complete()), so a coarse patch's side
// is always exactly two finer sides long and the 2:1 joins between sizes stay equal-segmented.
#pragma once

#include <array>
#include <vector>

#include "engine/terrain/PatchGrid.h"

namespace tessera::terrain {

/// At most this many levels (the control shader's level table has this many rows).
inline constexpr int kMaxPatchLevels = 8;

/// The base patch side every command defaults to, with as many levels as fit the map: 12 texels,
/// up to 5.3 segments per texel at level 64. Against 16, error-bounded LOD draws 9-49% fewer
/// triangles at the benchmark's 1 px on four of the six real-map runs (St Helens low: 9,761 ->
/// 5,023) and the same on the other two; 8 texels saves triangles too but loses more time to the
/// extra patches than it gains (Everest's low flight: 15.4 ms against distance LOD's 12.1).
inline constexpr int kDefaultPatchTexels = 12;

/// A patch above the base is split while its highest level exceeds this (PatchSelection), so
/// coarse patches keep room for the levels their finer neighbours ask of the joins.
inline constexpr int kSplitLevel = 16;

/// A drawn patch: its level and place in the tree, and how each side (GL outer order: [0] u=0,
/// [1] v=0, [2] u=1, [3] v=1) meets its neighbour: 0 where the neighbour has the same size or
/// there is none; n > 0 where this is the coarse side of a 2:1 join, drawn with outer level n;
/// -f where it is one of the two fine sides, each drawn with outer level f. The coarse side's
/// vertices are exactly the two fine sides' (n = 2f, or 2f + 1 under fractional odd spacing,
/// whose middle segment the evaluation shader folds to nothing).
struct PatchNode {
    int level = 0, px = 0, pz = 0;
    std::array<int, 4> join{0, 0, 0, 0};

    bool operator==(const PatchNode&) const = default;
};

/// The two patches one level finer across `side` of patch (px, pz), as {x, z} pairs in their level.
inline std::array<std::array<int, 2>, 2> finerAcross(int px, int pz, int side) {
    const int x = px * 2, z = pz * 2;
    switch (side) {
        case 0: return {{{x - 1, z}, {x - 1, z + 1}}};
        case 1: return {{{x, z - 1}, {x + 1, z - 1}}};
        case 2: return {{{x + 2, z}, {x + 2, z + 1}}};
        default: return {{{x, z + 2}, {x + 1, z + 2}}};
    }
}

struct PatchTree {
    std::vector<PatchGrid> levels;
    std::vector<int> patchBase;  // index of each level's first patch among all levels' patches

    int levelCount() const { return static_cast<int>(levels.size()); }
    int basePatchTexels() const { return levels.front().patchTexels; }
    int patchCount() const { return patchBase.back() + levels.back().patchCount(); }
    int global(int level, int px, int pz) const { return patchBase[std::size_t(level)] + pz * levels[std::size_t(level)].patchesX + px; }
    /// Level 0 always; above it, whether the patch lies wholly inside the map (none is cut short).
    bool complete(int level, int px, int pz) const;

    /// `levelCount` levels over a width x height map (1: the fixed grid; 0: fittingLevels()).
    static PatchTree build(int width, int height, int basePatchTexels, int levelCount);
    /// The most levels whose largest patch still fits inside the map, up to kMaxPatchLevels.
    static int fittingLevels(int width, int height, int basePatchTexels);

private:
    int mWidth = 0, mHeight = 0;
};

}  // namespace tessera::terrain
