// Error tables. Along an edge both the true surface and the tessellated one are piecewise linear
// between texels and vertices, so the largest gap lies on a texel: measuring at texels is exact.
// Inside a patch the tessellator's diagonals are not known, so each texel takes the larger error
// of the two triangulations of its grid cell, kept per quarter of the patch. The transition rings
// next to the edges are measured exactly from the driver's own strips (TriangleStencils) where those
// were captured, and bounded by windows (measureRing) for the rule without them. Between texels
// the bilinear surface departs from any planar triangle by its twist: at most
// |h00 + h11 - h10 - h01| / 4 over a texel cell at one segment per texel (the full-resolution
// floor), and 1/(m_u m_v) of that at m segments per texel along each side (the twist term scales
// with the triangle's area); entries are at least that, so levels finer than one segment per texel
// are chosen where the floor itself exceeds the target. Those are only the multiples of the patch's
// sides, where a vertex lies on every texel and the term is exact. Against the data (the map's own
// mesh, linear over each half of a texel cell) the interiors and strips are measured at every vertex
// of the two meshes' overlay (TriangleStencils), which bounds the gap everywhere, with no floor.
#include "engine/terrain/ErrorBounds.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <thread>
#include <type_traits>

#include <glm/geometric.hpp>

#include "engine/core/Check.h"
#include "engine/core/WideLoops.h"
#include "engine/terrain/HeightPyramid.h"
#include "engine/terrain/PatchBatch.h"
#include "engine/terrain/TriangleStencils.h"

namespace tessera::terrain {
namespace {

// `segments` equal segments over an edge of n texels, vertices sampled linearly between the
// texels of the pyramid lattice `step` apart (as the texture filter does; 1: the map's own): where
// each vertex and each texel falls, the same for every edge of that length, so found once per
// length and count instead of per edge. Both the edge and the polyline are linear between texels
// and vertices, so the largest gap lies on a texel or, off the map's own lattice, on a vertex.
class Polyline {
public:
    Polyline(int n, int segments, int step) : mN(n) {
        if (n % step != 0) step = 1;  // an edge cut short at the map's border: never drawn above the base
        std::vector<float> positions;  // of the vertices, in texels
        for (int k = 0; k <= segments; ++k) {
            const float t = float(k) * n / segments;
            positions.push_back(t);
            mVertex.push_back(along(t, step, n));
            if (step > 1) mOwn.push_back(along(t, 1, n));
        }
        for (int i = 0; i <= n; ++i) {
            const float t = float(i) * segments / n;
            const auto k = static_cast<std::size_t>(std::min(static_cast<int>(t), segments - 1));
            mTexelSegment.push_back(int(k));
            mTexelFraction.push_back((float(i) - positions[k]) / (positions[k + 1] - positions[k]));
        }
    }
    /// Max |h - polyline| for heights h[0..n]; `ends`: scratch for the vertex heights.
    float error(const float* h, std::vector<float>& ends) const {
        ends.resize(mVertex.size());
        float worst = 0.0f;
        for (std::size_t k = 0; k < ends.size(); ++k) {
            ends[k] = mVertex[k].at(h);
            if (!mOwn.empty()) worst = std::max(worst, std::fabs(ends[k] - mOwn[k].at(h)));
        }
        for (int i = 0; i <= mN; ++i) {
            const auto k = static_cast<std::size_t>(mTexelSegment[std::size_t(i)]);
            worst = std::max(worst, std::fabs(h[i] - (ends[k] + (ends[k + 1] - ends[k]) * mTexelFraction[std::size_t(i)])));
        }
        return worst;
    }

private:
    // A point between texels i and i + step.
    struct Between {
        int i, step;
        float fraction;
        float at(const float* h) const { return h[i] + (h[i + step] - h[i]) * fraction; }
    };
    static Between along(float t, int step, int n) {
        const int i = std::min(static_cast<int>(t) / step * step, n - step);
        return {i, step, (t - float(i)) / float(step)};
    }
    int mN;
    std::vector<Between> mVertex, mOwn;  // mOwn: on the map's own lattice, where the pyramid's is coarser
    std::vector<float> mTexelFraction;
    std::vector<int> mTexelSegment;
};

struct PatchBox {
    int x0, z0, x1, z1;
};

PatchBox box(const PatchGrid& g, int p) {
    const glm::vec2 a = g.corners[static_cast<std::size_t>(p) * 4], b = g.corners[static_cast<std::size_t>(p) * 4 + 2];
    return {int(a.x), int(a.y), int(b.x), int(b.y)};
}

// The pyramid levels (HeightPyramid.h) a tree level's vertices sample, and those of the levels
// below and above it (0 where there is none): a fine side of a 2:1 join samples the coarser's.
struct LevelPyramid {
    int own = 0, finer = 0, coarser = 0;
};

LevelPyramid levelPyramid(const std::vector<int>& pyramid, int level) {
    const auto at = [&](int k) { return k >= 0 && k < int(pyramid.size()) ? pyramid[std::size_t(k)] : 0; };
    return {at(level), at(level - 1), level + 1 < int(pyramid.size()) ? at(level + 1) : at(level)};
}

// The texel ranges of a patch's quarters, [0] x0..xm x z0..zm, [1] xm..x1 x z0..zm, [2] x0..xm x
// zm..z1, [3] xm..x1 x zm..z1: the middle lines belong to both sides.
std::array<PatchBox, 4> quarters(const PatchBox& b) {
    const int xm = (b.x0 + b.x1) / 2, zm = (b.z0 + b.z1) / 2;
    return {PatchBox{b.x0, b.z0, xm, zm}, PatchBox{xm, b.z0, b.x1, zm}, PatchBox{b.x0, zm, xm, b.z1},
            PatchBox{xm, zm, b.x1, b.z1}};
}

// A window of texels [x0,x1] x [z0,z1] beside an edge, with its least-squares plane: the largest
// distance of any texel from the plane, and of the texels on the rows (or columns) where ring
// vertices can sit, the edge's own line and the two lines around the first inner ring.
struct Residual {
    float all = 0.0f, vertexLines = 0.0f;
};

// Sums of h, x h and z h over a patch's texels (x, z from its low corner), summed-area style:
// any window's height moments in four lookups. Past BuildLimits::summedTexels the sums are not
// kept (24 bytes a texel, the largest transient of a 16,801^2 map's preprocessing): measureRing()
// sums each of its strips instead (StripMoments).
class Moments {
public:
    /// Over patch b; the storage is kept for the next patch, since a worker measures many and the
    /// first touch of fresh pages is what a large patch's sums cost most.
    void over(const Heightmap& map, const PatchBox& b, std::size_t summedTexels) {
        mX0 = b.x0, mZ0 = b.z0, mStride = b.x1 - b.x0 + 2;
        const auto texels = static_cast<std::size_t>(mStride) * (b.z1 - b.z0 + 2);
        if (texels > summedTexels) {
            mSums = {};
            return;
        }
        mSums.assign(texels, {});
        for (int z = b.z0; z <= b.z1; ++z)
            for (int x = b.x0; x <= b.x1; ++x) {
                const double h = map.at(x, z);
                const std::array<double, 3> own{h, (x - b.x0) * h, (z - b.z0) * h};
                for (int k = 0; k < 3; ++k)
                    at(x + 1, z + 1)[k] = own[k] + at(x, z + 1)[k] + at(x + 1, z)[k] - at(x, z)[k];
            }
    }
    bool summed() const { return !mSums.empty(); }
    /// Over the window [x0, x1] x [z0, z1] (map texels): sum h, sum u h, sum v h, with u, v from
    /// the window's own low corner.
    std::array<double, 3> sum(int x0, int z0, int x1, int z1) const {
        std::array<double, 3> s;
        for (int k = 0; k < 3; ++k) s[k] = at(x1 + 1, z1 + 1)[k] - at(x0, z1 + 1)[k] - at(x1 + 1, z0)[k] + at(x0, z0)[k];
        s[1] -= (x0 - mX0) * s[0];
        s[2] -= (z0 - mZ0) * s[0];
        return s;
    }

private:
    std::array<double, 3>& at(int x, int z) { return mSums[static_cast<std::size_t>(z - mZ0) * mStride + (x - mX0)]; }
    const std::array<double, 3>& at(int x, int z) const {
        return mSums[static_cast<std::size_t>(z - mZ0) * mStride + (x - mX0)];
    }
    int mX0 = 0, mZ0 = 0, mStride = 0;
    core::HugeVector<std::array<double, 3>> mSums;
};

// The same sums over windows of one strip along a patch's side: rows lo..hi across the whole
// patch (along x) or columns lo..hi (along z), its lines summed across and prefixed along, so that
// a window of the strip takes two lookups. A strip is 1/s of the patch deep, so the four of one
// segment count cost 4/s of the patch to sum, where its windows' residuals scan 16/s.
class StripMoments {
public:
    StripMoments(const Heightmap& map, const PatchBox& b, bool alongX, int lo, int hi)
        : mAlongX(alongX), mLo(lo), mStart(alongX ? b.x0 : b.z0) {
        const auto n = static_cast<std::size_t>(alongX ? b.x1 - b.x0 + 1 : b.z1 - b.z0 + 1);
        // Each line summed across: its heights, and their offsets from lo times them; the map's rows
        // read in order either way.
        std::vector<std::array<double, 2>> lines(n, {0.0, 0.0});
        const auto width = static_cast<std::size_t>(map.width());
        if (alongX) {
            for (int a = lo; a <= hi; ++a) {
                const float* row = &map.metres()[std::size_t(a) * width + std::size_t(mStart)];
                for (std::size_t i = 0; i < n; ++i) lines[i][0] += row[i], lines[i][1] += double(a - lo) * row[i];
            }
        } else {
            for (std::size_t i = 0; i < n; ++i) {
                const float* row = &map.metres()[(std::size_t(mStart) + i) * width + std::size_t(lo)];
                for (int a = 0; a <= hi - lo; ++a) lines[i][0] += row[a], lines[i][1] += double(a) * row[a];
            }
        }
        mPrefix.assign(n + 1, {});
        for (std::size_t i = 0; i < n; ++i) {
            const std::array<double, 3>& before = mPrefix[i];
            mPrefix[i + 1] = {before[0] + lines[i][0], before[1] + double(i) * lines[i][0], before[2] + lines[i][1]};
        }
    }
    /// As Moments::sum() over the window [x0, x1] x [z0, z1], which spans the strip across.
    std::array<double, 3> sum(int x0, int z0, int x1, int z1) const {
        const int a = (mAlongX ? x0 : z0) - mStart, b = (mAlongX ? x1 : z1) - mStart + 1;
        const auto& p = mPrefix[std::size_t(b)];
        const auto& q = mPrefix[std::size_t(a)];
        const double h = p[0] - q[0], along = p[1] - q[1] - double(a) * h, across = p[2] - q[2];
        TESSERA_CHECK((mAlongX ? z0 : x0) == mLo, "window across %d, strip from %d", mAlongX ? z0 : x0, mLo);
        return mAlongX ? std::array<double, 3>{h, along, across} : std::array<double, 3>{h, across, along};
    }

private:
    bool mAlongX;
    int mLo, mStart;
    std::vector<std::array<double, 3>> mPrefix;
};

// |row[i] - (base + slope i)|, and its maximum over i < n (a reduction the compiler may reorder,
// so that it vectorises).
inline float deviationAt(const float* row, int i, float base, float slope) { return std::fabs(row[i] - base - slope * float(i)); }

[[gnu::always_inline]] inline float maxDeviation(const float* row, int n, float base, float slope) {
    float worst = 0.0f;
#pragma omp simd reduction(max : worst)
    for (int i = 0; i < n; ++i) worst = std::max(worst, deviationAt(row, i, base, slope));
    return worst;
}

// Where a level samples the pyramid, the heights its vertices take on a strip's vertex lines
// (HeightPyramid.h): [0] the edge's line, [1] and [2] the two around the first inner ring, at the
// level's own; [3] the edge's line at the coarser level's (a fine side of a join). Both are linear
// between texels along a line, so their texels bound the vertices' distance from a plane.
struct VertexLines {
    int first = 0;  // the texel along the side of entry 0
    std::array<int, 3> line{};
    std::array<std::vector<float>, 4> heights;

