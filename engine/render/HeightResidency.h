// The map's own heights resident by view (issue 14): past a memory budget they live on the GPU as
// a fixed pool of tiles (a 2-D array of `slots` layers, tiles overlapping by one texel as
// HeightTiles' do), a table giving each tile's layer or -1 (shaders/terrain/height.glsl,
// HEIGHT_RESIDENT). Only base patches read them: every level above samples the height pyramid. A
// frame whose base patches need more tiles than the pool holds keeps the farthest of those tiles
// out, and the selection draws the level-1 patches over them instead (selectPatches()'s coarse).
// Base patches under an incomplete level-1 patch cannot be coarsened: their tiles stay resident.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/gl/GlObject.h"
#include "engine/render/HeightTiles.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::render {

/// Tiles of at most this side (or the texture limit): 4 MB a tile, so that what a frame keeps
/// out is a few percent of a large map, not a quarter.
inline constexpr int kResidentTileSide = 1025;

class HeightResidency {
public:
    /// A pool of budgetBytes over the map's tiles; an error naming the budget where it holds fewer
    /// tiles than the base patches that cannot be coarsened need, or where the tree's second
    /// level does not sample the pyramid (pyramid: pyramidLevels()).
    static core::Result<HeightResidency> create(const terrain::Heightmap& map, const terrain::PatchTree& tree, const std::vector<int>& pyramid,
                                                std::int64_t budgetBytes, int maxTextureSize, int maxLayers);

    /// The tiles' side and counts (HeightTiles::layers() is the map's tile count, not the pool's).
    const HeightTiles& tiles() const { return mTiles; }
    int slots() const { return mSlots; }
    std::int64_t bytes() const { return std::int64_t(mSlots) * mTiles.side.x * mTiles.side.y * 4; }
    /// The tiles base patch (px, pz) reads: its texels and one beyond (the normals' differences).
    std::vector<int> tilesOf(int px, int pz) const;

    /// Given the frame's drawn patches, the base patches it may not draw (added to `coarse`, per
    /// base patch): under tiles past the pool, the farthest from `cameraTexel` (the camera in
    /// texels, x and z) first, all four of a level-1 patch alike. Returns whether any was added.
    bool keepOut(const std::vector<terrain::PatchNode>& drawn, glm::vec2 cameraTexel, std::vector<char>& coarse) const;
    /// Makes resident every tile `drawn` reads, evicting the least recently read; an error where
    /// they exceed the pool.
    core::Status makeResident(const std::vector<terrain::PatchNode>& drawn, const terrain::Heightmap& map);

    /// After the map's heights in `rect` changed (a streamed tile): the resident tiles over it
    /// leave their slots, to be uploaded again when a frame reads them.
    void invalidate(const terrain::TexelRect& rect);

    GLuint texture() const { return mTexture.id(); }
    GLuint slotTable() const { return mSlotTable.id(); }
    int resident() const;
    std::int64_t uploads() const { return mUploads; }

private:
    std::vector<int> needed(const std::vector<terrain::PatchNode>& drawn) const;

    const terrain::PatchTree* mTree = nullptr;
    HeightTiles mTiles;
    int mSlots = 0, mMapWidth = 0, mMapHeight = 0;
    std::vector<int> mPinned;                  // tiles of base patches that cannot be coarsened
    std::vector<int> mSlotOf, mTileIn;         // per tile its slot (-1), per slot its tile (-1)
    std::vector<std::int64_t> mLastUsed;       // per slot, the frame it was last read
    std::int64_t mFrame = 0, mUploads = 0;
    gl::Texture mTexture;
    gl::Buffer mSlotTable;
};

}  // namespace tessera::render
