// Patch selection over the tree.
#include "engine/terrain/PatchSelection.h"

#include <algorithm>
#include <cstdint>

#include "engine/terrain/PrimitiveCount.h"

namespace tessera::terrain {
namespace {

// The selection as the level covering each base patch, so any side's neighbours are a lookup.
class Cover {
public:
    explicit Cover(const PatchTree& tree) : mBase(tree.levels.front()), mLevel(static_cast<std::size_t>(mBase.patchCount()), -1) {}

    void set(int level, int px, int pz) {
        const int n = 1 << level;
        for (int z = pz * n; z < std::min((pz + 1) * n, mBase.patchesZ); ++z)
            for (int x = px * n; x < std::min((px + 1) * n, mBase.patchesX); ++x)
                mLevel[static_cast<std::size_t>(z * mBase.patchesX + x)] = std::int8_t(level);
    }
    /// The levels across `side` of a patch: the finest and the coarsest, or -1 at the map's border.
    std::pair<int, int> across(int level, int px, int pz, int side) const {
        const int n = 1 << level;
        int x0 = px * n, z0 = pz * n, x1 = std::min((px + 1) * n, mBase.patchesX) - 1, z1 = std::min((pz + 1) * n, mBase.patchesZ) - 1;
        if (side == 0) x0 = x1 = px * n - 1;
        if (side == 1) z0 = z1 = pz * n - 1;
        if (side == 2) x0 = x1 = (px + 1) * n;
        if (side == 3) z0 = z1 = (pz + 1) * n;
        if (x0 < 0 || z0 < 0 || x0 >= mBase.patchesX || z0 >= mBase.patchesZ) return {-1, -1};
        int lo = kMaxPatchLevels, hi = -1;
        for (int z = z0; z <= z1; ++z)
            for (int x = x0; x <= x1; ++x) {
                const int l = mLevel[static_cast<std::size_t>(z * mBase.patchesX + x)];
                lo = std::min(lo, l), hi = std::max(hi, l);
            }
        return {lo, hi};
    }

private:
    const PatchGrid& mBase;
    std::vector<std::int8_t> mLevel;
};

// The triangles each patch costs with same-size neighbours all round, found once per frame; -1
// where its levels exceed kSplitLevel.
class Costs {
public:
    Costs(const PatchTree& tree, const LevelPicker& picker)
        : mTree(tree), mPicker(picker), mCost(static_cast<std::size_t>(tree.patchCount()), kUnknown) {}

