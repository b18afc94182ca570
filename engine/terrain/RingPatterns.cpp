// Selecting one edge's transition strip from a captured patch, and a strip's sub-texel coefficients.
#include "engine/terrain/RingPatterns.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::terrain {
namespace {

// Distance of (u, v) from each GL outer edge: [0] u=0, [1] v=0, [2] u=1, [3] v=1.
std::array<float, 4> fromEdges(glm::vec2 p) { return {p.x, p.y, 1.0f - p.x, 1.0f - p.y}; }

// A vertex within this much (in patch coordinates) of the edge or the ring lies on it: the
// tessellator places points in fixed point, a few 2^-16 off (1e-4 of a texel on a 12-texel patch).
constexpr float kOnLine = 1e-5f;

// The largest distance of a polyline through the texels between a and b (texels along, kinks at
// the integers strictly between) from its chord, per unit of slope change at each kink: a kink at
// k adds the hat (k - a)(b - k) / (b - a).
float chordHats(float a, float b) {
    const float lo = std::min(a, b), hi = std::max(a, b);
    float sum = 0.0f;
    for (float k = std::floor(lo) + 1.0f; k < hi; k += 1.0f) sum += (k - lo) * (hi - k) / (hi - lo);
    return sum;
}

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

const std::vector<RingTriangle>* RingPatterns::strip(int side, int outer, int inner) const {
    if (const int pair = pairIndex(outer, inner); pair >= 0) return &strips[std::size_t(side)][std::size_t(pair)];
    for (std::size_t i = 0; i < widePairs.size(); ++i)
        if (widePairs[i] == std::array<int, 2>{outer, inner}) return &wideStrips[std::size_t(side)][i];
    return nullptr;
}

StripCoefficients RingPatterns::coefficientsOf(const std::vector<RingTriangle>& strip, int side, int inner, int texels) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    if (strip.empty()) return {kInf, kInf};
    // The strip lies in the texel row beside the edge, where the surface is f = A(x) + y D(x):
    // A the heights along the edge, D's slope the row's twist, y across in texels. The triangles'
    // largest error is on their sides (f is linear across at any x). A side on the edge is the
    // edge's own polyline, whose error its table holds (not counted here); one on the ring is off
    // A + w D by that polyline's chord distance, whose kinks change slope by at most
    // bend + 2 w twist; one crossing from (xa, 0) to (xb, w) by A's chord distance plus
    // t w (D(x(t)) - D(xb)), at most w |xb - xa| twist / 4.
    const float ring = 1.0f / float(inner), w = float(texels) / float(inner);
    StripCoefficients c;
    for (const RingTriangle& t : strip)
        for (int i = 0; i < 3; ++i) {
            const glm::vec2 a = t.uv[std::size_t(i)], b = t.uv[std::size_t((i + 1) % 3)];
            const float da = fromEdges(a)[std::size_t(side)], db = fromEdges(b)[std::size_t(side)];
            const bool aEdge = std::fabs(da) <= kOnLine, bEdge = std::fabs(db) <= kOnLine;
            if ((!aEdge && std::fabs(da - ring) > kOnLine) || (!bEdge && std::fabs(db - ring) > kOnLine)) return {kInf, kInf};
            const float xa = (side % 2 == 0 ? a.y : a.x) * float(texels), xb = (side % 2 == 0 ? b.y : b.x) * float(texels);
            if (aEdge && bEdge) continue;  // the edge's own polyline: its table holds that error
            const float hats = chordHats(xa, xb);
            c.bend = std::max(c.bend, hats);
            if (!aEdge && !bEdge) c.twist = std::max(c.twist, 2.0f * w * hats);
            if (aEdge != bEdge) c.twist = std::max(c.twist, w * std::fabs(xb - xa) * 0.25f);
        }
    return c;
}

}  // namespace tessera::terrain
