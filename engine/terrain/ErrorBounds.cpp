// Error tables. Along an edge both the true surface and the tessellated one are piecewise linear
// between texels and vertices, so the largest gap lies on a texel: measuring at texels is exact.
// Inside a patch the tessellator's diagonals are not known, so each texel takes the larger error
// of the two triangulations of its grid cell, kept per quarter of the patch. The transition rings
// next to the edges are measured exactly from the driver's own strips (RingStencils) where those
// were captured, and bounded by windows (measureRing) for the rule without them. Between texels
// the bilinear surface departs from any planar triangle by its twist: at most
// |h00 + h11 - h10 - h01| / 4 over a texel cell at one segment per texel (the full-resolution
// floor), and 1/(m_u m_v) of that at m segments per texel along each side (the twist term scales
// with the triangle's area); entries are at least that, so levels finer than one segment per texel
// are chosen where the floor itself exceeds the target. Those are only the multiples of the patch's
// sides, where a vertex lies on every texel and the term is exact.
#include "engine/terrain/ErrorBounds.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include <glm/geometric.hpp>

#include "engine/terrain/RingStencils.h"

namespace tessera::terrain {
namespace {

// Max |h - polyline| for heights h[0..n] approximated by `segments` equal segments (vertices
// sampled linearly between texels, as the texture filter does).
float polylineError(const std::vector<float>& h, int segments) {
    const int n = static_cast<int>(h.size()) - 1;
    const auto at = [&](float t) {
        const int i = std::min(static_cast<int>(t), n - 1);
        return h[i] + (h[i + 1] - h[i]) * (t - i);
    };
    float worst = 0.0f;
    for (int i = 0; i <= n; ++i) {
        const float t = float(i) * segments / n;
        const int k = std::min(static_cast<int>(t), segments - 1);
        const float t0 = float(k) * n / segments, t1 = float(k + 1) * n / segments;
        const float h0 = at(t0), h1 = at(t1);
        const float f = (float(i) - t0) / (t1 - t0);
        worst = std::max(worst, std::fabs(h[i] - (h0 + (h1 - h0) * f)));
    }
    return worst;
}

struct PatchBox {
    int x0, z0, x1, z1;
};

PatchBox box(const PatchGrid& g, int p) {
    const glm::vec2 a = g.corners[static_cast<std::size_t>(p) * 4], b = g.corners[static_cast<std::size_t>(p) * 4 + 2];
    return {int(a.x), int(a.y), int(b.x), int(b.y)};
}

// The texel ranges of a patch's quarters, [0] x0..xm x z0..zm, [1] xm..x1 x z0..zm, [2] x0..xm x
// zm..z1, [3] xm..x1 x zm..z1: the middle lines belong to both sides.
std::array<PatchBox, 4> quarters(const PatchBox& b) {
    const int xm = (b.x0 + b.x1) / 2, zm = (b.z0 + b.z1) / 2;
    return {PatchBox{b.x0, b.z0, xm, zm}, PatchBox{xm, b.z0, b.x1, zm}, PatchBox{b.x0, zm, xm, b.z1},
            PatchBox{xm, zm, b.x1, b.z1}};
}

// The grid measure, its maximum in each quarter of the patch. Each column's cell and offset in
// it are the same on every row, so they are found once per count.
std::array<float, 4> measureInterior(const Heightmap& map, const PatchBox& b, int s) {
    const float w = float(b.x1 - b.x0), d = float(b.z1 - b.z0);
    const int columns = b.x1 - b.x0 + 1;
    std::vector<float> grid(static_cast<std::size_t>(s + 1) * (s + 1)), fus(static_cast<std::size_t>(columns));
    std::vector<int> cells(static_cast<std::size_t>(columns));
    for (int j = 0; j <= s; ++j)
        for (int i = 0; i <= s; ++i)
            grid[static_cast<std::size_t>(j) * (s + 1) + i] = map.sample(b.x0 + w * i / s, b.z0 + d * j / s);
    for (int x = b.x0; x <= b.x1; ++x) {
        const float u = (x - b.x0) / w * s;
        cells[std::size_t(x - b.x0)] = std::min(static_cast<int>(u), s - 1);
        fus[std::size_t(x - b.x0)] = u - cells[std::size_t(x - b.x0)];
    }
    const int xm = (b.x0 + b.x1) / 2, zm = (b.z0 + b.z1) / 2;
    std::array<float, 4> worst{};
    for (int z = b.z0; z <= b.z1; ++z) {
        const float v = (z - b.z0) / d * s;
        const int j = std::min(static_cast<int>(v), s - 1);
        const float fv = v - j;
        const float* top = &grid[static_cast<std::size_t>(j) * (s + 1)];
        const float* bottom = top + s + 1;
        float west = 0.0f, east = 0.0f;  // the row's worst in the low-x and high-x quarters
        for (int x = b.x0; x <= b.x1; ++x) {
            const int i = cells[std::size_t(x - b.x0)];
            const float fu = fus[std::size_t(x - b.x0)];
            const float g00 = top[i], g10 = top[i + 1], g01 = bottom[i], g11 = bottom[i + 1];
            // Diagonal (0,0)-(1,1) and diagonal (1,0)-(0,1).
            const float a = fu >= fv ? g00 + (g10 - g00) * fu + (g11 - g10) * fv : g00 + (g11 - g01) * fu + (g01 - g00) * fv;
            const float c = fu + fv <= 1.0f ? g00 + (g10 - g00) * fu + (g01 - g00) * fv
                                            : g11 + (g01 - g11) * (1 - fu) + (g10 - g11) * (1 - fv);
            const float h = map.at(x, z), e = std::max(std::fabs(h - a), std::fabs(h - c));
            if (x <= xm) west = std::max(west, e);
            if (x >= xm) east = std::max(east, e);
        }
        // The middle lines belong to the quarters on both sides.
        if (z <= zm) worst[0] = std::max(worst[0], west), worst[1] = std::max(worst[1], east);
        if (z >= zm) worst[2] = std::max(worst[2], west), worst[3] = std::max(worst[3], east);
    }
    return worst;
}

// A window of texels [x0,x1] x [z0,z1] beside an edge, with its least-squares plane: the largest
// distance of any texel from the plane, and of the texels on the rows (or columns) where ring
// vertices can sit, the edge's own line and the two lines around the first inner ring.
struct Residual {
    float all = 0.0f, vertexLines = 0.0f;
};

// Sums of h, x h and z h over a patch's texels (x, z from its low corner), summed-area style:
// any window's height moments in four lookups.
class Moments {
public:
    Moments(const Heightmap& map, const PatchBox& b) : mX0(b.x0), mZ0(b.z0), mStride(b.x1 - b.x0 + 2) {
        mSums.assign(static_cast<std::size_t>(mStride) * (b.z1 - b.z0 + 2), {});
        for (int z = b.z0; z <= b.z1; ++z)
            for (int x = b.x0; x <= b.x1; ++x) {
                const double h = map.at(x, z);
                const std::array<double, 3> own{h, (x - b.x0) * h, (z - b.z0) * h};
                for (int k = 0; k < 3; ++k)
                    at(x + 1, z + 1)[k] = own[k] + at(x, z + 1)[k] + at(x + 1, z)[k] - at(x, z)[k];
            }
    }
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
    int mX0, mZ0, mStride;
    std::vector<std::array<double, 3>> mSums;
};

Residual planeResidual(const Heightmap& map, const Moments& moments, int x0, int z0, int x1, int z1, bool alongX,
                       int edgeLine, int ringLine) {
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
    Residual res;
    const auto vertexLine = [&](int line) { return line == edgeLine || line == ringLine || line == ringLine + 1; };
    for (int z = z0; z <= z1; ++z) {
        const float* row = &map.metres()[static_cast<std::size_t>(z) * map.width()];
        const double base = coef[0] + coef[2] * (z - z0);
        float worst = 0.0f;
        for (int x = x0; x <= x1; ++x) {
            const float e = static_cast<float>(std::fabs(row[x] - (base + coef[1] * (x - x0))));
            worst = std::max(worst, e);
            if (!alongX && vertexLine(x)) res.vertexLines = std::max(res.vertexLines, e);
        }
        res.all = std::max(res.all, worst);
        if (alongX && vertexLine(z)) res.vertexLines = std::max(res.vertexLines, worst);
    }
    return res;
}

// The transition ring between each edge and an interior of s segments (the edge having at least
// s): its triangles join points on the edge to the first inner ring, 1/s in, and span at most
// 3/s along the edge. Every such triangle lies in one of these windows, 1/s deep and 4/s long,
// stepped by 1/s (an assumption on the D3D11 stitching that the benchmark's measurements check).
// Against the window's plane P the surface is within r and the triangle's
// vertices within r_v, so the triangle (linear between its vertices) departs from the surface by
// at most r + r_v.
float measureRing(const Heightmap& map, const PatchBox& b, const Moments& moments, int s) {
    const int w = b.x1 - b.x0, d = b.z1 - b.z0;
    // At a segment per texel or finer the ring lies in the first row of texel cells, where the
    // surface departs from any triangulation by the full-resolution floor alone.
    if (s >= std::max(w, d)) return 0.0f;
    const int depthX = std::max(1, (w + s - 1) / s), depthZ = std::max(1, (d + s - 1) / s);
    const int ringX = w / s, ringZ = d / s;  // the inner ring lies between this line and the next
    float worst = 0.0f;
    const auto bound = [](const Residual& r) { return r.all + r.vertexLines; };
    for (int k = -1; k < s; ++k) {
        const int xa = std::clamp(b.x0 + k * w / s, b.x0, b.x1), xb = std::clamp(b.x0 + (k + 4) * w / s + 1, b.x0, b.x1);
        const int za = std::clamp(b.z0 + k * d / s, b.z0, b.z1), zb = std::clamp(b.z0 + (k + 4) * d / s + 1, b.z0, b.z1);
        worst = std::max({worst,
                          bound(planeResidual(map, moments, xa, b.z0, xb, std::min(b.z1, b.z0 + depthZ), true, b.z0, b.z0 + ringZ)),
                          bound(planeResidual(map, moments, xa, std::max(b.z0, b.z1 - depthZ), xb, b.z1, true, b.z1, b.z1 - ringZ - 1)),
                          bound(planeResidual(map, moments, b.x0, za, std::min(b.x1, b.x0 + depthX), zb, false, b.x0, b.x0 + ringX)),
                          bound(planeResidual(map, moments, std::max(b.x0, b.x1 - depthX), za, b.x1, zb, false, b.x1, b.x1 - ringX - 1))});
    }
    return worst;
}

float cellFloor(const Heightmap& map, const PatchBox& b) {
    float worst = 0.0f;
    for (int z = b.z0; z < b.z1; ++z)
        for (int x = b.x0; x < b.x1; ++x)
            worst = std::max(worst, std::fabs(map.at(x, z) + map.at(x + 1, z + 1) - map.at(x + 1, z) - map.at(x, z + 1)));
    return worst * 0.25f;
}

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
    const float values[8] = {lo, hi, axis.x, axis.y, axis.z, alpha < 1.5f ? std::sin(alpha) : 2.0f, 0.0f, 0.0f};
    std::copy(values, values + 8, out);
}

template <class Work>
void parallelFor(int count, unsigned threads, Work work) {
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int i = static_cast<int>(t); i < count; i += static_cast<int>(threads)) work(i);
        });
    for (auto& th : pool) th.join();
}