    std::int64_t operator()(int level, int px, int pz) {
        std::int64_t& c = mCost[std::size_t(mTree.global(level, px, pz))];
        if (c == kUnknown) {
            const QuadLevels l = mPicker.levels({level, px, pz, {0, 0, 0, 0}});
            const LodParams& p = mPicker.params();
            const float highest = std::max({l.outer[0], l.outer[1], l.outer[2], l.outer[3], l.inner[0], l.inner[1]});
            c = highest <= float(kSplitLevel) ? predictQuadTriangles(l, p.spacing, static_cast<int>(p.maxLevel)) : -1;
        }
        return c;
    }

private:
    static constexpr std::int64_t kUnknown = -2;
    const PatchTree& mTree;
    const LevelPicker& mPicker;
    std::vector<std::int64_t> mCost;
};

constexpr std::int64_t kFewestQuadTriangles = 2;

// What drawing a patch costs beyond its triangles, in triangles: on llvmpipe a patch takes about
// 2 us whatever its levels. Counting it lets the far field, where patches draw a few triangles
// each, merge into larger ones (Everest's overview under error-bounded at a 2.07 px knob: 319 ->
// 220 patches for the same triangles, 2,093 -> 2,089; wall 3.9-4.4 -> 3.4 ms a frame).
constexpr std::int64_t kPatchCost = 4;

// Whether a level-1 patch covers base patches that may not be drawn (selectPatches()'s coarse).
bool overCoarse(const PatchTree& tree, const std::vector<char>* coarse, const PatchNode& n) {
    if (!coarse || n.level != 1) return false;
    const PatchGrid& base = tree.levels.front();
    for (int i = 0; i < 4; ++i) {
        const int x = n.px * 2 + (i & 1), z = n.pz * 2 + (i >> 1);
        if (x < base.patchesX && z < base.patchesZ && (*coarse)[std::size_t(z * base.patchesX + x)]) return true;
    }
    return false;
}

// A patch is kept when it costs no more than its four children would, each drawn itself, a
// drawn patch counting kPatchCost more triangles, or when its children may not be drawn.
bool keep(const PatchTree& tree, const LevelPicker& picker, Costs& costs, int level, int px, int pz, const std::vector<char>* coarse) {
    if (level == 0) return true;
    if (!tree.complete(level, px, pz)) return false;
    if (overCoarse(tree, coarse, {level, px, pz, {0, 0, 0, 0}})) return true;
    if (picker.culled(level, px, pz)) return true;
    const std::int64_t own = costs(level, px, pz);
    if (own < 0) return false;
    std::int64_t drawn = 0;
    for (int i = 0; i < 4; ++i) drawn += !picker.culled(level - 1, px * 2 + (i & 1), pz * 2 + (i >> 1));
    const std::int64_t overhead = (drawn - 1) * kPatchCost;  // the children's patches beyond this one's
    // A child drawn at all draws at least the two triangles of a quad at level 1: when that
    // already costs as much, the children's levels need not be asked.
    if (own <= drawn * kFewestQuadTriangles + overhead) return true;
    std::int64_t children = overhead;
    for (int i = 0; i < 4; ++i) {
        const std::int64_t c = costs(level - 1, px * 2 + (i & 1), pz * 2 + (i >> 1));
        children += c < 0 ? own + 1 : c;  // a child past the split level refines further: no cheaper
    }
    return own <= children;
}

void visit(const PatchTree& tree, const LevelPicker& picker, Costs& costs, int level, int px, int pz, const std::vector<char>* coarse,
           std::vector<PatchNode>& out) {
    if (keep(tree, picker, costs, level, px, pz, coarse)) {
        out.push_back({level, px, pz, {0, 0, 0, 0}});
        return;
    }
    const PatchGrid& below = tree.levels[std::size_t(level - 1)];
    for (int z = pz * 2; z < std::min(pz * 2 + 2, below.patchesZ); ++z)
        for (int x = px * 2; x < std::min(px * 2 + 2, below.patchesX); ++x) visit(tree, picker, costs, level - 1, x, z, coarse, out);
}

void split(const PatchNode& n, std::vector<PatchNode>& out) {
    for (int i = 0; i < 4; ++i) out.push_back({n.level - 1, n.px * 2 + (i & 1), n.pz * 2 + (i >> 1), {0, 0, 0, 0}});
}

// Split until every neighbour is within one level and every join's fine level is drawable,
// choosing each join's coarse side. Nodes only ever split (complete patches have complete
// children), so this ends.
void balance(const PatchTree& tree, const LevelPicker& picker, const std::vector<char>* coarse, std::vector<PatchNode>& nodes) {
    for (bool changed = true; changed;) {
        changed = false;
        Cover cover(tree);
        for (const PatchNode& n : nodes) cover.set(n.level, n.px, n.pz);
        std::vector<PatchNode> next;
        next.reserve(nodes.size());
        for (PatchNode& n : nodes) {
            bool splitIt = false;
            for (int side = 0; side < 4 && !splitIt; ++side) {
                const auto [finest, coarsest] = cover.across(n.level, n.px, n.pz, side);
                n.join[std::size_t(side)] = 0;
                if (finest < 0 || finest == n.level) continue;
                if (finest < n.level - 1) {
                    splitIt = true;
                } else if (finest == n.level - 1) {
                    int f = picker.fineJoinLevel(n, side);
                    splitIt = f > picker.maxJoinLevel() || coarsest != finest;
                    // Over coarse base patches the neighbours across a side are one level-1 patch's
                    // two children, so only the join's level can call for a split.
                    if (splitIt && overCoarse(tree, coarse, n)) f = std::min(f, picker.maxJoinLevel()), splitIt = false;
                    n.join[std::size_t(side)] = picker.coarseJoinLevel(f);
                }
            }
            if (splitIt) {
                split(n, next);
                changed = true;
            } else {
                next.push_back(n);
            }
        }
        nodes = std::move(next);
    }
}

// The fine sides of each join read the coarse side's choice.
void shareJoins(const PatchTree& tree, const LevelPicker& picker, std::vector<PatchNode>& nodes) {
    std::vector<int> at(static_cast<std::size_t>(tree.patchCount()), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i) at[std::size_t(tree.global(nodes[i].level, nodes[i].px, nodes[i].pz))] = int(i);
    for (const PatchNode& n : nodes)
        for (int side = 0; side < 4; ++side) {
            const int c = n.join[std::size_t(side)];
            if (c <= 0) continue;
            const int f = picker.params().spacing == Spacing::FractionalOdd ? (c - 1) / 2 : c / 2;
            for (const auto& [x, z] : finerAcross(n.px, n.pz, side))
                nodes[std::size_t(at[std::size_t(tree.global(n.level - 1, x, z))])].join[std::size_t((side + 2) % 4)] = -f;
        }
}

}  // namespace

std::vector<PatchNode> basePatches(const PatchTree& tree) {
    const PatchGrid& base = tree.levels.front();
    std::vector<PatchNode> nodes;
    nodes.reserve(static_cast<std::size_t>(base.patchCount()));
    for (int pz = 0; pz < base.patchesZ; ++pz)
        for (int px = 0; px < base.patchesX; ++px) nodes.push_back({0, px, pz, {0, 0, 0, 0}});
    return nodes;
}

std::vector<PatchNode> selectPatches(const PatchTree& tree, const LevelPicker& picker, const std::vector<char>* coarse) {
    if (tree.levelCount() == 1 || picker.params().policy == LodPolicy::Uniform) return basePatches(tree);
    const int top = tree.levelCount() - 1;
    std::vector<PatchNode> nodes;
    Costs costs(tree, picker);
    for (int pz = 0; pz < tree.levels[std::size_t(top)].patchesZ; ++pz)
        for (int px = 0; px < tree.levels[std::size_t(top)].patchesX; ++px) visit(tree, picker, costs, top, px, pz, coarse, nodes);
    // Each pass may split patches whose joins leave them unverified; the joins are then chosen again.
    for (bool changed = true; changed;) {
        balance(tree, picker, coarse, nodes);
        shareJoins(tree, picker, nodes);
        std::vector<PatchNode> next;
        changed = false;
        for (const PatchNode& n : nodes) {
            if (picker.unverified(n) && !overCoarse(tree, coarse, n)) {
                split(n, next);
                changed = true;
            } else {
                next.push_back(n);
            }
        }
        nodes = std::move(next);
    }
    std::stable_sort(nodes.begin(), nodes.end(), [](const PatchNode& a, const PatchNode& b) {
        return a.level != b.level ? a.level > b.level : a.pz != b.pz ? a.pz < b.pz : a.px < b.px;
    });
    return nodes;
}

}  // namespace tessera::terrain
