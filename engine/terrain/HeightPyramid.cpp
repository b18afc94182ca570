// Height pyramid levels: which a tree level samples, their surface, and shifts between them.
#include "engine/terrain/HeightPyramid.h"

#include <algorithm>
#include <cmath>

namespace tessera::terrain {
namespace {

// The lattice cell of level-L position t (texels) within `texels`: its low point and the fraction.
struct Cell {
    int lo;
    float fraction;
};
Cell cellAt(float t, int step, int texels) {
    const int last = (texels - 1) / step * step;
    t = std::clamp(t, 0.0f, float(last));
    const int lo = std::clamp(static_cast<int>(std::floor(t / float(step))) * step, 0, std::max(0, last - step));
    return {lo, last == 0 ? 0.0f : (t - float(lo)) / float(step)};
}

}  // namespace

std::vector<int> pyramidLevels(const PatchTree& tree, int maxSegments) {
    std::vector<int> levels(static_cast<std::size_t>(tree.levelCount()), 0);
    for (int k = 1; k < tree.levelCount(); ++k) {
        const int n = tree.levels[std::size_t(k)].patchTexels;
        int l = 0;
        while (n % (2 << (l + 1)) == 0 && (n >> (l + 1)) >= maxSegments) ++l;
        levels[std::size_t(k)] = l;
    }
    return levels;
}

float pyramidHeight(const Heightmap& map, int level, float x, float z) {
    const int step = 1 << level;
    const Cell cx = cellAt(x, step, map.width()), cz = cellAt(z, step, map.height());
    const int x1 = std::min(cx.lo + step, map.width() - 1), z1 = std::min(cz.lo + step, map.height() - 1);
    const float top = map.at(cx.lo, cz.lo) + (map.at(x1, cz.lo) - map.at(cx.lo, cz.lo)) * cx.fraction;
    const float bottom = map.at(cx.lo, z1) + (map.at(x1, z1) - map.at(cx.lo, z1)) * cx.fraction;
    return top + (bottom - top) * cz.fraction;
}

void pyramidLine(const Heightmap& map, int level, bool alongX, int line, int from, int to, float* out) {
    const int step = 1 << level;
    const int along = alongX ? map.width() : map.height(), across = alongX ? map.height() : map.width();
    const auto at = [&](int a, int c) { return alongX ? map.at(a, c) : map.at(c, a); };  // a along, c across
    line = std::clamp(line, 0, across - 1);  // a strip's ring line may lie one past its patch
    if (level == 0) {
        for (int a = from; a <= to; ++a) out[a - from] = at(a, line);
        return;
    }
    // Across: the line between two lattice lines; along: linear between lattice points.
    const Cell c = cellAt(float(line), step, across);
    const int c1 = std::min(c.lo + step, across - 1);
    const auto lattice = [&](int a) { return at(a, c.lo) + (at(a, c1) - at(a, c.lo)) * c.fraction; };
    int cached = -1;
    float lo = 0.0f, up = 0.0f;
    for (int a = from; a <= to; ++a) {
        const Cell cell = cellAt(float(a), step, along);
        if (cell.lo != cached) {
            cached = cell.lo;
            lo = lattice(cell.lo);
            up = lattice(std::min(cell.lo + step, along - 1));
        }
        out[a - from] = lo + (up - lo) * cell.fraction;
    }
}

float pyramidLineShift(const Heightmap& map, int levelA, int levelB, int x0, int z0, int x1, int z1) {
    if (levelA == levelB) return 0.0f;
    float worst = 0.0f;
    for (int x = x0, z = z0;; x += (x1 > x0), z += (z1 > z0)) {
        worst = std::max(worst, std::fabs(pyramidHeight(map, levelA, float(x), float(z)) - pyramidHeight(map, levelB, float(x), float(z))));
        if (x == x1 && z == z1) break;
    }
    return worst;
}

}  // namespace tessera::terrain
