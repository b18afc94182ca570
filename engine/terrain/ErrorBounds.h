// Geometric error bounds for the error-bounded LOD policy and the culling bounds of every patch:
// for each patch edge and patch interior and each segment count 1..max, the largest vertical
// distance between the surface that count produces and the full-resolution heightmap; and for
// the transition rings beside each edge, either the exact error of the driver's own stitching
// (RingPatterns, per outer and inner level) or, without it, a looser window bound per level.
// Vertices are measured at the heights the evaluation shader gives them: above the base, from
// the level of the height pyramid their tree level samples (HeightPyramid.h).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/core/HugePages.h"
#include "engine/terrain/ErrorReference.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchTree.h"
#include "engine/terrain/RingPatterns.h"

namespace tessera::terrain {

/// Edge numbering shared by the CPU and the control shader: first the edges along x (patchesX per
/// row, patchesZ + 1 rows), then the edges along z (patchesX + 1 per row, patchesZ rows).
struct EdgeIds {
    int alongX(int px, int pz) const { return pz * patchesX + px; }
    int alongZ(int px, int pz) const { return patchesX * (patchesZ + 1) + pz * (patchesX + 1) + px; }
    int count() const { return patchesX * (patchesZ + 1) + (patchesX + 1) * patchesZ; }
    /// Edge of each GL outer level of patch (px, pz): [0] u=0, [1] v=0, [2] u=1, [3] v=1.
    std::array<int, 4> ofPatch(int px, int pz) const {
        return {alongZ(px, pz), alongX(px, pz), alongZ(px + 1, pz), alongX(px, pz + 1)};
    }
    int patchesX = 0, patchesZ = 0;
};

/// Every table holds all levels of a PatchTree, level after level: a patch's row is its
/// PatchTree::global() index, an edge's its level's edgeBase plus its EdgeIds number. Levels above
/// the base whose patches are larger than kFullTableTexels are measured up to kSplitLevel segments
/// (and their rings up to that inner level), +infinity past it: the selection splits such a patch
/// when any of its levels exceeds that, so its drawn patches hardly ever read further.
inline constexpr int kFullTableTexels = 64;

/// Patches of up to this many texels get exact transition rings. 96 lets the far field of a
/// 12-texel tree merge into larger patches: at 64, error-bounded drew about 630 patches on
/// Everest's overview (nearly all of 48 texels) against distance LOD's 140, because the window
/// bound asks larger patches for more than kSplitLevel segments; at 96 it draws about 220. 192
/// drew 170, but its stencils take some 150 MB and 0.2 s more to build.
inline constexpr int kExactRingTexels = 96;

/// The tree levels from the base up whose patches are at most kExactRingTexels: those whose
/// transition rings are tabulated exactly (ErrorBounds::ringLevels).
int exactRingLevels(const PatchTree& tree);
/// The most segments level k of `tree` is measured for (kFullTableTexels).
int measuredSegments(const PatchTree& tree, int level, int maxSegments);
/// The inner levels whose rings level k of `tree` tabulates, of the maxInner captured: up to its
/// patch side less one (from there on no texel lies inside a strip: ErrorBounds::subTexel) and
/// measuredSegments().
int ringInnerLevels(const PatchTree& tree, int level, int maxInner);

/// The tree levels from the base up whose patches can take sub-texel joins (ErrorBounds::subTexel):
/// those with exact rings whose patches of n texels take n segments.
int subTexelLevels(const PatchTree& tree, int maxSegments);
/// The (outer, inner) pairs the sub-texel joins of those levels read: inner n beside every other
/// outer level, inner a n (a > 1) beside outer b n (b >= 1, b != a); all at most maxSegments.
std::vector<std::array<int, 2>> subTexelJoins(const PatchTree& tree, int maxSegments);
/// The floats ErrorBounds::subTexel holds for `tree`.
std::int64_t subTexelFloats(const PatchTree& tree, int maxSegments);

/// What building the error tables may hold at once besides them; neither limit changes what they
/// bound, only how the work is cut up.
struct BuildLimits {
    /// The texels the measures gather at once, a round of a level's patches at a time (or one
    /// batch of patches, if larger). Gathered whole, a level of 64-texel patches held 1.03 times
    /// the map (1.16 GB on 16,801^2) on top of the tables; a round of 64 MiB still holds about 240
    /// batches of such patches to share out. Changes no entry.
    std::size_t roundFloats = (std::size_t(64) << 20) / sizeof(float);
    /// The largest patch, in texels, whose window bounds read summed-area moments (24 bytes a
    /// texel: 1.6 GB for one patch of 8,192 texels a side); larger ones add up each window's
    /// moments from the map. Either gives a plane whose residuals bound the window; the planes
    /// differ by rounding.
    std::size_t summedTexels = (std::size_t(64) << 20) / (3 * sizeof(double));
};

/// Tree levels [from, to).
struct TreeLevels {
    int from = 0, to = std::numeric_limits<int>::max();
};

struct ErrorBounds {
    /// Tens of megabytes on a large tree: on huge pages (core::HugeVector).
    using Table = core::HugeVector<float>;
    int maxSegments = 0;
    /// What every entry is measured against. Against the data, counts finer than a segment per
    /// texel are not candidates (+infinity), a base patch's interior at a segment per texel is 0
    /// (it is the data's own mesh), and the grid and rings bound the gap between the two meshes
    /// everywhere, not at texels only (measureGrid(), TriangleStencils), with no twist floor.
    ErrorReference reference = ErrorReference::Data;
    std::vector<EdgeIds> edges;  // per level
    std::vector<int> edgeBase;   // per level: the index of its first edge
    Table edgeError;      // [edge * maxSegments + s - 1], metres
    Table edgeMinMax;     // [edge * 2 + 0/1], heights along the edge
    /// The pyramid level each tree level's vertices sample (pyramidLevels()): edges, grids and
    /// windows are measured at the heights the shader takes there.
    std::vector<int> pyramid;
    /// [edge]: how far the vertices along the edge move where its patch is a fine side of a 2:1
    /// join, which samples the coarser level's pyramid (the coarse side's heights): the largest
    /// |coarser level - own level| on its texels, both linear between them along it. The policy
    /// adds it to that side's edge and ring errors; 0 where both levels sample the same.
    Table edgeShift;
    /// [patch * maxSegments + s - 1], s segments along u and v: the regular grid's error and the
    /// twist between texels; +infinity for counts finer than one segment per texel that do not
    /// put a vertex on every texel (not candidates: their error is not measured).
    Table interiorError;
    /// [(patch * 4 + quarter) * maxSegments + s - 1]: interiorError within each quarter of the
    /// patch ([0] the low-x low-z quarter, [1] high x, [2] high z, [3] both), so that each is
    /// judged at its own distance; quarterMinMax: [(patch * 4 + quarter) * 2 + 0/1] its heights.
    Table quarterError, quarterMinMax;
    /// [patch * maxSegments + s - 1]: the window bound on any ring joining an edge of s or more
    /// segments to an interior of s (the policy's rule without exact rings); +infinity on the
    /// levels below windowsFrom.
    Table ringWindowError;
    /// The first level whose window bounds are measured. Tables built with exact rings leave them
    /// out on the levels that have rings, where only the fractional spacings read them (about a
    /// third of the build), until addWindows().
    int windowsFrom = 0;
    /// With patterns, for the levels that have rings (ringLevels): level k's block from ringBase[k],
    /// ringInner[k] inner levels a side (pairs = ringInner[k] * RingPatterns::pairsPerInner()),
    /// [(patch in its level * 4 + side) * pairs + RingPatterns::pairRow(outer, inner)]: the exact
    /// error of that side's strip, measured at texels against the surface and everywhere against
    /// the data (ring()); empty without.
    Table ringError;
    std::vector<std::int64_t> ringBase;
    std::vector<int> ringInner;
    /// The tree levels from the base up whose rings are tabulated: patches of up to
    /// kExactRingTexels (larger ones would need gigabytes of stencils); above them the policy
    /// takes the window bound.
    int ringLevels = 0;
    /// Sub-texel joins: an inner level s = a n at or finer than a square patch's n texels (a >= 1)
    /// beside an edge of another level. The strip between lies in the texel row beside the edge,
    /// where the surface is linear across at any point along, so a strip triangle's largest error
    /// lies on its sides; RingPatterns::coefficientsOf() bounds those per unit of J, the largest
    /// slope change along the edge at its inner texels, and of T, the largest twist of the row.
    /// The bound is bend J + twist T (subTexelStrip()), and at least the edge's own error at its
    /// level, for the sides along it (chooseInnerLevel()). The ring tables measure strips at texels,
    /// which at these levels lie only on the two lines: the driver fans an edge of 36 segments
    /// into a ring of 12 over 1.7 texels, and on Puget Sound such a fan over a valley drew 58 m
    /// above the surface where every texel measured none.
    /// Levels below subTexelLevels only. subTexel holds [patch * 8 + side * 2 + 0/1]: J and T per
    /// side of those levels' patches, then from subTexelPairs[k] level k's pairs,
    /// [((side * m + a - 1) * maxSegments + outer - 1) * 2 + 0/1] with m = maxSegments / n: the
    /// pattern's bend and twist coefficients, +infinity for a pair not captured
    /// (subTexelJoins()) or with a vertex off the two lines.
    int subTexelLevels = 0;
    Table subTexel;
    std::vector<int> subTexelPairs, subTexelSide;
    /// Per patch: min height, max height, normal-cone axis (3), sine of the cone half-angle
    /// (2 when the cone is wider than a hemisphere: never back-facing), then two unused floats.
    Table patchBounds;
    double buildMs = 0.0;
    /// The most memory preprocessing held at once (Terrain measures it): the bounds held before a
    /// step plus how far the resident set rose during it, the largest over the steps; -1 where the
    /// resident set's peak cannot be measured.
    std::int64_t peakBytes = 0;