// Every side's strip error for every tabulated (outer, inner) pair, at least the patch's twist, into
// one level's block of the ring table (`inner` inner levels a side). Patches of one size share their
// stencils (a grid has at most four sizes: whole patches and the shorter ones along its far sides)
// and are measured a RingBatch at a time, one job per batch and side. Entries the policy never
// reads stay infinite: from the patch's size across a strip on it does not look at that side (no
// texel lies inside the strip), and an inner level of one stands only beside outer levels of one.
void measureRings(const PatchGrid& grid, const std::vector<char>& drawable, const Heightmap& map, const RingPatterns& rings,
                  int inner, unsigned threads, const std::vector<float>& twists, float* ringError) {
    const auto sidePairs = static_cast<std::size_t>(inner * RingPatterns::pairsPerInner());
    constexpr std::size_t kBatch = RingBatch::kSize;
    std::map<std::pair<int, int>, std::vector<int>> bySize;
    for (int p = 0; p < grid.patchCount(); ++p) {
        if (!drawable[std::size_t(p)]) continue;
        const PatchBox b = box(grid, p);
        bySize[{b.x1 - b.x0, b.z1 - b.z0}].push_back(p);
    }
    struct Batch {
        std::size_t size;  // into sizes and stencils
        std::vector<int> patches;
    };
    std::vector<std::pair<int, int>> sizes;
    std::vector<Batch> batches;
    for (const auto& [size, patches] : bySize) {
        for (std::size_t i = 0; i < patches.size(); i += kBatch)
            batches.push_back({sizes.size(), std::vector<int>(patches.begin() + std::ptrdiff_t(i),
                                                              patches.begin() + std::ptrdiff_t(std::min(patches.size(), i + kBatch)))});
        sizes.push_back(size);
    }
    std::vector<std::array<RingStencils, 4>> stencils(sizes.size());
    parallelFor(int(sizes.size() * 4), threads, [&](int job) {
        const auto [w, d] = sizes[std::size_t(job / 4)];
        stencils[std::size_t(job / 4)][std::size_t(job % 4)] = RingStencils::build(rings.strips[std::size_t(job % 4)], w, d);
    });
    // Each batch's texels once, then its sides as separate jobs: a level of large patches has only
    // a few batches to share out.
    std::vector<RingBatch> gathered(batches.size());
    parallelFor(int(batches.size()), threads, [&](int id) {
        const Batch& batch = batches[std::size_t(id)];
        std::vector<glm::ivec2> corners;
        for (int p : batch.patches) {
            const PatchBox b = box(grid, p);
            corners.push_back({b.x0, b.z0});
        }
        const auto [w, d] = sizes[batch.size];
        gathered[std::size_t(id)] = RingBatch::gather(map, w, d, std::move(corners));
    });
    parallelFor(int(batches.size() * 4), threads, [&](int job) {
        const Batch& batch = batches[std::size_t(job / 4)];
        const RingBatch& measured = gathered[std::size_t(job / 4)];
        const int side = job % 4;
        const auto [w, d] = sizes[batch.size];
        const RingStencils& own = stencils[batch.size][std::size_t(side)];
        const std::vector<float> heights = own.sampleVertices(map, measured);
        float worst[kBatch];
        const auto store = [&](int outer, int in) {
            own.measure(rings.pairIndex(outer, in), measured, heights, worst);
            for (std::size_t i = 0; i < batch.patches.size(); ++i) {
                const auto p = static_cast<std::size_t>(batch.patches[i]);
                ringError[(p * 4 + std::size_t(side)) * sidePairs + std::size_t(RingPatterns::pairRow(outer, in))] =
                    std::max(worst[i], twists[p]);
            }
        };
        const int across = side % 2 == 0 ? w : d;
        if (across > 1) store(1, 1);  // an inner level of one stands only beside outer levels of one
        for (int in = 2; in <= std::min(inner, across - 1); ++in)
            for (int outer = in - kRingBand; outer <= in + kRingBand; ++outer)
                if (rings.pairIndex(outer, in) >= 0) store(outer, in);
    });
}

