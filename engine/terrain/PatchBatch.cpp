// Batches of patches and the regular grid's measure over them.
#include "engine/terrain/PatchBatch.h"

#include <algorithm>
#include <cmath>

#include "engine/core/WideLoops.h"
#include "engine/terrain/TriangleStencils.h"

namespace tessera::terrain {

void PatchBatch::gather(const Heightmap& map) {
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::ivec2 c = corners[i];
        std::size_t at = i;
        for (int z = 0; z <= depth; ++z)
            for (int x = 0; x <= width; ++x, at += std::size_t(lanes)) texels[at] = map.at(c.x + x, c.y + z);
    }
}

void PatchBatch::sample(float x, float z, float* out, int step) const {
    const int x0 = std::min(static_cast<int>(x) / step * step, width - step), z0 = std::min(static_cast<int>(z) / step * step, depth - step);
    const float fx = (x - float(x0)) / float(step), fz = (z - float(z0)) / float(step);
    const float* t00 = &texels[(static_cast<std::size_t>(z0) * (width + 1) + x0) * lanes];
    const float* t10 = t00 + static_cast<std::size_t>(step) * lanes;
    const float* t01 = t00 + static_cast<std::size_t>(width + 1) * step * lanes;
    const float* t11 = t01 + static_cast<std::size_t>(step) * lanes;
    for (int i = 0; i < lanes; ++i) {
        const float top = t00[i] + (t10[i] - t00[i]) * fx, bottom = t01[i] + (t11[i] - t01[i]) * fx;
        out[i] = top + (bottom - top) * fz;
    }
}

namespace {

// One triangulation's plane over a texel: base + (p1 - q1) f1 + (p2 - q2) f2 at the grid corners
// chosen for the texel (the same for every patch of the batch).
struct Plane {
    const float *base, *p1, *q1, *p2, *q2;
    float f1, f2;
};

template <int n>
[[gnu::always_inline]] inline std::array<PatchBatch::Lanes, 4> measureGridLanes(const PatchBatch& batch, int s, bool departures) {
    const int w = batch.width, d = batch.depth;
    const auto row = static_cast<std::size_t>(s + 1) * n;
    std::vector<float> grid(row * static_cast<std::size_t>(s + 1));
    std::array<float, n> departure{}, own;
    for (int j = 0; j <= s; ++j)
        for (int i = 0; i <= s; ++i) {
            const float x = float(w) * float(i) / float(s), z = float(d) * float(j) / float(s);
            float* at = &grid[std::size_t(j) * row + std::size_t(i) * n];
            batch.sample(x, z, at, batch.step);
            if (batch.step == 1 || !departures) continue;
            batch.sample(x, z, own.data());
            for (int k = 0; k < n; ++k) departure[k] = std::max(departure[k], std::fabs(at[k] - own[k]));
        }
    std::vector<int> cells(static_cast<std::size_t>(w + 1));
    std::vector<float> fus(static_cast<std::size_t>(w + 1));
    for (int x = 0; x <= w; ++x) {
        const float u = float(x) / float(w) * float(s);
        cells[std::size_t(x)] = std::min(static_cast<int>(u), s - 1);
        fus[std::size_t(x)] = u - float(cells[std::size_t(x)]);
    }
    const int xm = w / 2, zm = d / 2;
    std::array<PatchBatch::Lanes, 4> worst{};
    for (auto& quarter : worst) std::copy(departure.begin(), departure.end(), quarter.begin());
    for (int z = 0; z <= d; ++z) {
        const float v = float(z) / float(d) * float(s);
        const int j = std::min(static_cast<int>(v), s - 1);
        const float fv = v - float(j);
        const float* top = &grid[std::size_t(j) * row];
        const float* bottom = top + row;
        std::array<float, n> west{}, east{};  // the row's worst in the low-x and high-x quarters
        for (int x = 0; x <= w; ++x) {
            const float fu = fus[std::size_t(x)];
            const float* g00 = top + std::size_t(cells[std::size_t(x)]) * n;
            const float *g10 = g00 + n, *g01 = bottom + (g00 - top), *g11 = g01 + n;
            // Diagonal (0,0)-(1,1), then diagonal (1,0)-(0,1): the triangle the texel lies in.
            const Plane a = fu >= fv ? Plane{g00, g10, g00, g11, g10, fu, fv} : Plane{g00, g11, g01, g01, g00, fu, fv};
            const Plane c = fu + fv <= 1.0f ? Plane{g00, g10, g00, g01, g00, fu, fv} : Plane{g11, g01, g11, g10, g11, 1 - fu, 1 - fv};
            const float* h = &batch.texels[(static_cast<std::size_t>(z) * (w + 1) + x) * n];
            std::array<float, n> e;
#pragma omp simd
            for (int i = 0; i < n; ++i) {
                const float ea = std::fabs(h[i] - (a.base[i] + (a.p1[i] - a.q1[i]) * a.f1 + (a.p2[i] - a.q2[i]) * a.f2));
                const float ec = std::fabs(h[i] - (c.base[i] + (c.p1[i] - c.q1[i]) * c.f1 + (c.p2[i] - c.q2[i]) * c.f2));
                e[i] = ea > ec ? ea : ec;
            }
            if (x <= xm) {
#pragma omp simd
                for (int i = 0; i < n; ++i) west[i] = west[i] > e[i] ? west[i] : e[i];
            }
            if (x >= xm) {
#pragma omp simd
                for (int i = 0; i < n; ++i) east[i] = east[i] > e[i] ? east[i] : e[i];
            }
        }
        const auto fold = [](PatchBatch::Lanes& into, const std::array<float, n>& from) {
            for (int i = 0; i < n; ++i) into[i] = into[i] > from[i] ? into[i] : from[i];
        };
        if (z <= zm) fold(worst[0], west), fold(worst[1], east);
        if (z >= zm) fold(worst[2], west), fold(worst[3], east);
    }
    return worst;
}

// Multi-versioned here, behind the plain measureGrid (Clang's clones resolve only where every
// declaration carries the attribute).
TESSERA_WIDE_LOOPS std::array<PatchBatch::Lanes, 4> measureGridWide(const PatchBatch& batch, int s, bool departures) {
    return batch.lanes == PatchBatch::kSize ? measureGridLanes<PatchBatch::kSize>(batch, s, departures)
                                            : measureGridLanes<PatchBatch::kFewLanes>(batch, s, departures);
}

}  // namespace

std::array<PatchBatch::Lanes, 4> measureGrid(const PatchBatch& batch, int s, const TriangleStencils* againstData) {
    // Against the data the vertices are measured exactly, so no departure is added.
    std::array<PatchBatch::Lanes, 4> worst = measureGridWide(batch, s, !againstData);
    if (!againstData) return worst;
    const std::vector<float> heights = againstData->sampleVertices(batch);
    for (int q = 0; q < 4; ++q) {
        PatchBatch::Lanes between{};
        againstData->measure(q, batch, heights, between.data());
        for (int i = 0; i < PatchBatch::kSize; ++i) worst[std::size_t(q)][std::size_t(i)] = std::max(worst[std::size_t(q)][std::size_t(i)], between[std::size_t(i)]);
    }
    return worst;
}

}  // namespace tessera::terrain