    /// Built on `threads` threads (0: hardware concurrency); rings: the driver's patterns, or null
    /// (then every window bound is measured); within `limits`; pyramid: the levels sample the
    /// height pyramid (pyramidLevels()), as the renderer draws them, or else the map alone;
    /// reference: what the entries measure against.
    static ErrorBounds build(const PatchTree& tree, const Heightmap& map, int maxSegments, unsigned threads = 0,
                             const RingPatterns* rings = nullptr, const BuildLimits& limits = {}, bool pyramid = true,
                             ErrorReference reference = ErrorReference::Data);
    /// The patch bounds alone (culling and the world-position check read nothing else), with the
    /// edge numbering; the error tables stay empty.
    static ErrorBounds buildPatchBounds(const PatchTree& tree, const Heightmap& map, unsigned threads = 0);
    /// Measures the window bounds build() left out (windowsFrom), which the fractional spacings read.
    void addWindows(const PatchTree& tree, const Heightmap& map, unsigned threads = 0, const BuildLimits& limits = {});
    /// Adds the exact ring tables (equal spacing reads them) to tables built without.
    void addRings(const PatchTree& tree, const Heightmap& map, const RingPatterns& rings, unsigned threads = 0,
                  const BuildLimits& limits = {});
    /// Measures again every entry that heights within `region` enter (the patches and edges
    /// within a texel of it, every level), after the map's heights there changed, so that the
    /// tables equal a build on the new map; the rest stay. rings: the patterns the exact rings
    /// were measured with (needed where they exist). Returns the milliseconds it took.
    double remeasure(const PatchTree& tree, const Heightmap& map, const TexelRect& region, const RingPatterns* rings, unsigned threads = 0,
                     const BuildLimits& limits = {}, TreeLevels levels = {});
    /// What heights changed within `region` leave the levels from `from` up (above the rings and
    /// sub-texel levels) until remeasure() of them: their patch bounds merged again from the level
    /// below (culling stays right), and the error entries of the patches and edges within a texel
    /// of it +infinity, so that the selection splits those patches into finer ones, whose entries
    /// hold. A streamed tile's large patches are measured so, later, many tiles at once.
    void invalidate(const PatchTree& tree, const Heightmap& map, const TexelRect& region, int from);
    /// The global number of edge `id` (EdgeIds) of `level`.
    int edgeId(int level, int id) const { return edgeBase[std::size_t(level)] + id; }
    bool exactRings() const { return !ringError.empty(); }
    /// The error tables were built (build()), not the patch bounds alone.
    bool hasTables() const { return !interiorError.empty(); }
    bool exactRings(int level) const { return level < ringLevels; }
    /// The bytes every table and bound holds.
    std::int64_t bytes() const;

