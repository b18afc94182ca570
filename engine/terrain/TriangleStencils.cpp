// Triangle stencils: the points of each group of triangles to measure, found once per patch size.
#include "engine/terrain/TriangleStencils.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "engine/core/WideLoops.h"

namespace tessera::terrain {
namespace {

using Row = TriangleStencils::Row;

// Where triangles over a patch of w x d texels may depart most from the reference, as rows handed
// to emit(row, point in texels).
class Overlay {
public:
    Overlay(int w, int d) : mW(w), mD(d) {}

    /// The texels under the triangle with corners p (texels) and vertices v.
    template <class Emit>
    void texelsUnder(const std::array<glm::vec2, 3>& p, const std::array<std::uint16_t, 3>& v, Emit emit) const {
        const float area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        if (area == 0.0f) return;
        const int xa = std::max(0, int(std::ceil(std::min({p[0].x, p[1].x, p[2].x}))));
        const int xb = std::min(mW, int(std::floor(std::max({p[0].x, p[1].x, p[2].x}))));
        const int za = std::max(0, int(std::ceil(std::min({p[0].y, p[1].y, p[2].y}))));
        const int zb = std::min(mD, int(std::floor(std::max({p[0].y, p[1].y, p[2].y}))));
        for (int z = za; z <= zb; ++z)
            for (int x = xa; x <= xb; ++x) {
                const auto edge = [&](int i, int j) {
                    return ((p[j].x - p[i].x) * (float(z) - p[i].y) - (float(x) - p[i].x) * (p[j].y - p[i].y)) / area;
                };
                const float l0 = edge(1, 2), l1 = edge(2, 0), l2 = edge(0, 1);
                constexpr float kOn = -1e-5f;  // texels on an edge belong to both triangles
                if (l0 < kOn || l1 < kOn || l2 < kOn) continue;
                const std::int32_t t = texel(x, z);
                emit(Row{{t, t, t}, {1.0f, 0.0f, 0.0f}, v, {l0, l1, l2}}, glm::vec2(float(x), float(z)));
            }
    }

    /// A vertex v at p, against the data under either diagonal of the texel cell it lies in.
    template <class Emit>
    void atVertex(glm::vec2 p, std::uint16_t v, Emit emit) const {
        const auto [x, fx] = cell(p.x, mW);
        const auto [z, fz] = cell(p.y, mD);
        const std::int32_t t00 = texel(x, z), t10 = t00 + 1, t01 = t00 + mW + 1, t11 = t01 + 1;
        const std::array<std::uint16_t, 3> only{v, v, v};
        const std::array<float, 3> one{1.0f, 0.0f, 0.0f};
        // Diagonal (0,0)-(1,1), then (1,0)-(0,1): the half of the cell the vertex lies in.
        emit(fx >= fz ? Row{{t00, t10, t11}, {1 - fx, fx - fz, fz}, only, one} : Row{{t00, t01, t11}, {1 - fz, fz - fx, fx}, only, one}, p);
        emit(fx + fz <= 1 ? Row{{t00, t10, t01}, {1 - fx - fz, fx, fz}, only, one}
                          : Row{{t11, t01, t10}, {fx + fz - 1, 1 - fx, 1 - fz}, only, one},
             p);
    }