    VertexLines(const Heightmap& map, const LevelPyramid& pyramid, bool alongX, std::array<int, 3> lines, int from, int to)
        : first(from), line(lines) {
        for (int i = 0; i < 4; ++i) {
            heights[std::size_t(i)].resize(std::size_t(to - from + 1));
            pyramidLine(map, i == 3 ? pyramid.coarser : pyramid.own, alongX, line[std::size_t(i % 3 == 0 ? 0 : i)], from, to,
                        heights[std::size_t(i)].data());
        }
    }
    /// The largest distance from base + slope (a - a0) of the vertices at texel a along line i.
    float deviation(int i, int a, int a0, float base, float slope) const {
        const float plane = base + slope * float(a - a0);
        const float own = std::fabs(heights[std::size_t(i)][std::size_t(a - first)] - plane);
        return i == 0 ? std::max(own, std::fabs(heights[3][std::size_t(a - first)] - plane)) : own;
    }
};

// lines: the heights the vertices take on the window's vertex lines, or null where they are the map's.
template <class Sums>
[[gnu::always_inline]] inline Residual planeResidual(const Heightmap& map, const Sums& moments, int x0, int z0, int x1, int z1,
                                                     bool alongX, int edgeLine, int ringLine, const VertexLines* lines) {
    // The moments of u and v over a whole window are sums of integers, in closed form; those with
    // the heights come from the patch's summed moments.
    const double nx = x1 - x0 + 1, nz = z1 - z0 + 1, n = nx * nz;
    const double sx = nz * nx * (nx - 1) / 2, sz = nx * nz * (nz - 1) / 2;
    const double sxx = nz * (nx - 1) * nx * (2 * nx - 1) / 6, szz = nx * (nz - 1) * nz * (2 * nz - 1) / 6;
    const double sxz = (nx * (nx - 1) / 2) * (nz * (nz - 1) / 2);
    const auto [sh, sxh, szh] = moments.sum(x0, z0, x1, z1);
    // Normal equations for h = a + b u + c v by Cramer's rule; a window one texel thin falls back to
    // the mean, which only loosens the bound.
    const double m[3][3] = {{n, sx, sz}, {sx, sxx, sxz}, {sz, sxz, szz}}, r[3] = {sh, sxh, szh};
    const auto det = [](const double a[3][3]) {
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double d = det(m);
    double coef[3] = {sh / n, 0.0, 0.0};
    if (std::fabs(d) > 1e-9) {
        for (int k = 0; k < 3; ++k) {
            double mk[3][3];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) mk[i][j] = j == k ? r[i] : m[i][j];
            coef[k] = det(mk) / d;
        }
    }
    // The residuals in float, as every table entry is, each row from its own start.
    const auto vertexLine = [&](int line) { return line == edgeLine || line == ringLine || line == ringLine + 1; };
    Residual res;
    for (int z = z0; z <= z1; ++z) {
        const float* row = &map.metres()[static_cast<std::size_t>(z) * map.width() + x0];
        const float base = float(coef[0] + coef[2] * (z - z0)), slope = float(coef[1]);
        const float worst = maxDeviation(row, x1 - x0 + 1, base, slope);
        res.all = std::max(res.all, worst);
        if (alongX && !lines && vertexLine(z)) res.vertexLines = std::max(res.vertexLines, worst);
        if (alongX && lines)
            for (int i = 0; i < 3; ++i)
                for (int x = x0; z == lines->line[std::size_t(i)] && x <= x1; ++x)
                    res.vertexLines = std::max(res.vertexLines, lines->deviation(i, x, x0, base, slope));
        if (!alongX)
            for (int i = 0; i < 3; ++i) {
                const int x = std::array{edgeLine, ringLine, ringLine + 1}[std::size_t(i)];
                if (x < x0 || x > x1) continue;
                // Across a column the plane is base + slope (x - x0) at this row.
                res.vertexLines = std::max(res.vertexLines, lines ? lines->deviation(i, z, z, base + slope * float(x - x0), 0.0f)
                                                                  : deviationAt(row, x - x0, base, slope));
            }
    }
    return res;
}

// The transition ring between each edge and an interior of s segments (the edge having at least
// s): its triangles join points on the edge to the first inner ring, 1/s in, and span at most
// 3/s along the edge. Every such triangle lies in one of these windows, 1/s deep and 4/s long,
// stepped by 1/s (an assumption on the D3D11 stitching that the benchmark's measurements check).
// Against the window's plane P the surface is within r and the triangle's
// vertices within r_v, so the triangle (linear between its vertices) departs from the surface by
// at most r + r_v. Multi-versioned as a whole (its windows are often a few texels wide, too short
// for a call per row).
TESSERA_WIDE_LOOPS float measureRing(const Heightmap& map, const PatchBox& b, const Moments& moments, int s, const LevelPyramid& pyramid) {
    const int w = b.x1 - b.x0, d = b.z1 - b.z0;
    // At a segment per texel or finer the ring lies in the first row of texel cells, where the
    // surface departs from any triangulation by the full-resolution floor alone.
    if (s >= std::max(w, d)) return 0.0f;
    const int depthX = std::max(1, (w + s - 1) / s), depthZ = std::max(1, (d + s - 1) / s);
    const int ringX = w / s, ringZ = d / s;  // the inner ring lies between this line and the next
    // The four strips, rows or columns across: low z, high z, low x, high x.
    const int lowZ = std::min(b.z1, b.z0 + depthZ), highZ = std::max(b.z0, b.z1 - depthZ);
    const int lowX = std::min(b.x1, b.x0 + depthX), highX = std::max(b.x0, b.x1 - depthX);
    std::optional<std::array<VertexLines, 4>> lines;
    if (pyramid.own != 0 || pyramid.coarser != 0)
        lines.emplace(std::array{VertexLines(map, pyramid, true, {b.z0, b.z0 + ringZ, b.z0 + ringZ + 1}, b.x0, b.x1),
                                 VertexLines(map, pyramid, true, {b.z1, b.z1 - ringZ - 1, b.z1 - ringZ}, b.x0, b.x1),
                                 VertexLines(map, pyramid, false, {b.x0, b.x0 + ringX, b.x0 + ringX + 1}, b.z0, b.z1),
                                 VertexLines(map, pyramid, false, {b.x1, b.x1 - ringX - 1, b.x1 - ringX}, b.z0, b.z1)});
    const auto side = [&](int i) { return lines ? &(*lines)[std::size_t(i)] : nullptr; };
    const auto windows = [&](const auto& bottom, const auto& top, const auto& left, const auto& right) {
        float worst = 0.0f;
        const auto bound = [](const Residual& r) { return r.all + r.vertexLines; };
        for (int k = -1; k < s; ++k) {
            const int xa = std::clamp(b.x0 + k * w / s, b.x0, b.x1), xb = std::clamp(b.x0 + (k + 4) * w / s + 1, b.x0, b.x1);
            const int za = std::clamp(b.z0 + k * d / s, b.z0, b.z1), zb = std::clamp(b.z0 + (k + 4) * d / s + 1, b.z0, b.z1);
            worst = std::max({worst, bound(planeResidual(map, bottom, xa, b.z0, xb, lowZ, true, b.z0, b.z0 + ringZ, side(0))),
                              bound(planeResidual(map, top, xa, highZ, xb, b.z1, true, b.z1, b.z1 - ringZ - 1, side(1))),
                              bound(planeResidual(map, left, b.x0, za, lowX, zb, false, b.x0, b.x0 + ringX, side(2))),
                              bound(planeResidual(map, right, highX, za, b.x1, zb, false, b.x1, b.x1 - ringX - 1, side(3)))});
        }
        return worst;
    };
    if (moments.summed()) return windows(moments, moments, moments, moments);
    return windows(StripMoments(map, b, true, b.z0, lowZ), StripMoments(map, b, true, highZ, b.z1),
                   StripMoments(map, b, false, b.x0, lowX), StripMoments(map, b, false, highX, b.x1));
}

// An entry measured (`worst`) with the cells' twist floor (cellFloor(), a quarter of the largest
// twist). Against the bilinear surface, measured at texels, the twist is what the surface departs
// from any planar triangle by between texels. Against the data (the full-resolution mesh) the
// measure already bounds the gap between the two meshes everywhere (measureGrid(), TriangleStencils):
// nothing to add.
float withFloor(ErrorReference reference, float worst, float floor) {
    return reference == ErrorReference::Surface ? std::max(worst, floor) : worst;
}

float cellFloor(const Heightmap& map, const PatchBox& b) {
    float worst = 0.0f;
    for (int z = b.z0; z < b.z1; ++z)
        for (int x = b.x0; x < b.x1; ++x)
            worst = std::max(worst, std::fabs(map.at(x, z) + map.at(x + 1, z + 1) - map.at(x + 1, z) - map.at(x, z + 1)));
    return worst * 0.25f;
}

// Per side of patch b (ErrorBounds::subTexel): the largest slope change along its edge at the
// edge's inner texels, and the largest twist of the texel row beside it.
void measureRoughness(const Heightmap& map, const PatchBox& b, float* out) {
    for (int side = 0; side < 4; ++side) {
        const bool alongZ = side % 2 == 0;
        const int n = alongZ ? b.z1 - b.z0 : b.x1 - b.x0;
        // Edge texel i and the low corner of the row's cell i.
        const auto point = [&](int i) {
            return side == 0 ? glm::ivec2(b.x0, b.z0 + i) : side == 1 ? glm::ivec2(b.x0 + i, b.z0) : side == 2 ? glm::ivec2(b.x1, b.z0 + i)
                                                                                                                : glm::ivec2(b.x0 + i, b.z1);
        };
        const glm::ivec2 inward = side == 2 ? glm::ivec2(-1, 0) : side == 3 ? glm::ivec2(0, -1) : glm::ivec2(0);
        float bend = 0.0f, twist = 0.0f;
        for (int i = 0; i < n; ++i) {
            const glm::ivec2 c = point(i) + inward;
            twist = std::max(twist, std::fabs(map.at(c.x, c.y) + map.at(c.x + 1, c.y + 1) - map.at(c.x + 1, c.y) - map.at(c.x, c.y + 1)));
            if (i == 0) continue;
            const glm::ivec2 p = point(i), step = alongZ ? glm::ivec2(0, 1) : glm::ivec2(1, 0);
            bend = std::max(bend, std::fabs(map.at(p.x - step.x, p.y - step.y) - 2.0f * map.at(p.x, p.y) + map.at(p.x + step.x, p.y + step.y)));
        }
        out[side * 2] = bend;
        out[side * 2 + 1] = twist;
    }
}

// The stored cone of half-angle alpha: its sine, or 2 past 1.5 radians (wider than a hemisphere
// with the margin: never back-facing).
float coneSine(float alpha) { return alpha < 1.5f ? std::sin(alpha) : 2.0f; }

// A base patch's heights and normal cone, from every texel's normal (Heightmap::normalAt()).
void measureBounds(const Heightmap& map, const PatchBox& b, float* out) {
    float lo = map.at(b.x0, b.z0), hi = lo;
    glm::vec3 sum(0.0f);
    for (int z = b.z0; z <= b.z1; ++z)
        for (int x = b.x0; x <= b.x1; ++x) {
            lo = std::min(lo, map.at(x, z));
            hi = std::max(hi, map.at(x, z));
            sum += map.normalAt(x, z);
        }
    const glm::vec3 axis = glm::normalize(sum);
    float minCos = 1.0f;
    for (int z = b.z0; z <= b.z1; ++z)
        for (int x = b.x0; x <= b.x1; ++x) minCos = std::min(minCos, glm::dot(axis, map.normalAt(x, z)));
    // The shader's normals come from filtered samples between texels; widen the cone a little.
    const float alpha = std::acos(std::clamp(minCos, -1.0f, 1.0f)) + 0.05f;
    const float values[8] = {lo, hi, axis.x, axis.y, axis.z, coneSine(alpha), 0.0f, 0.0f};
    std::copy(values, values + 8, out);
}

// A patch above the base from its four children's bounds (a complete patch's children are
// complete and cover its texels): their heights, and a cone about their axes' mean that holds
// each child's cone, so every normal of the patch, margin included. Wider than the patch's own by
// at most the children's spread; it saves a normal per texel (12 bytes: 3.4 GB on a 16,801^2 map).
void mergeBounds(const float* children[4], float* out) {
    float lo = children[0][0], hi = children[0][1];
    glm::vec3 sum(0.0f);
    for (int c = 0; c < 4; ++c) {
        lo = std::min(lo, children[c][0]);
        hi = std::max(hi, children[c][1]);
        sum += glm::vec3(children[c][2], children[c][3], children[c][4]);
    }
    const glm::vec3 axis = glm::normalize(sum);
    float alpha = 0.0f;
    for (int c = 0; c < 4; ++c) {
        const float sine = children[c][5];
        const float own = sine > 1.0f ? 2.0f : std::asin(sine);
        const float apart = std::acos(std::clamp(glm::dot(axis, glm::vec3(children[c][2], children[c][3], children[c][4])), -1.0f, 1.0f));
        alpha = std::max(alpha, apart + own);
    }
    const float values[8] = {lo, hi, axis.x, axis.y, axis.z, coneSine(alpha), 0.0f, 0.0f};
    std::copy(values, values + 8, out);
}

// Patch p's bounds: measured at the base, merged from the finer level's above it.
void patchBoundsOf(const Heightmap& map, const PatchGrid& grid, int p, const PatchGrid* finerGrid, const float* finerBounds, float* out) {
    if (!finerGrid) return measureBounds(map, box(grid, p), out);
    const int px = p % grid.patchesX, pz = p / grid.patchesX;
    const float* children[4];
    for (int q = 0; q < 4; ++q)
        children[q] = &finerBounds[static_cast<std::size_t>((pz * 2 + (q >> 1)) * finerGrid->patchesX + px * 2 + (q & 1)) * 8];
    mergeBounds(children, out);
}

// work(i) for i in [0, count), or work(i, thread) where a job keeps scratch per thread; jobs are
// handed out in order as threads come free, since their sizes differ (a level's patch sizes, the
// window counts of one patch).
template <class Work>
void parallelFor(int count, unsigned threads, Work work) {
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back(
            [&](unsigned thread) {
                for (int i = next++; i < count; i = next++)
                    if constexpr (std::is_invocable_v<Work, int, unsigned>)
                        work(i, thread);
                    else
                        work(i);
            },
            t);
    for (auto& th : pool) th.join();
}

// `table` as n copies of `value`, filled a huge page at a time by all threads: one thread faulted
// the 80 MB ring table in alone (4-85 ms here, as huge pages came).
void parallelAssign(ErrorBounds::Table& table, std::size_t n, float value, unsigned threads) {
    table.clear();
    table.resize(n);  // default-initialised: untouched (core::HugePageAllocator)
    constexpr std::size_t kChunk = core::kHugePage / sizeof(float);
    parallelFor(int((n + kChunk - 1) / kChunk), threads, [&](int c) {
        const std::size_t from = std::size_t(c) * kChunk;
        std::fill(table.begin() + std::ptrdiff_t(from), table.begin() + std::ptrdiff_t(std::min(n, from + kChunk)), value);
    });
}

// A level's drawable patches by size (a grid has at most four: whole patches and the shorter ones
// along its far sides), a batch's lanes at a time (PatchBatch::kFewLanes for a size with fewer
// patches than kSize), their patch numbers beside; the texels come with inRounds().
struct Batches {
    std::vector<PatchBatch> batches;
    std::vector<std::vector<int>> patches;  // per batch
    std::vector<int> size;                  // per batch: into sizes
    std::vector<std::pair<int, int>> sizes;
};

Batches batchBySize(const PatchGrid& grid, const std::vector<char>& drawable) {
    std::map<std::pair<int, int>, std::vector<int>> bySize;
    for (int p = 0; p < grid.patchCount(); ++p) {
        if (!drawable[std::size_t(p)]) continue;
        const PatchBox b = box(grid, p);
        bySize[{b.x1 - b.x0, b.z1 - b.z0}].push_back(p);
    }
    Batches out;
    for (const auto& [size, patches] : bySize) {
        const int lanes = patches.size() < std::size_t(PatchBatch::kSize) ? PatchBatch::kFewLanes : PatchBatch::kSize;
        for (std::size_t i = 0; i < patches.size(); i += std::size_t(lanes)) {
            out.patches.emplace_back(patches.begin() + std::ptrdiff_t(i),
                                     patches.begin() + std::ptrdiff_t(std::min(patches.size(), i + std::size_t(lanes))));
            out.size.push_back(int(out.sizes.size()));
            PatchBatch& batch = out.batches.emplace_back();
            batch.width = size.first;
            batch.depth = size.second;
            batch.lanes = lanes;
            for (int p : out.patches.back()) {
                const PatchBox b = box(grid, p);
                batch.corners.push_back({b.x0, b.z0});
            }
        }
        out.sizes.push_back(size);
    }
    return out;
}

// Gathers the batches' texels (in parallel) a round of at most roundFloats at a time
// (BuildLimits::roundFloats), into one allocation on huge pages reused by every round, and calls
// measure(first, last) for the round's batches [first, last); their texels are gone after it.
template <class Measure>
void inRounds(Batches& all, const Heightmap& map, unsigned threads, std::size_t roundFloats, Measure measure) {
    const auto need = [&](std::size_t i) {
        const PatchBatch& b = all.batches[i];
        return PatchBatch::floats(b.width, b.depth, b.lanes);
    };
    core::HugeVector<float> texels;
    for (std::size_t first = 0; first < all.batches.size();) {
        std::size_t last = first, floats = 0;
        while (last < all.batches.size() && (last == first || floats + need(last) <= roundFloats)) floats += need(last++);
        texels.assign(floats, 0.0f);
        for (std::size_t i = first, at = 0; i < last; at += need(i), ++i) all.batches[i].texels = texels.data() + at;
        parallelFor(int(last - first), threads, [&](int i) { all.batches[first + std::size_t(i)].gather(map); });
        measure(first, last);
        for (std::size_t i = first; i < last; ++i) all.batches[i].texels = nullptr;
        first = last;
    }
}

// Every side's strip error for every tabulated (outer, inner) pair (against the surface at least
// the patch's twist, `twists`; against the data the gap anywhere, `twists` unread), into
// one level's block of the ring table (`inner` inner levels a side). Patches of one size share their
// stencils and are measured a batch at a time, one job per batch and side (a level of large
// patches has only a few batches to share out). Entries the policy never reads stay infinite: from
// the patch's size across a strip on it takes the sub-texel bound instead (no texel lies inside
// the strip), and an inner level of one stands only beside outer levels of one.
void measureRings(const PatchGrid& grid, const std::vector<char>& drawable, const Heightmap& map, const RingPatterns& rings,
                  int inner, unsigned threads, std::size_t roundFloats, const std::vector<float>& twists, ErrorReference reference,
                  int pyramidLevel, float* ringError) {
    const auto sidePairs = static_cast<std::size_t>(inner * RingPatterns::pairsPerInner());
    Batches all = batchBySize(grid, drawable);
    for (PatchBatch& b : all.batches) b.step = 1 << pyramidLevel;  // the strips' vertices sample the level's pyramid
    std::vector<std::array<TriangleStencils, 4>> stencils(all.sizes.size());
    parallelFor(int(all.sizes.size() * 4), threads, [&](int job) {
        const auto [w, d] = all.sizes[std::size_t(job / 4)];
        // The strips of inner levels up to `inner` come first (RingPatterns::pairRow()).
        const auto& strips = rings.strips[std::size_t(job % 4)];
        stencils[std::size_t(job / 4)][std::size_t(job % 4)] =
            TriangleStencils::strips(std::span(strips).first(std::min(strips.size(), sidePairs)), w, d, reference);
    });
    inRounds(all, map, threads, roundFloats, [&](std::size_t first, std::size_t last) {
        parallelFor(int((last - first) * 4), threads, [&](int job) {
            const std::size_t b = first + std::size_t(job / 4);
            const std::vector<int>& patches = all.patches[b];
            const PatchBatch& batch = all.batches[b];
            const int side = job % 4;
            const TriangleStencils& own = stencils[std::size_t(all.size[b])][std::size_t(side)];
            const std::vector<float> heights = own.sampleVertices(batch);
            float worst[PatchBatch::kSize];
            const auto store = [&](int outer, int in) {
                own.measure(rings.pairIndex(outer, in), batch, heights, worst);
                for (std::size_t i = 0; i < patches.size(); ++i) {
                    const auto p = static_cast<std::size_t>(patches[i]);
                    ringError[(p * 4 + std::size_t(side)) * sidePairs + std::size_t(RingPatterns::pairRow(outer, in))] =
                        withFloor(reference, worst[i], twists[p]);
                }
            };
            const int across = side % 2 == 0 ? batch.width : batch.depth;
            if (across > 1) store(1, 1);  // an inner level of one stands only beside outer levels of one
            for (int in = 2; in <= std::min(inner, across - 1); ++in)
                for (int outer = in - kRingBand; outer <= in + kRingBand; ++outer)
                    if (rings.pairIndex(outer, in) >= 0) store(outer, in);
        });
    });
}

// Whether texels [x0, x1] x [z0, z1] come within a texel of `region` (null: the whole map): what
// new heights there can change. Every measure reads its patch's or edge's own texels (a pyramid
// level's lattice points among them), so those and no others are measured again.
bool touches(const TexelRect* region, int x0, int z0, int x1, int z1) {
    return !region || (x0 <= region->x1 + 1 && x1 >= region->x0 - 1 && z0 <= region->z1 + 1 && z1 >= region->z0 - 1);
}

// Which patches of a level can be drawn (PatchTree::complete()) and touch `region`; the others'
// tables stay infinite (or, remeasured, as they were).
std::vector<char> drawablePatches(const PatchTree& tree, int level, const TexelRect* region = nullptr) {
    const PatchGrid& grid = tree.levels[std::size_t(level)];
    std::vector<char> drawable(static_cast<std::size_t>(grid.patchCount()));
    for (int p = 0; p < grid.patchCount(); ++p) {
        const PatchBox b = box(grid, p);
        drawable[std::size_t(p)] = tree.complete(level, p % grid.patchesX, p / grid.patchesX) && touches(region, b.x0, b.z0, b.x1, b.z1);
    }
    return drawable;
}

// One level's window bounds (ErrorBounds::ringWindowError), its patch p's row at out + p * maxSegments.
void measureLevelWindows(const PatchGrid& grid, const std::vector<char>& drawable, const Heightmap& map, int maxSegments,
                         int measuredSegments, unsigned threads, std::size_t summedTexels, const LevelPyramid& pyramid, float* out) {
    // A top level of a few large patches: one patch at a time, its counts shared out (a thread
    // measured the top level's only patch alone).
    if (std::count(drawable.begin(), drawable.end(), char(1)) < 4 * std::ptrdiff_t(threads)) {
        Moments moments;
        for (int p = 0; p < grid.patchCount(); ++p) {
            if (!drawable[std::size_t(p)]) continue;
            const PatchBox b = box(grid, p);
            moments.over(map, b, summedTexels);
            parallelFor(measuredSegments, threads, [&](int i) {
                out[static_cast<std::size_t>(p) * maxSegments + std::size_t(i)] = measureRing(map, b, moments, i + 1, pyramid);
            });
        }
        return;
    }
    std::vector<Moments> moments(threads);
    parallelFor(grid.patchCount(), threads, [&](int p, unsigned thread) {
        if (!drawable[std::size_t(p)]) return;
        const PatchBox b = box(grid, p);
        moments[thread].over(map, b, summedTexels);
        for (int s = 1; s <= measuredSegments; ++s)
            out[static_cast<std::size_t>(p) * maxSegments + s - 1] = measureRing(map, b, moments[thread], s, pyramid);
    });
}

// Where one level's tables go in the whole tree's (ErrorBounds's tables, presized): its rows of
// each, its edges numbered from 0.
struct LevelTables {
    float *edgeError, *edgeMinMax, *edgeShift, *interiorError, *quarterError, *quarterMinMax, *patchBounds;
};

LevelTables levelTables(ErrorBounds& e, const PatchTree& tree, int level) {
    const auto patch = static_cast<std::size_t>(tree.patchBase[std::size_t(level)]);
    const auto edge = static_cast<std::size_t>(e.edgeBase[std::size_t(level)]);
    const auto m = static_cast<std::size_t>(e.maxSegments);
    return {&e.edgeError[edge * m], &e.edgeMinMax[edge * 2], &e.edgeShift[edge], &e.interiorError[patch * m], &e.quarterError[patch * 4 * m],
            &e.quarterMinMax[patch * 8], &e.patchBounds[patch * 8]};
}

// One level's tables but the rings and the window bounds, into `out`. Above the base, a drawable
// patch's regular grid of 2m segments is its four children's grids of m (finer: the level below's
// interior table, and its grid), so those counts are taken from the children instead of measured
// again, and its bounds merged from theirs (finerBounds).
void buildLevel(const PatchGrid& grid, const std::vector<char>& drawable, const Heightmap& map, int maxSegments, int measuredSegments,
                unsigned threads, std::size_t roundFloats, const float* finer, const float* finerBounds, const PatchGrid* finerGrid,
                const LevelPyramid& pyramid, ErrorReference reference, const TexelRect* region, const LevelTables& out) {
    const int step = 1 << pyramid.own;
    const bool data = reference == ErrorReference::Data;
    const EdgeIds edges{grid.patchesX, grid.patchesZ};
    const int edgeCount = edges.count();
    // Each edge once, from its end points in texels.
    std::vector<std::array<int, 4>> edgeTexels(static_cast<std::size_t>(edgeCount));
    for (int p = 0; p < grid.patchCount(); ++p) {
        const PatchBox b = box(grid, p);
        const auto ids = edges.ofPatch(p % grid.patchesX, p / grid.patchesX);
        edgeTexels[ids[0]] = {b.x0, b.z0, b.x0, b.z1};
        edgeTexels[ids[1]] = {b.x0, b.z0, b.x1, b.z0};
        edgeTexels[ids[2]] = {b.x1, b.z0, b.x1, b.z1};
        edgeTexels[ids[3]] = {b.x0, b.z1, b.x1, b.z1};
    }
    // Each edge length's polylines (a level has at most two lengths a side), null where a count is
    // not measured: finer than a segment per texel only multiples of the edge's texels are
    // candidates (as for interiors), so that sub-texel edges and interiors can match; against the
    // data none is (a segment per texel draws the data's own edge).
    std::map<int, std::vector<std::optional<Polyline>>> polylines;
    for (const auto& [xa, za, xb, zb] : edgeTexels) {
        const int texels = (xb - xa) + (zb - za);
        auto [at, fresh] = polylines.try_emplace(texels);
        if (!fresh) continue;
        for (int s = 1; s <= maxSegments; ++s)
            at->second.push_back(s <= measuredSegments && (s <= texels || (!data && s % texels == 0)) ? std::optional<Polyline>(Polyline(texels, s, step))
                                                                                          : std::nullopt);
    }
    std::vector<std::vector<float>> ends(threads), heights(threads);
    parallelFor(edgeCount, threads, [&](int id, unsigned thread) {
        const auto [xa, za, xb, zb] = edgeTexels[id];
        if (!touches(region, xa, za, xb, zb)) return;
        std::vector<float>& h = heights[thread];
        h.clear();
        for (int x = xa, z = za;; x += (xb > xa), z += (zb > za)) {
            h.push_back(map.at(x, z));
            if (x == xb && z == zb) break;
        }
        const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
        out.edgeShift[id] = pyramidLineShift(map, pyramid.own, pyramid.coarser, xa, za, xb, zb);
        out.edgeMinMax[static_cast<std::size_t>(id) * 2] = *lo;
        out.edgeMinMax[static_cast<std::size_t>(id) * 2 + 1] = *hi;
        const std::vector<std::optional<Polyline>>& lines = polylines.at(static_cast<int>(h.size()) - 1);
        for (int s = 1; s <= maxSegments; ++s)
            out.edgeError[static_cast<std::size_t>(id) * maxSegments + s - 1] =
                lines[std::size_t(s) - 1] ? lines[std::size_t(s) - 1]->error(h.data(), ends[thread]) : std::numeric_limits<float>::infinity();
    });
    // Per patch: the bounds, the twists, the counts that need no measure (finer than the patch's
    // texels, or its children's grids); then the regular grid at the other counts, a batch of
    // patches of one size and one count per job.
    std::vector<std::array<float, 4>> partTwists(static_cast<std::size_t>(grid.patchCount()));
    // A child's grid is this one's only where both sample the same heights at its vertices: the
    // same pyramid level, or vertices on this level's lattice (where every level has the map's).
    const auto measured = [&](int s, int w, int d) {
        const bool asChildren = finer && s % 2 == 0 && (pyramid.finer == pyramid.own || w % (s * step) == 0);
        return s <= std::max(w, d) && !asChildren;
    };
    const auto setInterior = [&](int p, int s, const std::array<float, 4>& parts) {
        const auto row = static_cast<std::size_t>(p) * maxSegments + std::size_t(s) - 1;
        for (int q = 0; q < 4; ++q) out.quarterError[(static_cast<std::size_t>(p) * 4 + std::size_t(q)) * maxSegments + std::size_t(s) - 1] = parts[q];
        out.interiorError[row] = std::max({parts[0], parts[1], parts[2], parts[3]});
    };
    parallelFor(grid.patchCount(), threads, [&](int p) {
        if (!drawable[std::size_t(p)]) return;
        const PatchBox b = box(grid, p);
        const auto parts = quarters(b);
        std::array<float, 4>& partTwist = partTwists[std::size_t(p)];
        for (int q = 0; q < 4; ++q) {
            partTwist[q] = cellFloor(map, parts[q]);
            float lo = map.at(parts[q].x0, parts[q].z0), hi = lo;
            for (int z = parts[q].z0; z <= parts[q].z1; ++z)
                for (int x = parts[q].x0; x <= parts[q].x1; ++x) lo = std::min(lo, map.at(x, z)), hi = std::max(hi, map.at(x, z));
            out.quarterMinMax[(static_cast<std::size_t>(p) * 4 + q) * 2] = lo;
            out.quarterMinMax[(static_cast<std::size_t>(p) * 4 + q) * 2 + 1] = hi;
        }
        const int w = b.x1 - b.x0, d = b.z1 - b.z0;
        for (int s = 1; s <= measuredSegments; ++s) {
            if (measured(s, w, d)) continue;
            std::array<float, 4> own;
            if (s > std::max(w, d)) {
                // A vertex on every texel only at a multiple of both sides; the twist shrinks by
                // the segments per texel along each. Against the data no count finer than a
                // segment per texel is a candidate.
                const bool vertexOnEveryTexel = !data && s % w == 0 && s % d == 0 && step == 1;
                const float shrink = vertexOnEveryTexel ? 1.0f / (float(s / w) * float(s / d)) : 0.0f;
                for (int q = 0; q < 4; ++q) own[q] = vertexOnEveryTexel ? partTwist[q] * shrink : std::numeric_limits<float>::infinity();
                setInterior(p, s, own);  // the quarters' twists cover every cell: their largest is the patch's
                continue;
            }
            const int px = p % grid.patchesX, pz = p / grid.patchesX;
            for (int q = 0; q < 4; ++q) {
                const int child = (pz * 2 + (q >> 1)) * finerGrid->patchesX + px * 2 + (q & 1);
                own[q] = finer[static_cast<std::size_t>(child) * maxSegments + s / 2 - 1];
                // At a segment per texel a child's exact zero (the data's own base patch) is this
                // patch's grid with other diagonals: at most half a cell's twist apart, at its centre.
                if (data && s == w && s == d) own[q] = std::max(own[q], 2.0f * partTwist[q]);
            }
            setInterior(p, s, own);
        }
        patchBoundsOf(map, grid, p, finerGrid, finerBounds, &out.patchBounds[static_cast<std::size_t>(p) * 8]);
    });
    Batches all = batchBySize(grid, drawable);
    for (PatchBatch& b : all.batches) b.step = step;
    // A job measures one count on a run of batches of one size, which against the data share the
    // grid's stencils (TriangleStencils::gridAgainstData()).
    constexpr std::size_t kBatchesPerJob = 16;
    inRounds(all, map, threads, roundFloats, [&](std::size_t first, std::size_t last) {
        std::vector<std::array<std::size_t, 3>> jobs;  // (first batch, last batch, s)
        for (std::size_t i = first; i < last;) {
            std::size_t end = i + 1;
            while (end < last && end - i < kBatchesPerJob && all.size[end] == all.size[i]) ++end;
            for (int s = 1; s <= measuredSegments; ++s)
                if (measured(s, all.batches[i].width, all.batches[i].depth)) jobs.push_back({i, end, std::size_t(s)});
            i = end;
        }
        parallelFor(int(jobs.size()), threads, [&](int job) {
            const auto [from, to, count] = jobs[std::size_t(job)];
            const int s = int(count), w = all.batches[from].width, d = all.batches[from].depth;
            const std::optional<TriangleStencils> stencils =
                data ? std::optional(TriangleStencils::gridAgainstData(w, d, s)) : std::nullopt;
            // A base patch at a segment per texel draws the data itself: the reference (DataMesh)
            // is that triangulation.
            const bool itself = data && !finer && s == w && s == d;
            for (std::size_t batch = from; batch < to; ++batch) {
                const auto worst = measureGrid(all.batches[batch], s, stencils ? &*stencils : nullptr);
                const std::vector<int>& patches = all.patches[batch];
                for (std::size_t i = 0; i < patches.size(); ++i) {
                    const std::array<float, 4>& twist = partTwists[std::size_t(patches[i])];
                    std::array<float, 4> parts{};
                    for (int q = 0; q < 4; ++q) parts[std::size_t(q)] = itself ? 0.0f : withFloor(reference, worst[q][i], twist[q]);
                    setInterior(patches[i], s, parts);
                }
            }
        });
    });
}

// Every level's tables but the rings and the window bounds, bottom up, of the patches (and edges)
// touching region: a level's larger patches read their children's entries.
void measureLevels(ErrorBounds& e, const PatchTree& tree, const Heightmap& map, unsigned threads, std::size_t roundFloats,
                   const TexelRect* region = nullptr, TreeLevels levels = {}) {
    for (int k = levels.from; k < std::min(levels.to, tree.levelCount()); ++k) {
        const LevelTables out = levelTables(e, tree, k);
        const LevelTables finer = k > 0 ? levelTables(e, tree, k - 1) : LevelTables{};
        buildLevel(tree.levels[std::size_t(k)], drawablePatches(tree, k, region), map, e.maxSegments, measuredSegments(tree, k, e.maxSegments),
                   threads, roundFloats, finer.interiorError, finer.patchBounds, k > 0 ? &tree.levels[std::size_t(k - 1)] : nullptr,
                   levelPyramid(e.pyramid, k), e.reference, region, out);
    }
}

// Each level's edge numbering and first edge (ErrorBounds::edges, edgeBase); returns the edges of all levels.
int numberEdges(ErrorBounds& e, const PatchTree& tree) {
    int edges = 0;
    for (const PatchGrid& grid : tree.levels) {
        e.edges.push_back({grid.patchesX, grid.patchesZ});
        e.edgeBase.push_back(edges);
        edges += e.edges.back().count();
    }
    return edges;
}

// The window bounds of levels from..to-1 of e's tree, of the patches touching region.
void measureWindows(ErrorBounds& e, const PatchTree& tree, const Heightmap& map, unsigned threads, std::size_t summedTexels,
                    int from, int to, const TexelRect* region = nullptr) {
    for (int k = from; k < to; ++k)
        measureLevelWindows(tree.levels[std::size_t(k)], drawablePatches(tree, k, region), map, e.maxSegments,
                            measuredSegments(tree, k, e.maxSegments), threads, summedTexels, levelPyramid(e.pyramid, k),
                            &e.ringWindowError[static_cast<std::size_t>(tree.patchBase[std::size_t(k)]) * e.maxSegments]);
}

// The patch bounds of every level, bottom up (a level above the base merges its children's), of
// the patches touching region.
void measurePatchBounds(ErrorBounds& e, const PatchTree& tree, const Heightmap& map, unsigned threads, const TexelRect* region = nullptr,
                        TreeLevels levels = {}) {
    for (int k = levels.from; k < std::min(levels.to, tree.levelCount()); ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        const std::vector<char> drawable = drawablePatches(tree, k, region);
        float* out = &e.patchBounds[static_cast<std::size_t>(tree.patchBase[std::size_t(k)]) * 8];
        const float* finer = k > 0 ? &e.patchBounds[static_cast<std::size_t>(tree.patchBase[std::size_t(k - 1)]) * 8] : nullptr;
        parallelFor(grid.patchCount(), threads, [&](int p) {
            if (drawable[std::size_t(p)])
                patchBoundsOf(map, grid, p, k > 0 ? &tree.levels[std::size_t(k - 1)] : nullptr, finer, out + static_cast<std::size_t>(p) * 8);
        });
    }
}

// The exact ring tables of the levels that have them (ErrorBounds::ringLevels, presized), of the
// patches touching region.
void measureRingLevels(ErrorBounds& e, const PatchTree& tree, const Heightmap& map, const RingPatterns& rings, unsigned threads,
                       std::size_t roundFloats, const TexelRect* region = nullptr, TreeLevels levels = {}) {
    for (int k = levels.from; k < std::min(levels.to, e.ringLevels); ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        const std::vector<char> drawable = drawablePatches(tree, k, region);
        // Only the surface's entries take the twist floor (withFloor()).
        std::vector<float> twists(static_cast<std::size_t>(grid.patchCount()));
        if (e.reference == ErrorReference::Surface)
            parallelFor(grid.patchCount(), threads, [&](int p) {
                if (drawable[std::size_t(p)]) twists[std::size_t(p)] = cellFloor(map, box(grid, p));
            });
        measureRings(grid, drawable, map, rings, e.ringInner[std::size_t(k)], threads, roundFloats, twists, e.reference,
                     levelPyramid(e.pyramid, k).own, &e.ringError[std::size_t(e.ringBase[std::size_t(k)])]);
    }
}

// The patches of the tree's levels below `level`.
int patchesBelow(const PatchTree& tree, int level) {
    return level < tree.levelCount() ? tree.patchBase[std::size_t(level)] : tree.patchCount();
}

// The sub-texel levels' roughness (ErrorBounds::subTexel's per patch J and T) of the patches touching region.
void measureRoughnessOf(ErrorBounds& e, const PatchTree& tree, const Heightmap& map, unsigned threads, const TexelRect* region = nullptr,
                        TreeLevels levels = {}) {
    for (int k = levels.from; k < std::min(levels.to, e.subTexelLevels); ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        const std::vector<char> drawable = drawablePatches(tree, k, region);
        float* out = &e.subTexel[static_cast<std::size_t>(tree.patchBase[std::size_t(k)]) * 8];
        parallelFor(grid.patchCount(), threads, [&](int p) {
            if (drawable[std::size_t(p)]) measureRoughness(map, box(grid, p), out + static_cast<std::size_t>(p) * 8);
        });
    }
}

// ErrorBounds::subTexel of e's tree, from the rings' patterns.
void addSubTexel(ErrorBounds& e, const PatchTree& tree, const Heightmap& map, const RingPatterns& rings, unsigned threads) {
    e.subTexelLevels = subTexelLevels(tree, e.maxSegments);
    e.subTexel.assign(std::size_t(subTexelFloats(tree, e.maxSegments)), std::numeric_limits<float>::infinity());
    e.subTexelPairs.clear();
    e.subTexelSide.clear();
    if (e.subTexelLevels == 0) return;
    const bool data = e.reference == ErrorReference::Data;
    std::size_t next = std::size_t(patchesBelow(tree, e.subTexelLevels)) * 8;
    measureRoughnessOf(e, tree, map, threads);
    for (int k = 0; k < e.subTexelLevels; ++k) {
        const int n = tree.levels[std::size_t(k)].patchTexels, m = e.maxSegments / n;
        e.subTexelSide.push_back(n);
        e.subTexelPairs.push_back(int(next));
        for (int side = 0; side < 4; ++side)
            for (int a = 1; a <= m; ++a)
                for (int outer = 1; outer <= e.maxSegments; ++outer) {
                    const std::vector<RingTriangle>* strip = outer == a * n ? nullptr : rings.strip(side, outer, a * n);
                    // Against the data only a segment per texel is a candidate, its strip a
                    // quarter of the row's twist further off (the data departs from the
                    // bilinear surface by at most that in the row).
                    if (!strip || (data && a > 1)) continue;
                    const StripCoefficients c = RingPatterns::coefficientsOf(*strip, side, a * n, n);
                    const std::size_t at = next + std::size_t(((side * m + a - 1) * e.maxSegments + outer - 1) * 2);
                    e.subTexel[at] = c.bend;
                    e.subTexel[at + 1] = c.twist + (data ? 0.25f : 0.0f);
                }
        next += std::size_t(4 * m * e.maxSegments * 2);
    }
}

}  // namespace

std::int64_t ErrorBounds::bytes() const {
    std::int64_t n = 0;
    for (const auto* t : {&edgeError, &edgeMinMax, &edgeShift, &interiorError, &quarterError, &quarterMinMax, &ringWindowError, &ringError, &subTexel,
                          &patchBounds})
        n += static_cast<std::int64_t>(t->size() * sizeof(float));
    return n + static_cast<std::int64_t>((edges.size() * sizeof(EdgeIds)) + edgeBase.size() * sizeof(int) +
                                         ringBase.size() * sizeof(std::int64_t) + (ringInner.size() + pyramid.size()) * sizeof(int) +
                                         (subTexelPairs.size() + subTexelSide.size()) * sizeof(int));
}

int exactRingLevels(const PatchTree& tree) {
    int levels = 0;
    while (levels < tree.levelCount() && tree.levels[std::size_t(levels)].patchTexels <= kExactRingTexels) ++levels;
    return levels;
}

int ringInnerLevels(const PatchTree& tree, int level, int maxInner) {
    return std::max(1, std::min({maxInner, measuredSegments(tree, level, maxInner), tree.levels[std::size_t(level)].patchTexels - 1}));
}

int subTexelLevels(const PatchTree& tree, int maxSegments) {
    int levels = 0;
    while (levels < exactRingLevels(tree) && tree.levels[std::size_t(levels)].patchTexels <= maxSegments) ++levels;
    return levels;
}

std::vector<std::array<int, 2>> subTexelJoins(const PatchTree& tree, int maxSegments) {
    std::vector<std::array<int, 2>> pairs;
    for (int k = 0; k < subTexelLevels(tree, maxSegments); ++k) {
        const int n = tree.levels[std::size_t(k)].patchTexels;
        // At a segment per texel every other edge level (a 2:1 join takes any); finer, the
        // multiples of n (the only sub-texel levels an edge or an interior takes).
        for (int inner = n; inner <= maxSegments; inner += n)
            for (int outer = inner == n ? 1 : n; outer <= maxSegments; outer += inner == n ? 1 : n)
                if (outer != inner && std::find(pairs.begin(), pairs.end(), std::array<int, 2>{outer, inner}) == pairs.end())
                    pairs.push_back({outer, inner});
    }
    return pairs;
}

std::int64_t subTexelFloats(const PatchTree& tree, int maxSegments) {
    const int levels = subTexelLevels(tree, maxSegments);
    std::int64_t n = std::int64_t(patchesBelow(tree, levels)) * 8;
    for (int k = 0; k < levels; ++k) {
        const std::int64_t m = maxSegments / tree.levels[std::size_t(k)].patchTexels;
        n += 4 * m * maxSegments * 2;
    }
    return n;
}

int measuredSegments(const PatchTree& tree, int level, int maxSegments) {
    // A large patch above the base reads no count past kSplitLevel: the selection splits one that
    // needs more, and only asks whether one does.
    return level > 0 && tree.levels[std::size_t(level)].patchTexels > kFullTableTexels ? std::min(maxSegments, kSplitLevel) : maxSegments;
}

ErrorBounds ErrorBounds::build(const PatchTree& tree, const Heightmap& map, int maxSegments, unsigned threads,
                               const RingPatterns* rings, const BuildLimits& limits, bool pyramid, ErrorReference reference) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    ErrorBounds e;
    e.maxSegments = maxSegments;
    e.reference = reference;
    e.pyramid = pyramid ? pyramidLevels(tree, maxSegments) : std::vector<int>(std::size_t(tree.levelCount()), 0);
    const int edges = numberEdges(e, tree);
    // Presized, each level measured in place: growing the tables level by level copied them and
    // touched their pages twice.
    const auto patches = static_cast<std::size_t>(tree.patchCount()), m = static_cast<std::size_t>(maxSegments);
    constexpr float kInf = std::numeric_limits<float>::infinity();
    parallelAssign(e.edgeError, std::size_t(edges) * m, 0.0f, threads);
    e.edgeMinMax.assign(std::size_t(edges) * 2, 0.0f);
    e.edgeShift.assign(std::size_t(edges), 0.0f);
    parallelAssign(e.interiorError, patches * m, kInf, threads);
    parallelAssign(e.quarterError, patches * 4 * m, kInf, threads);
    e.quarterMinMax.assign(patches * 8, 0.0f);
    e.patchBounds.assign(patches * 8, 0.0f);
    measureLevels(e, tree, map, threads, limits.roundFloats);
    parallelAssign(e.ringWindowError, e.interiorError.size(), kInf, threads);
    e.windowsFrom = rings ? exactRingLevels(tree) : 0;
    measureWindows(e, tree, map, threads, limits.summedTexels, e.windowsFrom, tree.levelCount());
    e.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (rings) e.addRings(tree, map, *rings, threads, limits);
    return e;
}

