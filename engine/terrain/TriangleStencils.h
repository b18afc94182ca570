// Groups of triangles over a patch of width x depth texels (the transition strips of one side, or
// the regular grid's cells by quarter) as what measuring them against a reference takes: the
// distinct vertices (u, v), and per group the points where a triangle's gap to the reference can
// be largest, each as weights on the triangles' vertices and on the map's texels. Against the
// surface those are the texels under a triangle (a texel on an edge counts for both). Against the
// data (the map's own mesh, linear over each half of a texel cell) both meshes are piecewise
// linear, so their gap peaks at a vertex of the two meshes' overlay: a texel under a triangle, a
// triangle's vertex, or where a triangle's side crosses a texel line or either diagonal of a texel
// cell (the data's diagonals are not known here, so both are taken: a bound, exact for the worse).
// Built once per patch size, the rows measure every patch of that size without walking the
// triangles again, and each patch samples a vertex once for all the groups that share it.
// Patches are measured a PatchBatch at a time, their vertex heights patch-minor like its texels,
// so that each row is one run over the batch that vectorises.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/HugePages.h"
#include "engine/terrain/ErrorReference.h"
#include "engine/terrain/PatchBatch.h"
#include "engine/terrain/RingPatterns.h"

namespace tessera::terrain {

struct TriangleStencils {
    /// A point: the triangles' height there is sum vertexWeight[k] * vertex[k]'s, the reference's
    /// sum texelWeight[k] * texel[k]'s (texels z * (width + 1) + x from the patch's low corner).
    struct Row {
        std::array<std::int32_t, 3> texel{};
        std::array<float, 3> texelWeight{};
        std::array<std::uint16_t, 3> vertex{};
        std::array<float, 3> vertexWeight{};
    };
    int width = 0, depth = 0;
    std::vector<glm::vec2> vertices;  // (u, v) in [0, 1]
    /// Group k's rows are rows[groupBegin[k] .. groupBegin[k + 1]): one allocation, tens of
    /// megabytes for large patches' strips, on huge pages (Everest's tables took 1.2 s in small
    /// ones, 0.9 s in huge ones).
    core::HugeVector<Row> rows;
    std::vector<std::size_t> groupBegin;

    /// For patches of width x depth texels, one group per strip (a prefix of a side's strips).
    static TriangleStencils strips(std::span<const std::vector<RingTriangle>> strips, int width, int depth, ErrorReference reference);
    /// The regular grid of s x s segments against the data, both triangulations of every cell, in
    /// four groups by the quarter of the patch a point lies in (measureGrid()'s quarters; a point
    /// on a middle line is in both): its vertices and crossings only, since measureGrid() measures
    /// the texels under it as against the surface (as rows they took four a texel: gigabytes on
    /// the large patches of the upper levels).
    static TriangleStencils gridAgainstData(int width, int depth, int s);
    /// The vertices' heights on each of the batch's patches, [vertex * lanes + patch], sampled
    /// as the shader does (the batch's lattice: PatchBatch::step).
    std::vector<float> sampleVertices(const PatchBatch& batch) const;
    /// worst[i] = the largest gap in group `group` on the batch's patch i, its vertices' heights
    /// as sampleVertices() gives them.
    void measure(int group, const PatchBatch& batch, const std::vector<float>& heights, float* worst) const;
};

}  // namespace tessera::terrain
