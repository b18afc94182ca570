// Height pyramid levels and their departures from the map.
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

float pyramidDeparture(const Heightmap& map, int level, int x0, int z0, int x1, int z1) {
    if (level == 0) return 0.0f;
    const int step = 1 << level;
    // Each column's lattice cell, once; then each row between its two lattice rows.
    std::vector<Cell> columns;
    for (int x = x0; x <= x1; ++x) columns.push_back(cellAt(float(x), step, map.width()));
    float worst = 0.0f;
    for (int z = z0; z <= z1; ++z) {
        const Cell cz = cellAt(float(z), step, map.height());
        const float* a = &map.metres()[static_cast<std::size_t>(cz.lo) * map.width()];
        const float* b = &map.metres()[static_cast<std::size_t>(std::min(cz.lo + step, map.height() - 1)) * map.width()];
        const float* own = &map.metres()[static_cast<std::size_t>(z) * map.width()];
        for (int x = x0; x <= x1; ++x) {
            const Cell& cx = columns[std::size_t(x - x0)];
            const int hi = std::min(cx.lo + step, map.width() - 1);
            const float top = a[cx.lo] + (a[hi] - a[cx.lo]) * cx.fraction, bottom = b[cx.lo] + (b[hi] - b[cx.lo]) * cx.fraction;
            worst = std::max(worst, std::fabs(top + (bottom - top) * cz.fraction - own[x]));
        }
    }
    return worst;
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