    /// Where the side from vertex va at a to vb at b crosses a texel line (x or z whole) or a
    /// diagonal of a texel cell (x - z or x + z whole), strictly between its ends.
    template <class Emit>
    void alongSide(glm::vec2 a, glm::vec2 b, std::uint16_t va, std::uint16_t vb, Emit emit) const {
        // Lines f(p) = k for whole k, and the data along the line at p (false: off the patch).
        const auto crossings = [&](auto f, auto dataAt) {
            const float fa = f(a), fb = f(b);
            if (fa == fb) return;  // along the family: its crossings are the ends and texels
            for (int k = int(std::floor(std::min(fa, fb))) + 1; float(k) < std::max(fa, fb); ++k) {
                const float t = (float(k) - fa) / (fb - fa);
                const glm::vec2 p = a + (b - a) * t;
                Row r{{}, {}, {va, vb, va}, {1 - t, t, 0.0f}};
                if (dataAt(p, k, r)) emit(r, p);
            }
        };
        crossings([](glm::vec2 p) { return p.x; }, [&](glm::vec2 p, int k, Row& r) {
            const auto [z, f] = cell(p.y, mD);
            return along(r, texel(k, z), texel(k, z + 1), f);
        });
        crossings([](glm::vec2 p) { return p.y; }, [&](glm::vec2 p, int k, Row& r) {
            const auto [x, f] = cell(p.x, mW);
            return along(r, texel(x, k), texel(x + 1, k), f);
        });
        crossings([](glm::vec2 p) { return p.x - p.y; }, [&](glm::vec2 p, int k, Row& r) {
            const auto [x, f] = cell(p.x, mW);
            const int z = x - k;
            return z >= 0 && z < mD && along(r, texel(x, z), texel(x + 1, z + 1), f);
        });
        crossings([](glm::vec2 p) { return p.x + p.y; }, [&](glm::vec2 p, int k, Row& r) {
            const auto [x, f] = cell(p.x, mW);
            const int z = k - x - 1;
            return z >= 0 && z < mD && along(r, texel(x, z + 1), texel(x + 1, z), f);
        });
    }

private:
    std::int32_t texel(int x, int z) const { return z * (mW + 1) + x; }
    // The cell [i, i + 1] of n that holds coordinate c, and c's fraction across it.
    static std::pair<int, float> cell(float c, int n) {
        const int i = std::clamp(int(std::floor(c)), 0, n - 1);
        return {i, std::clamp(c - float(i), 0.0f, 1.0f)};
    }
    static bool along(Row& r, std::int32_t from, std::int32_t to, float f) {
        r.texel = {from, to, from};
        r.texelWeight = {1 - f, f, 0.0f};
        return true;
    }
    int mW, mD;
};

template <std::size_t n>
[[gnu::always_inline]] inline void measureLanes(const Row* begin, const Row* end, const PatchBatch& batch, const std::vector<float>& heights,
                                                float* worst) {
    std::array<float, n> acc{};
    for (const Row* r = begin; r != end; ++r) {
        const float* t0 = &batch.texels[static_cast<std::size_t>(r->texel[0]) * n];
        const float* t1 = &batch.texels[static_cast<std::size_t>(r->texel[1]) * n];
        const float* t2 = &batch.texels[static_cast<std::size_t>(r->texel[2]) * n];
        const float* a = &heights[static_cast<std::size_t>(r->vertex[0]) * n];
        const float* b = &heights[static_cast<std::size_t>(r->vertex[1]) * n];
        const float* c = &heights[static_cast<std::size_t>(r->vertex[2]) * n];
        const auto [ta, tb, tc] = r->texelWeight;
        const auto [wa, wb, wc] = r->vertexWeight;
        for (std::size_t i = 0; i < n; ++i) {
            const float e = std::fabs(ta * t0[i] + tb * t1[i] + tc * t2[i] - (wa * a[i] + wb * b[i] + wc * c[i]));
            acc[i] = acc[i] > e ? acc[i] : e;  // maxps, so that the loop vectorises
        }
    }
    std::copy(acc.begin(), acc.begin() + std::ptrdiff_t(batch.corners.size()), worst);
}

TESSERA_WIDE_LOOPS void measureBatch(const Row* begin, const Row* end, const PatchBatch& batch, const std::vector<float>& heights, float* worst) {
    if (batch.lanes == PatchBatch::kSize)
        measureLanes<PatchBatch::kSize>(begin, end, batch, heights, worst);
    else
        measureLanes<PatchBatch::kFewLanes>(begin, end, batch, heights, worst);
}

}  // namespace

TriangleStencils TriangleStencils::strips(std::span<const std::vector<RingTriangle>> strips, int width, int depth, ErrorReference reference) {
    TriangleStencils s;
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
    const Overlay overlay(width, depth);
    // A strip's vertices and sides once each, though its triangles share them.
    std::unordered_set<std::uint32_t> vertexDone, sideDone;
    const auto walk = [&](auto emit, auto group) {
        for (const auto& strip : strips) {
            group();
            vertexDone.clear();
            sideDone.clear();
            for (const RingTriangle& t : strip) {
                std::array<glm::vec2, 3> p;
                for (std::size_t i = 0; i < 3; ++i) p[i] = {t.uv[i].x * float(width), t.uv[i].y * float(depth)};
                const std::array<std::uint16_t, 3> v{vertexOf(t.uv[0]), vertexOf(t.uv[1]), vertexOf(t.uv[2])};
                overlay.texelsUnder(p, v, emit);
                if (reference == ErrorReference::Surface) continue;
                for (std::size_t i = 0; i < 3; ++i) {
                    const std::size_t j = (i + 1) % 3;
                    if (vertexDone.insert(v[i]).second) overlay.atVertex(p[i], v[i], emit);
                    if (sideDone.insert(std::uint32_t(std::min(v[i], v[j])) << 16 | std::max(v[i], v[j])).second)
                        overlay.alongSide(p[i], p[j], v[i], v[j], emit);
                }
            }
        }
    };
    // Counted first and reserved: growing tens of megabytes copied them.
    std::size_t count = 0;
    walk([&](const Row&, glm::vec2) { ++count; }, [] {});
    s.rows.reserve(count);
    walk([&](const Row& r, glm::vec2) { s.rows.push_back(r); }, [&] { s.groupBegin.push_back(s.rows.size()); });
    s.groupBegin.push_back(s.rows.size());
    return s;
}

TriangleStencils TriangleStencils::gridAgainstData(int width, int depth, int s) {
    TriangleStencils g;
    g.width = width;
    g.depth = depth;
    const auto id = [&](int i, int j) { return static_cast<std::uint16_t>(j * (s + 1) + i); };
    const auto at = [&](int i, int j) { return glm::vec2(float(width) * float(i) / float(s), float(depth) * float(j) / float(s)); };
    for (int j = 0; j <= s; ++j)
        for (int i = 0; i <= s; ++i) g.vertices.emplace_back(float(i) / float(s), float(j) / float(s));
    std::array<std::vector<Row>, 4> quarters;
    const float xm = float(width / 2), zm = float(depth / 2);
    const auto emit = [&](const Row& r, glm::vec2 p) {
        for (int q = 0; q < 4; ++q)
            if ((q & 1 ? p.x >= xm : p.x <= xm) && (q & 2 ? p.y >= zm : p.y <= zm)) quarters[std::size_t(q)].push_back(r);
    };
    const Overlay overlay(width, depth);
    for (int j = 0; j <= s; ++j)
        for (int i = 0; i <= s; ++i) {
            overlay.atVertex(at(i, j), id(i, j), emit);
            if (i < s) overlay.alongSide(at(i, j), at(i + 1, j), id(i, j), id(i + 1, j), emit);
            if (j < s) overlay.alongSide(at(i, j), at(i, j + 1), id(i, j), id(i, j + 1), emit);
            if (i == s || j == s) continue;
            // Both triangulations of the cell: both its diagonals.
            overlay.alongSide(at(i, j), at(i + 1, j + 1), id(i, j), id(i + 1, j + 1), emit);
            overlay.alongSide(at(i + 1, j), at(i, j + 1), id(i + 1, j), id(i, j + 1), emit);
        }
    for (const std::vector<Row>& q : quarters) {
        g.groupBegin.push_back(g.rows.size());
        g.rows.insert(g.rows.end(), q.begin(), q.end());
    }
    g.groupBegin.push_back(g.rows.size());
    return g;
}

std::vector<float> TriangleStencils::sampleVertices(const PatchBatch& batch) const {
    const auto lanes = static_cast<std::size_t>(batch.lanes);
    std::vector<float> heights(vertices.size() * lanes);
    for (std::size_t v = 0; v < vertices.size(); ++v)
        batch.sample(vertices[v].x * float(width), vertices[v].y * float(depth), &heights[v * lanes], batch.step);
    return heights;
}

void TriangleStencils::measure(int group, const PatchBatch& batch, const std::vector<float>& heights, float* worst) const {
    const Row* first = rows.data();
    measureBatch(first + groupBegin[std::size_t(group)], first + groupBegin[std::size_t(group) + 1], batch, heights, worst);
}

}  // namespace tessera::terrain