// Which patches of a level can be drawn (PatchTree::complete()); the others' tables stay infinite.
std::vector<char> drawablePatches(const PatchTree& tree, int level) {
    const PatchGrid& grid = tree.levels[std::size_t(level)];
    std::vector<char> drawable(static_cast<std::size_t>(grid.patchCount()));
    for (int p = 0; p < grid.patchCount(); ++p) drawable[std::size_t(p)] = tree.complete(level, p % grid.patchesX, p / grid.patchesX);
    return drawable;
}

// One level's window bounds (ErrorBounds::ringWindowError), its patch p's row at out + p * maxSegments.
void measureLevelWindows(const PatchGrid& grid, const std::vector<char>& drawable, const Heightmap& map, int maxSegments,
                         int measuredSegments, unsigned threads, float* out) {
    parallelFor(grid.patchCount(), threads, [&](int p) {
        if (!drawable[std::size_t(p)]) return;
        const PatchBox b = box(grid, p);
        const Moments moments(map, b);
        for (int s = 1; s <= measuredSegments; ++s)
            out[static_cast<std::size_t>(p) * maxSegments + s - 1] = measureRing(map, b, moments, s);
    });
}

// One level's tables but the rings and the window bounds, its edges numbered from 0. Above the
// base, a drawable patch's regular grid of 2m segments is its four children's grids of m (finer:
// the level below, and its grid), so those counts are taken from the children instead of measured
// again.
ErrorBounds buildLevel(const PatchGrid& grid, const std::vector<char>& drawable, const Heightmap& map, int maxSegments,
                       int measuredSegments, unsigned threads, const ErrorBounds* finer, const PatchGrid* finerGrid) {
    ErrorBounds e;
    e.maxSegments = maxSegments;
    const EdgeIds edges{grid.patchesX, grid.patchesZ};
    const int edgeCount = edges.count();
    e.edgeError.assign(static_cast<std::size_t>(edgeCount) * maxSegments, 0.0f);
    e.edgeMinMax.assign(static_cast<std::size_t>(edgeCount) * 2, 0.0f);
    e.interiorError.assign(static_cast<std::size_t>(grid.patchCount()) * maxSegments, std::numeric_limits<float>::infinity());
    e.quarterError.assign(e.interiorError.size() * 4, std::numeric_limits<float>::infinity());
    e.quarterMinMax.assign(static_cast<std::size_t>(grid.patchCount()) * 8, 0.0f);
    e.patchBounds.assign(static_cast<std::size_t>(grid.patchCount()) * 8, 0.0f);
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
    parallelFor(edgeCount, threads, [&](int id) {
        const auto [xa, za, xb, zb] = edgeTexels[id];
        std::vector<float> h;
        for (int x = xa, z = za;; x += (xb > xa), z += (zb > za)) {
            h.push_back(map.at(x, z));
            if (x == xb && z == zb) break;
        }
        const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
        e.edgeMinMax[static_cast<std::size_t>(id) * 2] = *lo;
        e.edgeMinMax[static_cast<std::size_t>(id) * 2 + 1] = *hi;
        // Finer than a segment per texel, only multiples of the edge's texels are candidates (as
        // for interiors), so that sub-texel edges and interiors can match.
        const int texels = static_cast<int>(h.size()) - 1;
        for (int s = 1; s <= maxSegments; ++s)
            e.edgeError[static_cast<std::size_t>(id) * maxSegments + s - 1] =
                s <= measuredSegments && (s <= texels || s % texels == 0) ? polylineError(h, s)
                                                                           : std::numeric_limits<float>::infinity();
    });
    parallelFor(grid.patchCount(), threads, [&](int p) {
        if (!drawable[std::size_t(p)]) return;
        const PatchBox b = box(grid, p);
        const float twist = cellFloor(map, b);
        const auto parts = quarters(b);
        std::array<float, 4> partTwist{};
        for (int q = 0; q < 4; ++q) {
            partTwist[q] = cellFloor(map, parts[q]);
            float lo = map.at(parts[q].x0, parts[q].z0), hi = lo;
            for (int z = parts[q].z0; z <= parts[q].z1; ++z)
                for (int x = parts[q].x0; x <= parts[q].x1; ++x) lo = std::min(lo, map.at(x, z)), hi = std::max(hi, map.at(x, z));
            e.quarterMinMax[(static_cast<std::size_t>(p) * 4 + q) * 2] = lo;
            e.quarterMinMax[(static_cast<std::size_t>(p) * 4 + q) * 2 + 1] = hi;
        }
        const int w = b.x1 - b.x0, d = b.z1 - b.z0;
        for (int s = 1; s <= measuredSegments; ++s) {
            const std::size_t at = static_cast<std::size_t>(p) * maxSegments + s - 1;
            const auto quarter = [&](int q) -> float& { return e.quarterError[(static_cast<std::size_t>(p) * 4 + q) * maxSegments + s - 1]; };
            if (s > std::max(w, d)) {
                // A vertex on every texel only at a multiple of both sides; the twist shrinks by
                // the segments per texel along each.
                const bool vertexOnEveryTexel = s % w == 0 && s % d == 0;
                const float shrink = vertexOnEveryTexel ? 1.0f / (float(s / w) * float(s / d)) : 0.0f;
                e.interiorError[at] = vertexOnEveryTexel ? twist * shrink : std::numeric_limits<float>::infinity();
                for (int q = 0; q < 4; ++q)
                    quarter(q) = vertexOnEveryTexel ? partTwist[q] * shrink : std::numeric_limits<float>::infinity();
                continue;
            }
            if (finer && s % 2 == 0) {
                const int px = p % grid.patchesX, pz = p / grid.patchesX;
                for (int q = 0; q < 4; ++q) {
                    const int child = (pz * 2 + (q >> 1)) * finerGrid->patchesX + px * 2 + (q & 1);
                    quarter(q) = finer->interiorError[static_cast<std::size_t>(child) * maxSegments + s / 2 - 1];
                }
            } else {
                const auto measured = measureInterior(map, b, s);
                for (int q = 0; q < 4; ++q) quarter(q) = std::max(measured[q], partTwist[q]);
            }
            e.interiorError[at] = std::max({quarter(0), quarter(1), quarter(2), quarter(3)});
        }
        measureBounds(map, b, &e.patchBounds[static_cast<std::size_t>(p) * 8]);
    });
    return e;
}

