// Patch tree construction.
#include "engine/terrain/PatchTree.h"

#include <algorithm>

#include "engine/core/Check.h"

namespace tessera::terrain {

bool PatchTree::complete(int level, int px, int pz) const {
    const int size = levels[std::size_t(level)].patchTexels;
    return level == 0 || ((px + 1) * size <= mWidth - 1 && (pz + 1) * size <= mHeight - 1);
}

PatchTree PatchTree::build(int width, int height, int basePatchTexels, int levelCount) {
    TESSERA_CHECK(levelCount >= 0 && levelCount <= kMaxPatchLevels, "PatchTree::build(): %d levels", levelCount);
    if (levelCount == 0) levelCount = fittingLevels(width, height, basePatchTexels);
    PatchTree t;
    t.mWidth = width;
    t.mHeight = height;
    int first = 0;
    for (int k = 0; k < levelCount; ++k) {
        t.levels.push_back(PatchGrid::build(width, height, basePatchTexels << k));
        t.patchBase.push_back(first);
        first += t.levels.back().patchCount();
    }
    return t;
}

int PatchTree::fittingLevels(int width, int height, int basePatchTexels) {
    int levels = 1;
    while (levels < kMaxPatchLevels && (basePatchTexels << levels) <= std::min(width, height) - 1) ++levels;
    return levels;
}

}  // namespace tessera::terrain
