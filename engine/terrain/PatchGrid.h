// The terrain as a grid of quad patches in texel coordinates, four corners each, for GL_PATCHES.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

namespace tessera::terrain {

struct PatchGrid {
    int patchTexels = 0;  // patch side in texels; edge patches are cut short by the map border
    int patchesX = 0;
    int patchesZ = 0;
    /// Corners (x0,z0), (x1,z0), (x1,z1), (x0,z1) of each patch, row-major, integer texel positions
    /// so that shared edges are bit-identical in both patches.
    std::vector<glm::vec2> corners;

    int patchCount() const { return patchesX * patchesZ; }
    /// A grid over a width x height map; patchTexels must be at least 1.
    static PatchGrid build(int width, int height, int patchTexels);
};

}  // namespace tessera::terrain
