// The best static mesh for a world-space error: a right-triangulated irregular network (RTIN,
// Evans, Kirkpatrick and Townsend 2001), the longest-edge bisection hierarchy of the map's grid
// with each vertex's error taken over its whole subtree (as in Agafonkin's "Martini" write-up), so
// that the mesh for an error is crack-free and has the fewest triangles the hierarchy allows.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/terrain/Heightmap.h"

namespace tessera::terrain {

class Rtin {
public:
    /// The hierarchy over the smallest (2^k + 1)^2 grid holding the map, clamped at its borders.
    static Rtin build(const Heightmap& map);

    /// Triangles of the mesh whose vertical error at every texel is at most `metres`; only
    /// triangles whose centroid lies on the map count, so the clamped padding adds nothing.
    std::int64_t triangles(double metres) const;

    int gridSize() const { return mSize; }

private:
    int mSize = 0;  // 2^k + 1
    int mWidth = 0, mHeight = 0;
    std::vector<float> mErrors;  // per grid vertex: the largest error of the subtree it splits
};

}  // namespace tessera::terrain
