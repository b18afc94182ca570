// Patch grid construction.
#include "engine/terrain/PatchGrid.h"

#include <algorithm>

#include "engine/core/Check.h"

namespace tessera::terrain {

PatchGrid PatchGrid::build(int width, int height, int patchTexels) {
    TESSERA_CHECK(width >= 2 && height >= 2 && patchTexels >= 1, "PatchGrid::build(): %dx%d, patch %d", width,
                  height, patchTexels);
    PatchGrid grid;
    grid.patchTexels = patchTexels;
    grid.patchesX = (width - 1 + patchTexels - 1) / patchTexels;
    grid.patchesZ = (height - 1 + patchTexels - 1) / patchTexels;
    grid.corners.reserve(static_cast<std::size_t>(grid.patchCount()) * 4);
    for (int pz = 0; pz < grid.patchesZ; ++pz) {
        for (int px = 0; px < grid.patchesX; ++px) {
            const float x0 = static_cast<float>(px * patchTexels);
            const float z0 = static_cast<float>(pz * patchTexels);
            const float x1 = static_cast<float>(std::min((px + 1) * patchTexels, width - 1));
            const float z1 = static_cast<float>(std::min((pz + 1) * patchTexels, height - 1));
            grid.corners.insert(grid.corners.end(), {{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}});
        }
    }
    return grid;
}

}  // namespace tessera::terrain
