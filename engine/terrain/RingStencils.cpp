// Ring stencils: the texel walk of each transition-strip triangle, done once per patch size.
#include "engine/terrain/RingStencils.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>

#include "engine/core/WideLoops.h"

namespace tessera::terrain {

RingStencils RingStencils::build(std::span<const std::vector<RingTriangle>> strips, int width, int depth) {
    RingStencils s;
    s.width = width;
    s.depth = depth;
    // Keyed by the bits of (u, v) (+ 0 folds -0 into 0): a vertex shared by strips has the same floats.
    std::unordered_map<std::uint64_t, std::uint16_t> index;
    const auto vertexOf = [&](glm::vec2 uv) {
        const std::uint64_t key = std::uint64_t(std::bit_cast<std::uint32_t>(uv.x + 0.0f)) << 32 | std::bit_cast<std::uint32_t>(uv.y + 0.0f);
        const auto [at, fresh] = index.try_emplace(key, static_cast<std::uint16_t>(s.vertices.size()));
        if (fresh) s.vertices.push_back(uv);
        return at->second;
    };
    // A triangle's corners in texels and the texels its bounding box holds (none: most strips'
    // thin triangles).
    struct Footprint {
        glm::vec2 p[3];
        float area;
        int xa, xb, za, zb;
        bool empty() const { return area == 0.0f || xa > xb || za > zb; }
    };
    const auto footprint = [&](const RingTriangle& t) {
        Footprint f;
        for (int i = 0; i < 3; ++i) f.p[i] = {t.uv[i].x * float(width), t.uv[i].y * float(depth)};
        const glm::vec2* p = f.p;
        f.area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        f.xa = std::max(0, int(std::ceil(std::min({p[0].x, p[1].x, p[2].x}))));
        f.xb = std::min(width, int(std::floor(std::max({p[0].x, p[1].x, p[2].x}))));
        f.za = std::max(0, int(std::ceil(std::min({p[0].y, p[1].y, p[2].y}))));
        f.zb = std::min(depth, int(std::floor(std::max({p[0].y, p[1].y, p[2].y}))));
        return f;
    };
    // Reserved for the boxes' texels, a bound on the rows: growing tens of megabytes copied them.
    std::size_t bound = 0;
    for (const auto& strip : strips)
        for (const RingTriangle& t : strip)
            if (const Footprint f = footprint(t); !f.empty()) bound += std::size_t(f.xb - f.xa + 1) * std::size_t(f.zb - f.za + 1);
    s.rows.reserve(bound);
    for (const auto& strip : strips) {
        s.stripBegin.push_back(s.rows.size());
        for (const RingTriangle& t : strip) {
            const Footprint f = footprint(t);
            if (f.empty()) continue;
            const glm::vec2* p = f.p;
            const std::array<std::uint16_t, 3> v{vertexOf(t.uv[0]), vertexOf(t.uv[1]), vertexOf(t.uv[2])};
            for (int z = f.za; z <= f.zb; ++z)
                for (int x = f.xa; x <= f.xb; ++x) {
                    const auto edge = [&](int i, int j) {
                        return ((p[j].x - p[i].x) * (float(z) - p[i].y) - (float(x) - p[i].x) * (p[j].y - p[i].y)) / f.area;
                    };
                    const float l0 = edge(1, 2), l1 = edge(2, 0), l2 = edge(0, 1);
                    constexpr float kOn = -1e-5f;  // texels on an edge belong to both triangles
                    if (l0 < kOn || l1 < kOn || l2 < kOn) continue;
                    s.rows.push_back({z * (width + 1) + x, v, {l0, l1, l2}});
                }
        }
    }
    s.stripBegin.push_back(s.rows.size());
    return s;
}

std::vector<float> RingStencils::sampleVertices(const PatchBatch& batch) const {
    const auto lanes = static_cast<std::size_t>(batch.lanes);
    std::vector<float> heights(vertices.size() * lanes);
    for (std::size_t v = 0; v < vertices.size(); ++v)
        batch.sample(vertices[v].x * float(width), vertices[v].y * float(depth), &heights[v * lanes]);
    return heights;
}

namespace {

template <std::size_t n>
[[gnu::always_inline]] inline void measureLanes(const RingStencils::Row* begin, const RingStencils::Row* end, const PatchBatch& batch,
                                                const std::vector<float>& heights, float* worst) {
    std::array<float, n> acc{};
    for (const RingStencils::Row* r = begin; r != end; ++r) {
        const float* t = &batch.texels[static_cast<std::size_t>(r->texel) * n];
        const float* a = &heights[static_cast<std::size_t>(r->vertex[0]) * n];
        const float* b = &heights[static_cast<std::size_t>(r->vertex[1]) * n];
        const float* c = &heights[static_cast<std::size_t>(r->vertex[2]) * n];
        const float wa = r->weight[0], wb = r->weight[1], wc = r->weight[2];
        for (std::size_t i = 0; i < n; ++i) {
            const float e = std::fabs(t[i] - (wa * a[i] + wb * b[i] + wc * c[i]));
            acc[i] = acc[i] > e ? acc[i] : e;  // maxps, so that the loop vectorises
        }
    }
    std::copy(acc.begin(), acc.begin() + std::ptrdiff_t(batch.corners.size()), worst);
}

TESSERA_WIDE_LOOPS void measureBatch(const RingStencils::Row* begin, const RingStencils::Row* end, const PatchBatch& batch,
                                     const std::vector<float>& heights, float* worst) {
    if (batch.lanes == PatchBatch::kSize)
        measureLanes<PatchBatch::kSize>(begin, end, batch, heights, worst);
    else
        measureLanes<PatchBatch::kFewLanes>(begin, end, batch, heights, worst);
}

}  // namespace

void RingStencils::measure(int strip, const PatchBatch& batch, const std::vector<float>& heights, float* worst) const {
    const Row* first = rows.data();
    measureBatch(first + stripBegin[std::size_t(strip)], first + stripBegin[std::size_t(strip) + 1], batch, heights, worst);
}

}  // namespace tessera::terrain
