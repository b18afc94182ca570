// Error tables. Along an edge both the true surface and the tessellated one are piecewise linear
// between texels and vertices, so the largest gap lies on a texel: measuring at texels is exact.
// Inside a patch the tessellator's diagonals are not known, so each texel takes the larger error
// of the two triangulations of its grid cell, kept per quarter of the patch. The transition rings
// next to the edges are measured exactly from the driver's own strips (measureStrip) where those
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
#include <thread>

#include <glm/geometric.hpp>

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

// The grid measure, its maximum in each quarter of the patch.
std::array<float, 4> measureInterior(const Heightmap& map, const PatchBox& b, int s) {
    const float w = float(b.x1 - b.x0), d = float(b.z1 - b.z0);
    std::vector<float> grid(static_cast<std::size_t>(s + 1) * (s + 1));
    for (int j = 0; j <= s; ++j)
        for (int i = 0; i <= s; ++i)
            grid[static_cast<std::size_t>(j) * (s + 1) + i] = map.sample(b.x0 + w * i / s, b.z0 + d * j / s);
    std::array<float, 4> worst{};
    for (int z = b.z0; z <= b.z1; ++z) {
        for (int x = b.x0; x <= b.x1; ++x) {
            const float u = (x - b.x0) / w * s, v = (z - b.z0) / d * s;
            const int i = std::min(static_cast<int>(u), s - 1), j = std::min(static_cast<int>(v), s - 1);
            const float fu = u - i, fv = v - j;
            const auto g = [&](int di, int dj) { return grid[static_cast<std::size_t>(j + dj) * (s + 1) + i + di]; };
            // Diagonal (0,0)-(1,1) and diagonal (1,0)-(0,1).
            const float a = fu >= fv ? g(0, 0) + (g(1, 0) - g(0, 0)) * fu + (g(1, 1) - g(1, 0)) * fv
                                     : g(0, 0) + (g(1, 1) - g(0, 1)) * fu + (g(0, 1) - g(0, 0)) * fv;
            const float c = fu + fv <= 1.0f ? g(0, 0) + (g(1, 0) - g(0, 0)) * fu + (g(0, 1) - g(0, 0)) * fv
                                            : g(1, 1) + (g(0, 1) - g(1, 1)) * (1 - fu) + (g(1, 0) - g(1, 1)) * (1 - fv);
            const float h = map.at(x, z), e = std::max(std::fabs(h - a), std::fabs(h - c));
            const int xm = (b.x0 + b.x1) / 2, zm = (b.z0 + b.z1) / 2;
            for (int q = 0; q < 4; ++q) {
                const bool east = q & 1, south = q & 2;
                if ((east ? x >= xm : x <= xm) && (south ? z >= zm : z <= zm)) worst[q] = std::max(worst[q], e);
            }
        }
    }
    return worst;
}

// A window of texels [x0,x1] x [z0,z1] beside an edge, with its least-squares plane: the largest
// distance of any texel from the plane, and of the texels on the rows (or columns) where ring
// vertices can sit, the edge's own line and the two lines around the first inner ring.
struct Residual {
    float all = 0.0f, vertexLines = 0.0f;
};