// The window bounds of levels from..to-1 of e's tree.
void measureWindows(ErrorBounds& e, const PatchTree& tree, const Heightmap& map, unsigned threads, int from, int to) {
    for (int k = from; k < to; ++k)
        measureLevelWindows(tree.levels[std::size_t(k)], drawablePatches(tree, k), map, e.maxSegments,
                            measuredSegments(tree, k, e.maxSegments), threads,
                            &e.ringWindowError[static_cast<std::size_t>(tree.patchBase[std::size_t(k)]) * e.maxSegments]);
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

std::int64_t ErrorBounds::bytes() const {
    std::int64_t n = 0;
    for (const auto* t : {&edgeError, &edgeMinMax, &interiorError, &quarterError, &quarterMinMax, &ringWindowError, &ringError, &patchBounds})
        n += static_cast<std::int64_t>(t->size() * sizeof(float));
    return n + static_cast<std::int64_t>((edges.size() * sizeof(EdgeIds)) + edgeBase.size() * sizeof(int) +
                                         ringBase.size() * sizeof(std::int64_t) + ringInner.size() * sizeof(int));
}

int exactRingLevels(const PatchTree& tree) {
    int levels = 0;
    while (levels < tree.levelCount() && tree.levels[std::size_t(levels)].patchTexels <= kExactRingTexels) ++levels;
    return levels;
}

int ringInnerLevels(const PatchTree& tree, int level, int maxInner) {
    return std::max(1, std::min({maxInner, measuredSegments(tree, level, maxInner), tree.levels[std::size_t(level)].patchTexels - 1}));
}

int measuredSegments(const PatchTree& tree, int level, int maxSegments) {
    // A large patch above the base reads no count past kSplitLevel: the selection splits one that
    // needs more, and only asks whether one does.
    return level > 0 && tree.levels[std::size_t(level)].patchTexels > kFullTableTexels ? std::min(maxSegments, kSplitLevel) : maxSegments;
}

ErrorBounds ErrorBounds::build(const PatchTree& tree, const Heightmap& map, int maxSegments, unsigned threads,
                               const RingPatterns* rings) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    ErrorBounds e;
    e.maxSegments = maxSegments;
    int edges = 0;
    ErrorBounds finer;
    for (int k = 0; k < tree.levelCount(); ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        ErrorBounds level = buildLevel(grid, drawablePatches(tree, k), map, maxSegments, measuredSegments(tree, k, maxSegments), threads,
                                       k > 0 ? &finer : nullptr, k > 0 ? &tree.levels[std::size_t(k - 1)] : nullptr);
        e.edges.push_back({grid.patchesX, grid.patchesZ});
        e.edgeBase.push_back(edges);
        edges += e.edges.back().count();
        append(e.edgeError, level.edgeError);
        append(e.edgeMinMax, level.edgeMinMax);
        append(e.interiorError, level.interiorError);
        append(e.quarterError, level.quarterError);
        append(e.quarterMinMax, level.quarterMinMax);
        append(e.patchBounds, level.patchBounds);
        finer = std::move(level);
    }
    e.ringWindowError.assign(e.interiorError.size(), std::numeric_limits<float>::infinity());
    e.windowsFrom = rings ? exactRingLevels(tree) : 0;
    measureWindows(e, tree, map, threads, e.windowsFrom, tree.levelCount());
    e.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (rings) e.addRings(tree, map, *rings, threads);
    return e;
}