void ErrorBounds::addWindows(const PatchTree& tree, const Heightmap& map, unsigned threads, const BuildLimits& limits) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    measureWindows(*this, tree, map, threads, limits.summedTexels, 0, windowsFrom);
    windowsFrom = 0;
    buildMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

ErrorBounds ErrorBounds::buildPatchBounds(const PatchTree& tree, const Heightmap& map, unsigned threads) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    ErrorBounds e;
    e.maxSegments = 0;
    e.patchBounds.assign(static_cast<std::size_t>(tree.patchCount()) * 8, 0.0f);
    numberEdges(e, tree);
    measurePatchBounds(e, tree, map, threads);
    e.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return e;
}

void ErrorBounds::addRings(const PatchTree& tree, const Heightmap& map, const RingPatterns& rings, unsigned threads,
                           const BuildLimits& limits) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    ringLevels = exactRingLevels(tree);
    ringBase.clear();
    ringInner.clear();
    std::size_t size = 0;
    for (int k = 0; k < ringLevels; ++k) {
        ringBase.push_back(static_cast<std::int64_t>(size));
        ringInner.push_back(ringInnerLevels(tree, k, rings.maxInner));
        size += static_cast<std::size_t>(tree.levels[std::size_t(k)].patchCount()) * 4 * std::size_t(ringInner.back()) *
                std::size_t(RingPatterns::pairsPerInner());
    }
    parallelAssign(ringError, size, std::numeric_limits<float>::infinity(), threads);
    measureRingLevels(*this, tree, map, rings, threads, limits.roundFloats);
    addSubTexel(*this, tree, map, rings, threads);
    buildMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<TableSpan> regionSpans(const ErrorBounds& e, const PatchTree& tree, const TexelRect& region, TreeLevels levels) {
    std::vector<TableSpan> spans;
    const auto add = [&](ErrorBounds::Table ErrorBounds::* table, std::size_t first, std::size_t count) {
        if (count > 0 && first + count <= (e.*table).size()) spans.push_back({table, first, count});
    };
    const auto m = std::size_t(e.maxSegments);
    for (int k = levels.from; k < std::min(levels.to, tree.levelCount()); ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        // The patch rows within a texel of the region (rows are whole: a row's other patches are
        // copied unchanged).
        int z0 = grid.patchesZ, z1 = -1;
        for (int pz = 0; pz < grid.patchesZ; ++pz) {
            const PatchBox b = box(grid, pz * grid.patchesX);
            if (touches(&region, 0, b.z0, region.x1, b.z1)) z0 = std::min(z0, pz), z1 = pz;
        }
        if (z1 < 0) continue;
        const auto base = std::size_t(tree.patchBase[std::size_t(k)]);
        const std::size_t first = base + std::size_t(z0) * std::size_t(grid.patchesX), count = std::size_t(z1 - z0 + 1) * std::size_t(grid.patchesX);
        add(&ErrorBounds::patchBounds, first * 8, count * 8);
        if (!e.hasTables()) continue;
        add(&ErrorBounds::interiorError, first * m, count * m);
        add(&ErrorBounds::ringWindowError, first * m, count * m);
        add(&ErrorBounds::quarterError, first * 4 * m, count * 4 * m);
        add(&ErrorBounds::quarterMinMax, first * 8, count * 8);
        const EdgeIds& ids = e.edges[std::size_t(k)];
        const auto edge0 = std::size_t(e.edgeBase[std::size_t(k)]);
        // Edges along x: rows z0..z1 + 1; along z: rows z0..z1, each of patchesX + 1.
        const std::size_t ax = edge0 + std::size_t(ids.alongX(0, z0)), axCount = std::size_t(z1 - z0 + 2) * std::size_t(grid.patchesX);
        const std::size_t az = edge0 + std::size_t(ids.alongZ(0, z0)), azCount = std::size_t(z1 - z0 + 1) * std::size_t(grid.patchesX + 1);
        for (const auto& [at, n] : {std::pair{ax, axCount}, std::pair{az, azCount}}) {
            add(&ErrorBounds::edgeError, at * m, n * m);
            add(&ErrorBounds::edgeMinMax, at * 2, n * 2);
            add(&ErrorBounds::edgeShift, at, n);
        }
        if (e.exactRings(k) && e.exactRings()) {
            const auto pairs = std::size_t(e.ringInner[std::size_t(k)] * RingPatterns::pairsPerInner());
            add(&ErrorBounds::ringError, std::size_t(e.ringBase[std::size_t(k)]) + (first - base) * 4 * pairs, count * 4 * pairs);
        }
        if (k < e.subTexelLevels) add(&ErrorBounds::subTexel, first * 8, count * 8);
    }
    return spans;
}