Residual planeResidual(const Heightmap& map, int x0, int z0, int x1, int z1, bool alongX, int edgeLine, int ringLine) {
    double n = 0, sx = 0, sz = 0, sh = 0, sxx = 0, sxz = 0, szz = 0, sxh = 0, szh = 0;
    for (int z = z0; z <= z1; ++z)
        for (int x = x0; x <= x1; ++x) {
            const double h = map.at(x, z), u = x - x0, v = z - z0;
            n += 1, sx += u, sz += v, sh += h, sxx += u * u, sxz += u * v, szz += v * v, sxh += u * h, szh += v * h;
        }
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
    for (int z = z0; z <= z1; ++z)
        for (int x = x0; x <= x1; ++x) {
            const float e = static_cast<float>(std::fabs(map.at(x, z) - (coef[0] + coef[1] * (x - x0) + coef[2] * (z - z0))));
            res.all = std::max(res.all, e);
            const int line = alongX ? z : x;
            if (line == edgeLine || line == ringLine || line == ringLine + 1) res.vertexLines = std::max(res.vertexLines, e);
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
float measureRing(const Heightmap& map, const PatchBox& b, int s) {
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
                          bound(planeResidual(map, xa, b.z0, xb, std::min(b.z1, b.z0 + depthZ), true, b.z0, b.z0 + ringZ)),
                          bound(planeResidual(map, xa, std::max(b.z0, b.z1 - depthZ), xb, b.z1, true, b.z1, b.z1 - ringZ - 1)),
                          bound(planeResidual(map, b.x0, za, std::min(b.x1, b.x0 + depthX), zb, false, b.x0, b.x0 + ringX)),
                          bound(planeResidual(map, std::max(b.x0, b.x1 - depthX), za, b.x1, zb, false, b.x1, b.x1 - ringX - 1))});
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

// The largest error at texels of a side's strip triangles (u, v in the patch) against the surface
// their vertices sample.
float measureStrip(const Heightmap& map, const PatchBox& b, const std::vector<RingTriangle>& strip) {
    const float w = float(b.x1 - b.x0), d = float(b.z1 - b.z0);
    float worst = 0.0f;
    for (const RingTriangle& t : strip) {
        glm::vec2 p[3];
        for (int i = 0; i < 3; ++i) p[i] = {b.x0 + t.uv[i].x * w, b.z0 + t.uv[i].y * d};
        const float area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        const int xa = std::max(b.x0, int(std::ceil(std::min({p[0].x, p[1].x, p[2].x}))));
        const int xb = std::min(b.x1, int(std::floor(std::max({p[0].x, p[1].x, p[2].x}))));
        const int za = std::max(b.z0, int(std::ceil(std::min({p[0].y, p[1].y, p[2].y}))));
        const int zb = std::min(b.z1, int(std::floor(std::max({p[0].y, p[1].y, p[2].y}))));
        if (area == 0.0f || xa > xb || za > zb) continue;  // no texel under it: most strips' thin triangles
        float h[3];
        for (int i = 0; i < 3; ++i) h[i] = map.sample(p[i].x, p[i].y);
        for (int z = za; z <= zb; ++z)
            for (int x = xa; x <= xb; ++x) {
                const auto edge = [&](int i, int j) {
                    return ((p[j].x - p[i].x) * (float(z) - p[i].y) - (float(x) - p[i].x) * (p[j].y - p[i].y)) / area;
                };
                const float l0 = edge(1, 2), l1 = edge(2, 0), l2 = edge(0, 1);
                constexpr float kOn = -1e-5f;  // texels on an edge belong to both triangles
                if (l0 < kOn || l1 < kOn || l2 < kOn) continue;
                worst = std::max(worst, std::fabs(map.at(x, z) - (l0 * h[0] + l1 * h[1] + l2 * h[2])));
            }
    }
    return worst;
}

}  // namespace

ErrorBounds ErrorBounds::build(const PatchGrid& grid, const Heightmap& map, int maxSegments, unsigned threads,
                               const RingPatterns* rings) {
    const auto start = std::chrono::steady_clock::now();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    ErrorBounds e;
    e.maxSegments = maxSegments;
    e.edges = {grid.patchesX, grid.patchesZ};
    const int edgeCount = e.edges.count();
    e.edgeError.assign(static_cast<std::size_t>(edgeCount) * maxSegments, 0.0f);
    e.edgeMinMax.assign(static_cast<std::size_t>(edgeCount) * 2, 0.0f);
    e.interiorError.assign(static_cast<std::size_t>(grid.patchCount()) * maxSegments, 0.0f);
    e.ringWindowError.assign(e.interiorError.size(), 0.0f);
    e.quarterError.assign(e.interiorError.size() * 4, 0.0f);
    e.quarterMinMax.assign(static_cast<std::size_t>(grid.patchCount()) * 8, 0.0f);
    if (rings) {
        e.ringPairs = rings->pairCount();
        e.ringMaxInner = rings->maxInner;
        e.ringError.assign(static_cast<std::size_t>(grid.patchCount()) * 4 * e.ringPairs, 0.0f);
    }
    e.patchBounds.assign(static_cast<std::size_t>(grid.patchCount()) * 8, 0.0f);

    // Each edge once, from its end points in texels.
    std::vector<std::array<int, 4>> edgeTexels(static_cast<std::size_t>(edgeCount));
    for (int p = 0; p < grid.patchCount(); ++p) {
        const PatchBox b = box(grid, p);
        const auto ids = e.edges.ofPatch(p % grid.patchesX, p / grid.patchesX);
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
                s <= texels || s % texels == 0 ? polylineError(h, s) : std::numeric_limits<float>::infinity();
    });
    parallelFor(grid.patchCount(), threads, [&](int p) {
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
        for (int s = 1; s <= maxSegments; ++s) {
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
            const auto measured = measureInterior(map, b, s);
            for (int q = 0; q < 4; ++q) quarter(q) = std::max(measured[q], partTwist[q]);
            e.interiorError[at] = std::max({quarter(0), quarter(1), quarter(2), quarter(3)});
            e.ringWindowError[at] = measureRing(map, b, s);
        }
        if (rings)
            for (int side = 0; side < 4; ++side)
                for (int inner = 1; inner <= rings->maxInner; ++inner)
                    for (int outer = inner - kRingBand; outer <= inner + kRingBand; ++outer) {
                        const int pair = rings->pairIndex(outer, inner);
                        if (pair < 0) continue;
                        e.ringError[(static_cast<std::size_t>(p) * 4 + side) * e.ringPairs + pair] =
                            std::max(measureStrip(map, b, rings->strips[side][static_cast<std::size_t>(pair)]), twist);
                    }
        measureBounds(map, b, &e.patchBounds[static_cast<std::size_t>(p) * 8]);
    });
    e.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return e;
}

}  // namespace tessera::terrain
