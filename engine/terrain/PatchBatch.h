// Up to PatchBatch::kSize patches of one size measured together: their texels held patch-minor,
// so that every per-texel step of a measure (the same for every patch of a size, whole texels
// apart) is one run over the batch that vectorises. The error tables measure the regular grid
// (measureGrid) and the transition strips (TriangleStencils) this way.
#pragma once

#include <array>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/HugePages.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::terrain {

struct TriangleStencils;

struct PatchBatch {
    /// A batch has kSize lanes, or kFewLanes where a level has few patches of its size (large
    /// patches: most of 16 lanes would be measured for nothing).
    static constexpr int kSize = 16, kFewLanes = 4;
    using Lanes = std::array<float, kSize>;
    int width = 0, depth = 0;  // texels
    int lanes = kSize;
    /// The pyramid lattice the patches' vertices sample (HeightPyramid.h): every step-th texel, a
    /// divisor of width and depth.
    int step = 1;
    std::vector<glm::ivec2> corners;
    /// The map's texels over each patch, row after row of width + 1, [texel * lanes + patch]
    /// (lanes past the patches are zero and ignored): floats(width, depth, lanes) of them, held by the
    /// caller, whose round of a level's batches shares one allocation on huge pages (core::HugeVector).
    float* texels = nullptr;

    static std::size_t floats(int width, int depth, int lanes) { return static_cast<std::size_t>(width + 1) * (depth + 1) * lanes; }
    /// Copies the patches' texels into `texels`, zeroed beforehand.
    void gather(const Heightmap& map);
    /// The surface, bilinear between the texels of lattice `step` as the texture filter is, at
    /// (x, z) texels from each patch's low corner (within the patch), into out[0..lanes).
    void sample(float x, float z, float* out, int step = 1) const;
};

/// The regular grid of s x s segments, its largest error in each quarter of each patch of the
/// batch ([0] low x low z, [1] high x, [2] high z, [3] both; the middle lines belong to both
/// sides), lanes past the batch's zero. Grid vertices are sampled as the shader does, and either
/// triangulation of a cell is allowed (the tessellator's diagonals are not known). Against the
/// surface (againstData null), at each texel, the larger error of its cell's two triangulations;
/// off the map's own lattice (batch.step) each quarter also takes the largest departure of any
/// vertex from the map, which a triangle through it can reach. Against the data, the same at
/// texels (without the departure) and the grid's stencils between them (TriangleStencils::
/// gridAgainstData() for the batch's size and s): the gap between the two meshes anywhere, no
/// floor to add.
std::array<PatchBatch::Lanes, 4> measureGrid(const PatchBatch& batch, int s, const TriangleStencils* againstData);

}  // namespace tessera::terrain
