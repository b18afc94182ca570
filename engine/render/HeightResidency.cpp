// Height tiles resident by view: which tiles a frame reads, which it keeps out, and their uploads.
#include "engine/render/HeightResidency.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/render/FramePlan.h"

namespace tessera::render {
namespace {

std::string bytesText(std::int64_t bytes) { return std::to_string(bytes) + " bytes"; }

}  // namespace

core::Result<HeightResidency> HeightResidency::create(const terrain::Heightmap& map, const terrain::PatchTree& tree,
                                                      const std::vector<int>& pyramid, std::int64_t budgetBytes, int maxTextureSize,
                                                      int maxLayers) {
    const std::string budget = "height budget of " + bytesText(budgetBytes);
    if (pyramid.size() < 2 || pyramid[1] == 0)
        return core::makeError(core::ErrorCode::InvalidValue,
                               budget + " is below the map's " + bytesText(std::int64_t(map.width()) * map.height() * 4) +
                                   ", which needs a patch tree whose second level samples the height pyramid (--patch-levels 0 and "
                                   "--patch-texels at least GL_MAX_TESS_GEN_LEVEL)");
    HeightResidency r;
    r.mTree = &tree;
    r.mMapWidth = map.width();
    r.mMapHeight = map.height();
    const int side = std::min(kResidentTileSide, maxTextureSize);
    r.mTiles.side = {side, side};
    r.mTiles.count = {tilesOfSideAlong(map.width(), side), tilesOfSideAlong(map.height(), side)};
    const std::int64_t tileBytes = std::int64_t(side) * side * 4;
    r.mSlots = int(std::min<std::int64_t>({budgetBytes / tileBytes, r.mTiles.layers(), maxLayers}));
    r.mTiles.slots = r.mSlots;
    const terrain::PatchGrid& base = tree.levels.front();
    for (int pz = 0; pz < base.patchesZ; ++pz)
        for (int px = 0; px < base.patchesX; ++px)
            if (!tree.complete(1, px / 2, pz / 2))
                for (int t : r.tilesOf(px, pz)) r.mPinned.push_back(t);
    std::sort(r.mPinned.begin(), r.mPinned.end());
    r.mPinned.erase(std::unique(r.mPinned.begin(), r.mPinned.end()), r.mPinned.end());
    if (int(r.mPinned.size()) >= r.mSlots)
        return core::makeError(core::ErrorCode::InvalidValue,
                               budget + " holds " + std::to_string(r.mSlots) + " tiles of " + std::to_string(side) + "^2 texels; the base patches along the map's far borders, which no larger patch covers, read " +
                                   std::to_string(r.mPinned.size()) + " and a view at least one more");
    r.mSlotOf.assign(std::size_t(r.mTiles.layers()), -1);
    r.mTileIn.assign(std::size_t(r.mSlots), -1);
    r.mLastUsed.assign(std::size_t(r.mSlots), -1);
    r.mTexture = gl::Texture::create(std::string(frameBufferName(FrameBuffer::Heightmap)) + " " + map.name(), GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(r.mTexture.id(), 1, GL_R32F, side, side, r.mSlots);
    setHeightSampling(r.mTexture);
    r.mSlotTable = gl::Buffer::create(frameBufferName(FrameBuffer::HeightSlots));
    glNamedBufferStorage(r.mSlotTable.id(), GLsizeiptr(r.mSlotOf.size() * sizeof(int)), r.mSlotOf.data(), GL_DYNAMIC_STORAGE_BIT);
    return r;
}

std::vector<int> HeightResidency::tilesOf(int px, int pz) const {
    const int n = mTree->basePatchTexels(), step = mTiles.side.x - 1;
    const auto range = [&](int p, int texels, int count) {
        const int lo = std::clamp(p * n - 1, 0, texels - 1), hi = std::clamp(std::min(p * n + n, texels - 1) + 1, 0, texels - 1);
        return std::pair{std::min(lo / step, count - 1), std::min(hi / step, count - 1)};
    };
    const auto [x0, x1] = range(px, mMapWidth, mTiles.count.x);
    const auto [z0, z1] = range(pz, mMapHeight, mTiles.count.y);
    std::vector<int> tiles;
    for (int j = z0; j <= z1; ++j)
        for (int i = x0; i <= x1; ++i) tiles.push_back(j * mTiles.count.x + i);
    return tiles;
}

std::vector<int> HeightResidency::needed(const std::vector<terrain::PatchNode>& drawn) const {
    std::vector<int> tiles = mPinned;
    for (const terrain::PatchNode& n : drawn)
        if (n.level == 0)
            for (int t : tilesOf(n.px, n.pz)) tiles.push_back(t);
    std::sort(tiles.begin(), tiles.end());
    tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
    return tiles;
}

bool HeightResidency::keepOut(const std::vector<terrain::PatchNode>& drawn, glm::vec2 cameraTexel, std::vector<char>& coarse) const {
    std::vector<int> tiles = needed(drawn);
    if (int(tiles.size()) <= mSlots) return false;
    // The pinned tiles first, then the rest by distance from the camera to the tile's texels.
    const int step = mTiles.side.x - 1;
    const auto distance = [&](int t) {
        const glm::vec2 lo(float((t % mTiles.count.x) * step), float((t / mTiles.count.x) * step));
        const glm::vec2 d = glm::max(glm::max(lo - cameraTexel, cameraTexel - (lo + float(step))), glm::vec2(0.0f));
        return std::binary_search(mPinned.begin(), mPinned.end(), t) ? -1.0f : glm::length(d);
    };
    std::stable_sort(tiles.begin(), tiles.end(), [&](int a, int b) { return distance(a) < distance(b); });
    std::vector<char> admitted(std::size_t(mTiles.layers()), 0);
    for (int i = 0; i < mSlots; ++i) admitted[std::size_t(tiles[std::size_t(i)])] = 1;
    const terrain::PatchGrid& base = mTree->levels.front();
    bool added = false;
    for (const terrain::PatchNode& n : drawn) {
        if (n.level != 0) continue;
        const std::vector<int> own = tilesOf(n.px, n.pz);
        if (std::all_of(own.begin(), own.end(), [&](int t) { return admitted[std::size_t(t)]; })) continue;
        for (int i = 0; i < 4; ++i) {
            const int x = (n.px / 2) * 2 + (i & 1), z = (n.pz / 2) * 2 + (i >> 1);
            char& c = coarse[std::size_t(z * base.patchesX + x)];
            added = added || !c;
            c = 1;
        }
    }
    return added;
}

core::Status HeightResidency::makeResident(const std::vector<terrain::PatchNode>& drawn, const terrain::Heightmap& map) {
    ++mFrame;
    const std::vector<int> tiles = needed(drawn);
    if (int(tiles.size()) > mSlots)
        return core::makeError(core::ErrorCode::InvalidValue, "the frame's base patches read " + std::to_string(tiles.size()) +
                                                                  " height tiles, past the budget's " + std::to_string(mSlots));
    for (int t : tiles)
        if (mSlotOf[std::size_t(t)] >= 0) mLastUsed[std::size_t(mSlotOf[std::size_t(t)])] = mFrame;
    const int side = mTiles.side.x;
    std::vector<float> texels;
    bool changed = false;
    for (int t : tiles) {
        if (mSlotOf[std::size_t(t)] >= 0) continue;
        // The least recently read slot (a free one reads as never).
        const auto slot = std::size_t(std::min_element(mLastUsed.begin(), mLastUsed.end()) - mLastUsed.begin());
        if (mTileIn[slot] >= 0) mSlotOf[std::size_t(mTileIn[slot])] = -1;
        mTileIn[slot] = t;
        mSlotOf[std::size_t(t)] = int(slot);
        mLastUsed[slot] = mFrame;
        fillTile(map, 1, glm::ivec2(t % mTiles.count.x, t / mTiles.count.x) * (side - 1), mTiles.side, texels);
        glTextureSubImage3D(mTexture.id(), 0, 0, 0, GLint(slot), side, side, 1, GL_RED, GL_FLOAT, texels.data());
        ++mUploads;
        changed = true;
    }
    if (changed) glNamedBufferSubData(mSlotTable.id(), 0, GLsizeiptr(mSlotOf.size() * sizeof(int)), mSlotOf.data());
    return core::Ok{};
}

void HeightResidency::invalidate(const terrain::TexelRect& rect) {
    const int step = mTiles.side.x - 1;
    // Tile i holds texels i step .. i step + step (one overlapping the next).
    const auto range = [&](int lo, int hi, int count) { return std::pair{std::clamp((lo - 1) / step, 0, count - 1), std::clamp(hi / step, 0, count - 1)}; };
    const auto [x0, x1] = range(rect.x0, rect.x1, mTiles.count.x);
    const auto [z0, z1] = range(rect.z0, rect.z1, mTiles.count.y);
    bool changed = false;
    for (int j = z0; j <= z1; ++j)
        for (int i = x0; i <= x1; ++i) {
            int& slot = mSlotOf[std::size_t(j * mTiles.count.x + i)];
            if (slot < 0) continue;
            mTileIn[std::size_t(slot)] = -1;
            mLastUsed[std::size_t(slot)] = -1;
            slot = -1;
            changed = true;
        }
    if (changed) glNamedBufferSubData(mSlotTable.id(), 0, GLsizeiptr(mSlotOf.size() * sizeof(int)), mSlotOf.data());
}

int HeightResidency::resident() const { return int(std::count_if(mTileIn.begin(), mTileIn.end(), [](int t) { return t >= 0; })); }

}  // namespace tessera::render
