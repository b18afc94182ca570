// Ring stencils: the texel walk of each transition-strip triangle, done once per patch size.
#include "engine/terrain/RingStencils.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace tessera::terrain {

RingStencils RingStencils::build(const std::vector<std::vector<RingTriangle>>& strips, int width, int depth,
                                 const Heightmap& map) {
    RingStencils s;
    s.width = width;
    s.depth = depth;
    std::map<std::pair<float, float>, std::uint16_t> index;
    const auto vertexOf = [&](glm::vec2 uv) {
        const auto [at, fresh] = index.try_emplace({uv.x, uv.y}, static_cast<std::uint16_t>(s.vertices.size()));
        if (fresh) s.vertices.push_back(uv);
        return at->second;
    };
    const float w = float(width), d = float(depth);
    for (const auto& strip : strips) {
        std::vector<Row>& rows = s.rows.emplace_back();
        for (const RingTriangle& t : strip) {
            glm::vec2 p[3];
            for (int i = 0; i < 3; ++i) p[i] = {t.uv[i].x * w, t.uv[i].y * d};
            const float area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
            const int xa = std::max(0, int(std::ceil(std::min({p[0].x, p[1].x, p[2].x}))));
            const int xb = std::min(width, int(std::floor(std::max({p[0].x, p[1].x, p[2].x}))));
            const int za = std::max(0, int(std::ceil(std::min({p[0].y, p[1].y, p[2].y}))));
            const int zb = std::min(depth, int(std::floor(std::max({p[0].y, p[1].y, p[2].y}))));
            if (area == 0.0f || xa > xb || za > zb) continue;  // no texel under it: most strips' thin triangles
            const std::array<std::uint16_t, 3> v{vertexOf(t.uv[0]), vertexOf(t.uv[1]), vertexOf(t.uv[2])};
            for (int z = za; z <= zb; ++z)
                for (int x = xa; x <= xb; ++x) {
                    const auto edge = [&](int i, int j) {
                        return ((p[j].x - p[i].x) * (float(z) - p[i].y) - (float(x) - p[i].x) * (p[j].y - p[i].y)) / area;
                    };
                    const float l0 = edge(1, 2), l1 = edge(2, 0), l2 = edge(0, 1);
                    constexpr float kOn = -1e-5f;  // texels on an edge belong to both triangles
                    if (l0 < kOn || l1 < kOn || l2 < kOn) continue;
                    rows.push_back({z * map.width() + x, v, {l0, l1, l2}});
                }
        }
    }
    return s;
}

void RingStencils::sampleVertices(const Heightmap& map, int x0, int z0, std::vector<float>& heights) const {
    for (const glm::vec2& uv : vertices) heights.push_back(map.sample(x0 + uv.x * float(width), z0 + uv.y * float(depth)));
}

void RingStencils::measure(int strip, const Heightmap& map, const std::vector<std::size_t>& corner,
                           const std::vector<float>& heights, float* worst) const {
    const std::size_t count = corner.size(), stride = vertices.size();
    std::fill(worst, worst + count, 0.0f);
    for (const Row& r : rows[static_cast<std::size_t>(strip)])
        for (std::size_t i = 0; i < count; ++i) {
            const float* h = &heights[i * stride];
            const float surface = r.weight[0] * h[r.vertex[0]] + r.weight[1] * h[r.vertex[1]] + r.weight[2] * h[r.vertex[2]];
            worst[i] = std::max(worst[i], std::fabs(map.metres()[corner[i] + std::size_t(r.texel)] - surface));
        }
}

}  // namespace tessera::terrain
