// The height pyramid (issue 14): level L holds every 2^L-th texel of the map along each axis,
// decimated, not filtered, so that a lattice point has the map's own height at every level and
// patches of different levels meeting at a corner agree bit for bit. A tree level samples the
// coarsest level at which its patches, at the most segments an edge takes, still find a lattice
// point for every vertex: under GL's 64, patches of 64 2^k texels sample level k. The error tables
// measure each level's vertices as it samples them (ErrorBounds).
#pragma once

#include <vector>

#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::terrain {

/// The pyramid level each tree level samples: 0 (the map itself) at the base; above it the largest
/// L whose lattice holds the patch's corners and side middles (its side a multiple of 2^(L+1),
/// so a 2:1 join's middle vertex is a lattice point of the coarse level) and at least maxSegments
/// lattice cells along a side.
std::vector<int> pyramidLevels(const PatchTree& tree, int maxSegments);

/// Lattice points along an axis of `texels` at level L: every 2^L-th, the first included.
inline int latticeTexels(int texels, int level) { return ((texels - 1) >> level) + 1; }

/// Level L's surface at map position (x, z), texels: bilinear between its lattice points, as the
/// evaluation shader's filter samples it; within the level's lattice.
float pyramidHeight(const Heightmap& map, int level, float x, float z);

/// Level L's surface along the texel row z = line from x = from to to (alongX), or along the
/// column x = line from z = from to to, into out[0..to - from]: pyramidHeight() at each texel
/// within float rounding (across first, then along), a lattice cell at a time.
void pyramidLine(const Heightmap& map, int level, bool alongX, int line, int from, int to, float* out);

/// The largest |level A's surface - level B's| over the texels of the line from (x0, z0) to
/// (x1, z1), along x or along z, whose ends are lattice points of both: both are linear between
/// texels along it.
float pyramidLineShift(const Heightmap& map, int levelA, int levelB, int x0, int z0, int x1, int z1);

}  // namespace tessera::terrain
