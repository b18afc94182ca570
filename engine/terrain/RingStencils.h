// The transition strips of one side of a patch of width x depth texels as what measuring them
// takes: the distinct vertices (u, v) of all the side's strips, and per strip, for every texel
// under one of its triangles (a texel on an edge counts for both), the triangle's vertices and
// the texel's barycentric weights. Built once per patch size, they measure every patch of that
// size without walking the triangles again (the texels under a triangle and their weights are the
// same for every patch of a size, whole texels apart), and each patch samples a vertex once for
// all the strips that share it. Patches are measured a PatchBatch at a time, their vertex heights
// patch-minor like its texels, so that each row is one run over the batch that vectorises.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/HugePages.h"
#include "engine/terrain/PatchBatch.h"
#include "engine/terrain/RingPatterns.h"

namespace tessera::terrain {

struct RingStencils {
    struct Row {
        std::int32_t texel = 0;                  // z * (width + 1) + x, from the patch's low corner
        std::array<std::uint16_t, 3> vertex{};   // into vertices
        std::array<float, 3> weight{};
    };
    int width = 0, depth = 0;
    std::vector<glm::vec2> vertices;  // (u, v) in [0, 1]
    /// Strip k's rows are rows[stripBegin[k] .. stripBegin[k + 1]): one allocation a side, tens of
    /// megabytes for large patches, on huge pages.
    core::HugeVector<Row> rows;
    std::vector<std::size_t> stripBegin;

    /// For patches of width x depth texels, the strips a level measures (a prefix of a side's).
    static RingStencils build(std::span<const std::vector<RingTriangle>> strips, int width, int depth);
    /// The surface at every vertex of each of the batch's patches, [vertex * lanes + patch].
    std::vector<float> sampleVertices(const PatchBatch& batch) const;
    /// worst[i] = the largest |height - triangle| at strip `strip`'s texels on the batch's patch i,
    /// its vertices' heights as sampleVertices() gives them.
    void measure(int strip, const PatchBatch& batch, const std::vector<float>& heights, float* worst) const;
};

}  // namespace tessera::terrain
