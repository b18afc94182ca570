// The best static mesh for a world-space error: a right-triangulated irregular network (RTIN,
// Evans, Kirkpatrick and Townsend 2001), the longest-edge bisection hierarchy of the map's grid
// with each vertex's error taken over its whole subtree (as in Agafonkin's "Martini" write-up), so
// that the mesh for an error is crack-free and has the fewest triangles the hierarchy allows.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/terrain/Heightmap.h"

namespace tessera::terrain {

/// The largest grid side built: 8,193^2 holds two floats a vertex in 537 MB and takes about
/// 2 n^2 log2 n steps; a 16,801^2 map would need a 32,769^2 grid, 8.6 GB.
inline constexpr int kMaxRtinGrid = 8193;

class Rtin {
public:
    /// The side of the smallest (2^k + 1)^2 grid holding the map.
    static int gridFor(const Heightmap& map);
    /// The hierarchy over that grid, clamped at the map's borders; gridFor(map) <= kMaxRtinGrid.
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