void ErrorBounds::addWindows(const PatchTree& tree, const Heightmap& map, unsigned threads) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    measureWindows(*this, tree, map, threads, 0, windowsFrom);
    windowsFrom = 0;
    buildMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

ErrorBounds ErrorBounds::buildPatchBounds(const PatchTree& tree, const Heightmap& map, unsigned threads) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    ErrorBounds e;
    e.maxSegments = 0;
    e.patchBounds.assign(static_cast<std::size_t>(tree.patchCount()) * 8, 0.0f);
    int edges = 0;
    for (int k = 0; k < tree.levelCount(); ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        e.edges.push_back({grid.patchesX, grid.patchesZ});
        e.edgeBase.push_back(edges);
        edges += e.edges.back().count();
        const std::vector<char> drawable = drawablePatches(tree, k);
        float* out = &e.patchBounds[static_cast<std::size_t>(tree.patchBase[std::size_t(k)]) * 8];
        parallelFor(grid.patchCount(), threads, [&](int p) {
            if (drawable[std::size_t(p)]) measureBounds(map, box(grid, p), out + static_cast<std::size_t>(p) * 8);
        });
    }
    e.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return e;
}

void ErrorBounds::addRings(const PatchTree& tree, const Heightmap& map, const RingPatterns& rings, unsigned threads) {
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
    ringError.assign(size, std::numeric_limits<float>::infinity());
    for (int k = 0; k < ringLevels; ++k) {
        const PatchGrid& grid = tree.levels[std::size_t(k)];
        std::vector<float> twists(static_cast<std::size_t>(grid.patchCount()));
        parallelFor(grid.patchCount(), threads, [&](int p) { twists[std::size_t(p)] = cellFloor(map, box(grid, p)); });
        measureRings(grid, drawablePatches(tree, k), map, rings, ringInner[std::size_t(k)], threads, twists,
                     &ringError[std::size_t(ringBase[std::size_t(k)])]);
    }
    buildMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace tessera::terrain
