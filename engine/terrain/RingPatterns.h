// The tessellator's transition rings as this driver builds them: for each outer level o of one
// edge and inner level s (equal spacing, the other three edges at s), the triangles of the strip
// between that edge and the first inner ring, in the patch's (u, v) domain. The error tables
// measure these exact triangles (ErrorBounds), so the error-bounded policy may join any outer
// level within kRingBand of the inner one without the loose window bound; pairs past the band
// that sub-texel joins read (wide pairs) are captured too, and bounded by their spans.
#pragma once

#include <array>
#include <vector>

#include <glm/vec2.hpp>

namespace tessera::terrain {

/// Outer levels from s - kRingBand to s + kRingBand are tabulated beside each inner level s. Near
/// a low camera neighbours' levels often differ by more than 4: +-8 took Puget Sound's low flight
/// from 13,361 to 12,718 triangles at 1 px, and doubles the tables' build time over +-4.
inline constexpr int kRingBand = 8;

struct RingTriangle {
    std::array<glm::vec2, 3> uv;
};

/// A strip's sub-texel bound (ErrorBounds::subTexel) per unit of the largest slope change along
/// its edge (bend, in texels) and per unit of the largest twist of the texel row beside it (twist).
struct StripCoefficients {
    float bend = 0.0f, twist = 0.0f;
};

struct RingPatterns {
    int maxInner = 0;  // inner levels 2..maxInner are tabulated
    int maxLevel = 0;  // outer levels stay within 1..maxLevel
    /// [side][pairIndex(outer, inner)]: side as GL's outer levels, [0] u=0, [1] v=0, [2] u=1, [3] v=1.
    std::array<std::vector<std::vector<RingTriangle>>, 4> strips;
    /// Pairs (outer, inner) outside the band, captured for the sub-texel joins
    /// (ErrorBounds::subTexelJoins()): wideStrips[side][i] is widePairs[i]'s strip.
    std::vector<std::array<int, 2>> widePairs;
    std::array<std::vector<std::vector<RingTriangle>>, 4> wideStrips;

    static int pairsPerInner() { return 2 * kRingBand + 1; }
    int pairCount() const { return maxInner * pairsPerInner(); }
    /// Row of (outer, inner) in a table of pairCount() entries, both within range.
    static int pairRow(int outer, int inner) { return (inner - 1) * pairsPerInner() + outer - inner + kRingBand; }
    /// pairRow(), or -1 outside the band or the levels.
    int pairIndex(int outer, int inner) const {
        const int k = outer - inner;
        if (inner < 1 || inner > maxInner || k < -kRingBand || k > kRingBand || outer < 1 || outer > maxLevel) return -1;
        return pairRow(outer, inner);
    }

    /// The strip of `side` out of a patch's captured triangles (u, v in [0, 1]): triangles whose
    /// centroid lies nearer that edge than any other and short of the first inner ring (the
    /// smallest positive distance from the edge among the vertices).
    static std::vector<RingTriangle> stripOf(const std::vector<RingTriangle>& patch, int side);
    /// The strip of (outer, inner) on `side`, from the band or the wide pairs; null where neither
    /// holds it.
    const std::vector<RingTriangle>* strip(int side, int outer, int inner) const;
    /// The coefficients of a strip of `side` between its edge and the first inner ring (1 / inner
    /// in), beside an edge of `texels` texels whose strip lies in one texel row (inner at least
    /// texels), over the triangle sides off the edge (those along it are the edge's polyline);
    /// both +infinity where a vertex lies off the two lines, or the strip is empty.
    static StripCoefficients coefficientsOf(const std::vector<RingTriangle>& strip, int side, int inner, int texels);
};

}  // namespace tessera::terrain
