// The map's own full-resolution mesh: every base patch of w x d texels drawn at w x d segments
// under equal spacing, each texel cell split by the diagonal the driver's tessellator gives it
// there (captured once: render::captureDataMesh). The error reference "data" (ErrorReference.h):
// the error-bounded policy's tables and the accuracy measure count error against these heights.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "engine/core/Result.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/RingPatterns.h"

namespace tessera::terrain {

class DataMesh {
public:
    /// The sizes (w, d) of the base patches of a map in patches of `patchTexels`: at most four.
    static std::vector<std::pair<int, int>> patchSizes(const Heightmap& map, int patchTexels);
    /// From the triangles (u along x, v along z, in [0, 1]) the driver draws for each of
    /// patchSizes(); an error names a size whose triangles are not two per texel cell.
    static core::Result<DataMesh> create(const Heightmap& map, int patchTexels,
                                         const std::map<std::pair<int, int>, std::vector<RingTriangle>>& triangles);
    /// The mesh's height at a model-space position in metres (x east, z south), clamped to the map.
    double heightAt(double x, double z) const;
    const Heightmap& heightmap() const { return *mMap; }

private:
    /// Whether cell (i, j) of a w x d patch is split from its (0, 0) corner to its (1, 1) corner.
    bool mainDiagonal(int w, int d, int i, int j) const { return mDiagonals.at({w, d})[std::size_t(j) * w + i] != 0; }

    const Heightmap* mMap = nullptr;
    int mPatchTexels = 0;
    std::map<std::pair<int, int>, std::vector<char>> mDiagonals;  // per size, row-major cells
};

/// What the accuracy measure compares a drawn point with: the bilinear surface of a map, or the
/// data's mesh (ErrorReference).
class ReferenceHeights {
public:
    ReferenceHeights(const Heightmap& map) : mMap(&map) {}  // NOLINT: a map is its bilinear surface
    ReferenceHeights(const DataMesh& mesh) : mMap(&mesh.heightmap()), mMesh(&mesh) {}  // NOLINT
    double at(double x, double z) const { return mMesh ? mMesh->heightAt(x, z) : mMap->heightAt(x, z); }

private:
    const Heightmap* mMap;
    const DataMesh* mMesh = nullptr;
};

}  // namespace tessera::terrain
