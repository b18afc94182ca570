// Triangle-count prediction. Follows the order of operations of the D3D11 reference tessellator
// that Mesa uses: cull, clamp per spacing, ceil (equal spacing only), quantise to 16.16 fixed
// point with round-half-even, then take the segment count from the fixed-point level.
#include "engine/terrain/PrimitiveCount.h"

#include <algorithm>
#include <cmath>

namespace tessera::terrain {
namespace {

constexpr std::uint32_t kFixedOne = 1u << 16;
constexpr std::uint32_t kFixedHalf = 1u << 15;

// NaN clamps to the lower bound, as the tessellator's min/max do.
float clampLevel(float level, float lo, float hi) {
    if (!(level >= lo)) return lo;
    return std::min(level, hi);
}

// Levels here lie in [1, 64], so level * 2^16 is exact in double and nearbyint rounds half to even.
std::uint32_t toFixed(float level) {
    return static_cast<std::uint32_t>(std::nearbyint(static_cast<double>(level) * kFixedOne));
}

std::uint32_t fixedCeilToInt(std::uint32_t f) { return (f + kFixedOne - 1) >> 16; }

int segmentsFromFixed(std::uint32_t fixed, bool oddParity) {
    const std::uint32_t half = (fixed + 1) / 2;
    return oddParity ? static_cast<int>(2 * fixedCeilToInt(half + kFixedHalf)) - 1
                     : static_cast<int>(2 * fixedCeilToInt(half));
}

}  // namespace

QuadSegments quadSegments(const QuadLevels& levels, Spacing spacing, int maxLevel) {
    QuadSegments result;
    for (float o : levels.outer) {
        if (!(o > 0.0f)) {
            result.discarded = true;
            return result;
        }
    }

    const float max = static_cast<float>(maxLevel);
    float lo = 1.0f, hi = max;
    if (spacing == Spacing::FractionalEven) lo = 2.0f;
    if (spacing == Spacing::FractionalOdd) hi = max - 1.0f;
    const bool integer = spacing == Spacing::Equal;

    std::array<float, 4> outer{};
    for (int i = 0; i < 4; ++i) {
        outer[i] = clampLevel(levels.outer[i], lo, hi);
        if (integer) outer[i] = std::ceil(outer[i]);
    }

    // Fractional odd: if any level would quantise above one, the inner levels are forced above
    // one too, so the patch keeps an inner ring ("1 + epsilon").
    float innerLo = lo;
    if (spacing == Spacing::FractionalOdd) {
        const float oneAndHalfUlp = 1.0f + 1.0f / (2.0f * kFixedOne);
        const bool anyAbove = std::any_of(outer.begin(), outer.end(), [&](float o) { return o > oneAndHalfUlp; }) ||
                              levels.inner[0] > oneAndHalfUlp || levels.inner[1] > oneAndHalfUlp;
        if (anyAbove) innerLo = 1.0f + 1.0f / kFixedOne;
    }
    std::array<float, 2> inner{};
    for (int i = 0; i < 2; ++i) {
        inner[i] = clampLevel(levels.inner[i], innerLo, hi);
        if (integer) inner[i] = std::ceil(inner[i]);
    }

    std::array<std::uint32_t, 4> outerFixed{};
    std::array<std::uint32_t, 2> innerFixed{};
    for (int i = 0; i < 4; ++i) outerFixed[i] = toFixed(outer[i]);
    for (int i = 0; i < 2; ++i) innerFixed[i] = toFixed(inner[i]);

    if (spacing != Spacing::FractionalEven) {
        const auto isOne = [](std::uint32_t f) { return f == kFixedOne; };
        if (std::all_of(outerFixed.begin(), outerFixed.end(), isOne) &&
            std::all_of(innerFixed.begin(), innerFixed.end(), isOne)) {
            result.minimal = true;
            result.outer = {1, 1, 1, 1};
            result.inner = {1, 1};
            return result;
        }
    }

    // Integer spacing takes each level's own parity, an inner level of one counting as even
    // (so it becomes two segments); fractional spacing takes the mode's parity.
    const bool oddMode = spacing == Spacing::FractionalOdd;
    for (int i = 0; i < 4; ++i) {
        const bool odd = integer ? (static_cast<int>(outer[i]) & 1) != 0 : oddMode;
        result.outer[i] = segmentsFromFixed(outerFixed[i], odd);
    }
    for (int i = 0; i < 2; ++i) {
        const bool odd = integer ? ((static_cast<int>(inner[i]) & 1) != 0 && inner[i] != 1.0f) : oddMode;
        result.inner[i] = std::max(segmentsFromFixed(innerFixed[i], odd), odd ? 3 : 2);
    }
    return result;
}

std::int64_t predictQuadTriangles(const QuadLevels& levels, Spacing spacing, int maxLevel) {
    const QuadSegments s = quadSegments(levels, spacing, maxLevel);
    if (s.discarded) return 0;
    if (s.minimal) return 2;
    std::int64_t sum = 0;
    for (int o : s.outer) sum += o;
    return sum + 2 * std::int64_t(s.inner[0] - 1) * (s.inner[1] - 1) - 2;
}

std::int64_t predictTriangles(std::span<const QuadLevels> levels, Spacing spacing, int maxLevel) {
    std::int64_t total = 0;
    for (const QuadLevels& l : levels) total += predictQuadTriangles(l, spacing, maxLevel);
    return total;
}

}  // namespace tessera::terrain
