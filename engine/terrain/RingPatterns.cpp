// Selecting one edge's transition strip from a captured patch.
#include "engine/terrain/RingPatterns.h"

#include <algorithm>
#include <limits>

namespace tessera::terrain {
namespace {

// Distance of (u, v) from each GL outer edge: [0] u=0, [1] v=0, [2] u=1, [3] v=1.
std::array<float, 4> fromEdges(glm::vec2 p) { return {p.x, p.y, 1.0f - p.x, 1.0f - p.y}; }

}  // namespace

std::vector<RingTriangle> RingPatterns::stripOf(const std::vector<RingTriangle>& patch, int side) {
    float ring = std::numeric_limits<float>::infinity();
    for (const RingTriangle& t : patch)
        for (const glm::vec2& p : t.uv)
            if (const float d = fromEdges(p)[side]; d > 0.0f) ring = std::min(ring, d);
    std::vector<RingTriangle> strip;
    for (const RingTriangle& t : patch) {
        const auto d = fromEdges((t.uv[0] + t.uv[1] + t.uv[2]) / 3.0f);
        if (d[side] < ring && d[side] <= *std::min_element(d.begin(), d.end())) strip.push_back(t);
    }
    return strip;
}

}  // namespace tessera::terrain