double ErrorBounds::remeasure(const PatchTree& tree, const Heightmap& map, const TexelRect& region, const RingPatterns* rings,
                              unsigned threads, const BuildLimits& limits, TreeLevels levels) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    if (!hasTables()) {
        measurePatchBounds(*this, tree, map, threads, &region, levels);
    } else {
        measureLevels(*this, tree, map, threads, limits.roundFloats, &region, levels);
        measureWindows(*this, tree, map, threads, limits.summedTexels, std::max(windowsFrom, levels.from), std::min(levels.to, tree.levelCount()),
                       &region);
        if (exactRings()) {
            TESSERA_CHECK(rings, "remeasuring exact ring tables needs the patterns they were measured with");
            measureRingLevels(*this, tree, map, *rings, threads, limits.roundFloats, &region, levels);
            measureRoughnessOf(*this, tree, map, threads, &region, levels);
        }
    }
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void ErrorBounds::invalidate(const PatchTree& tree, const Heightmap& map, const TexelRect& region, int from) {
    measurePatchBounds(*this, tree, map, 1, &region, {from, tree.levelCount()});
    if (!hasTables()) return;
    constexpr float kInf = std::numeric_limits<float>::infinity();
    const auto m = std::size_t(maxSegments);
    for (int k = from; k < tree.levelCount(); ++k) {
        TESSERA_CHECK(k >= ringLevels && k >= subTexelLevels, "level %d has rings or sub-texel joins: remeasure it instead", k);
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        const std::vector<char> touched = drawablePatches(tree, k, &region);
        const auto base = std::size_t(tree.patchBase[std::size_t(k)]);
        const EdgeIds& ids = edges[std::size_t(k)];
        for (int p = 0; p < grid.patchCount(); ++p) {
            if (!touched[std::size_t(p)]) continue;
            const std::size_t row = base + std::size_t(p);
            std::fill_n(interiorError.begin() + std::ptrdiff_t(row * m), m, kInf);
            std::fill_n(ringWindowError.begin() + std::ptrdiff_t(row * m), m, kInf);
            std::fill_n(quarterError.begin() + std::ptrdiff_t(row * 4 * m), 4 * m, kInf);
            for (const int id : ids.ofPatch(p % grid.patchesX, p / grid.patchesX))
                std::fill_n(edgeError.begin() + std::ptrdiff_t(std::size_t(edgeId(k, id)) * m), m, kInf);
        }
    }
}

}  // namespace tessera::terrain