    /// The ring entry of side `side` of patch `patch` (in its level's grid) of `level`; outer
    /// within kRingBand of inner, inner at most ringInner[level].
    float ring(int level, int patch, int side, int outer, int inner) const {
        const auto pairs = static_cast<std::size_t>(ringInner[std::size_t(level)] * RingPatterns::pairsPerInner());
        return ringError[std::size_t(ringBase[std::size_t(level)]) + (static_cast<std::size_t>(patch) * 4 + std::size_t(side)) * pairs +
                         std::size_t(RingPatterns::pairRow(outer, inner))];
    }
    /// The sub-texel bound (subTexel) on side `side` of patch `global` of `level`, extent texels,
    /// joining an edge of `outer` segments to an inner level of `inner` >= n; +infinity where the
    /// tables do not cover it.
    float subTexelStrip(int level, int global, int side, int outer, int inner, int extentX, int extentZ) const {
        if (level >= subTexelLevels) return std::numeric_limits<float>::infinity();
        const int n = subTexelSide[std::size_t(level)], m = maxSegments / n;
        if (extentX != n || extentZ != n || inner % n != 0 || inner < n || inner > maxSegments || outer < 1 || outer > maxSegments)
            return std::numeric_limits<float>::infinity();
        const float* pattern = &subTexel[std::size_t(subTexelPairs[std::size_t(level)]) +
                                         std::size_t(((side * m + inner / n - 1) * maxSegments + outer - 1) * 2)];
        const float* roughness = &subTexel[static_cast<std::size_t>(global) * 8 + std::size_t(side) * 2];
        return pattern[0] * roughness[0] + pattern[1] * roughness[1];
    }
    float edge(int id, int segments) const { return edgeError[static_cast<std::size_t>(id) * maxSegments + segments - 1]; }
    /// edgeShift of edge `id` where `fineJoin` (its side is a fine side of a 2:1 join), else 0.
    float shift(int id, bool fineJoin) const { return fineJoin ? edgeShift[std::size_t(id)] : 0.0f; }
    float interior(int patch, int segments) const {
        return interiorError[static_cast<std::size_t>(patch) * maxSegments + segments - 1];
    }
};

/// A run of one table's floats: [first, first + count) of (bounds.*table).
struct TableSpan {
    ErrorBounds::Table ErrorBounds::* table = nullptr;
    std::size_t first = 0, count = 0;
};

/// The runs of `bounds`'s tables that ErrorBounds::remeasure() over `region` can change: on every
/// level the rows of patches (and their edges) within a texel of it, whole rows, so a few runs a
/// table and level. Only the tables `bounds` holds.
std::vector<TableSpan> regionSpans(const ErrorBounds& bounds, const PatchTree& tree, const TexelRect& region, TreeLevels levels = {});

}  // namespace tessera::terrain
