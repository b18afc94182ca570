// RTIN error hierarchy and mesh size. A triangle is (a, b, c) with its right angle at c and
// hypotenuse a-b; splitting it at the hypotenuse's midpoint m gives (c, a, m) and (b, c, m). In
// heap order the two roots halve the square along its diagonal and triangle id has children 2 id
// and 2 id + 1, so processing ids from the last to the first sees every child before its parent.
#include "engine/terrain/Rtin.h"

#include <algorithm>
#include <cmath>

#include "engine/core/Check.h"

namespace tessera::terrain {
namespace {

struct Triangle {
    int ax, ay, bx, by, cx, cy;
};

// Walks from the root (the bit after id's leading one) down the bits below it.
Triangle decode(std::int64_t id, int tile) {
    int depth = 0;
    for (std::int64_t v = id; v > 3; v >>= 1) ++depth;
    Triangle t = ((id >> depth) & 1) ? Triangle{0, 0, tile, tile, tile, 0} : Triangle{tile, tile, 0, 0, 0, tile};
    for (int bit = depth - 1; bit >= 0; --bit) {
        const int mx = (t.ax + t.bx) / 2, my = (t.ay + t.by) / 2;
        if ((id >> bit) & 1)
            t = {t.cx, t.cy, t.ax, t.ay, mx, my};  // (c, a, m)
        else
            t = {t.bx, t.by, t.cx, t.cy, mx, my};  // (b, c, m)
    }
    return t;
}

}  // namespace

int Rtin::gridFor(const Heightmap& map) {
    int tile = 1;
    while (tile + 1 < std::max(map.width(), map.height())) tile *= 2;
    return tile + 1;
}

Rtin Rtin::build(const Heightmap& map) {
    Rtin r;
    r.mWidth = map.width();
    r.mHeight = map.height();
    r.mSize = gridFor(map);
    const int n = r.mSize, tile = n - 1;
    TESSERA_CHECK(n <= kMaxRtinGrid, "grid %d past kMaxRtinGrid %d", n, kMaxRtinGrid);
    std::vector<float> h(std::size_t(n) * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) h[std::size_t(y) * n + x] = map.at(std::min(x, map.width() - 1), std::min(y, map.height() - 1));
    r.mErrors.assign(h.size(), 0.0f);
    // Triangles with an integer hypotenuse midpoint: every level down to hypotenuses 2 texels long.
    const std::int64_t count = 2 * std::int64_t(tile) * tile - 2, parents = count - std::int64_t(tile) * tile;
    for (std::int64_t i = count - 1; i >= 0; --i) {
        const Triangle t = decode(i + 2, tile);
        const std::size_t m = std::size_t((t.ay + t.by) / 2) * n + (t.ax + t.bx) / 2;
        float e = std::fabs((h[std::size_t(t.ay) * n + t.ax] + h[std::size_t(t.by) * n + t.bx]) * 0.5f - h[m]);
        if (i < parents) {
            const std::size_t left = std::size_t((t.ay + t.cy) / 2) * n + (t.ax + t.cx) / 2;
            const std::size_t right = std::size_t((t.by + t.cy) / 2) * n + (t.bx + t.cx) / 2;
            e = std::max({e, r.mErrors[left], r.mErrors[right]});
        }
        r.mErrors[m] = std::max(r.mErrors[m], e);
    }
    return r;
}

std::int64_t Rtin::triangles(double metres) const {
    const int tile = mSize - 1;
    const std::int64_t processed = 2 * std::int64_t(tile) * tile - 2;
    std::int64_t total = 0;
    std::vector<std::int64_t> stack{2, 3};
    while (!stack.empty()) {
        const std::int64_t id = stack.back();
        stack.pop_back();
        const Triangle t = decode(id, tile);
        const std::size_t m = std::size_t((t.ay + t.by) / 2) * mSize + (t.ax + t.bx) / 2;
        if (id - 2 < processed && mErrors[m] > metres) {
            stack.push_back(2 * id);
            stack.push_back(2 * id + 1);
            continue;
        }
        // Centroid on the map (in texels, three times over to stay in integers).
        const int sx = t.ax + t.bx + t.cx, sy = t.ay + t.by + t.cy;
        if (sx <= 3 * (mWidth - 1) && sy <= 3 * (mHeight - 1)) ++total;
    }
    return total;
}

}  // namespace tessera::terrain
