// Height tiles: planning and upload.
#include "engine/render/HeightTiles.h"

#include <algorithm>
#include <string>
#include <vector>

#include "engine/terrain/HeightPyramid.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::render {
namespace {

// n tiles of side s cover n (s - 1) + 1 texels: the tiles along an axis of `texels`, and their side.
std::pair<int, int> tilesAlong(int texels, int limit) {
    if (texels <= limit) return {1, texels};
    const int n = (texels - 2) / (limit - 1) + 1;
    return {n, (texels - 2) / n + 2};
}

// Texels `rect` of the map again in the tiles of `side` (overlapping by one, from layer
// firstLayer, `across` a row) holding the lattice `step` apart: only the part of each tile whose
// lattice points lie in rect, and past the lattice's last point the clamped copies of it.
void updateLattice(const terrain::Heightmap& map, int step, glm::ivec2 side, int across, int firstLayer, GLuint texture,
                   const terrain::TexelRect& rect) {
    const glm::ivec2 last((map.width() - 1) / step, (map.height() - 1) / step);
    const glm::ivec2 lo((rect.x0 + step - 1) / step, (rect.z0 + step - 1) / step), hi(rect.x1 / step, rect.z1 / step);
    if (lo.x > hi.x || lo.y > hi.y) return;
    const glm::ivec2 count(tilesOfSideAlong(last.x + 1, side.x), tilesOfSideAlong(last.y + 1, side.y));
    std::vector<float> texels;
    for (int j = 0; j < count.y; ++j)
        for (int i = 0; i < count.x; ++i) {
            const glm::ivec2 start = glm::ivec2(i, j) * (side - 1);
            const glm::ivec2 from = glm::max(lo - start, glm::ivec2(0));
            glm::ivec2 to = glm::min(hi - start, side - 1);
            if (hi.x == last.x) to.x = side.x - 1;  // the clamp's copies of the last point
            if (hi.y == last.y) to.y = side.y - 1;
            if (from.x > to.x || from.y > to.y) continue;
            fillTile(map, step, start + from, to - from + 1, texels);
            glTextureSubImage3D(texture, 0, from.x, from.y, firstLayer + j * across + i, to.x - from.x + 1, to.y - from.y + 1, 1, GL_RED,
                                GL_FLOAT, texels.data());
        }
}

}  // namespace

void updateHeights(const terrain::Heightmap& map, const HeightTiles& tiles, const gl::Texture& texture, const terrain::TexelRect& rect) {
    if (tiles.tiled()) return updateLattice(map, 1, tiles.side, tiles.count.x, 0, texture.id(), rect);
    std::vector<float> texels;
    fillTile(map, 1, {rect.x0, rect.z0}, {rect.width(), rect.height()}, texels);
    glTextureSubImage2D(texture.id(), 0, rect.x0, rect.z0, rect.width(), rect.height(), GL_RED, GL_FLOAT, texels.data());
}

void updatePyramid(const terrain::Heightmap& map, const PyramidTiles& pyramid, const gl::Texture& texture, const terrain::TexelRect& rect) {
    for (std::size_t l = 1; l < pyramid.firstLayer.size(); ++l)
        updateLattice(map, 1 << l, glm::ivec2(pyramid.side), tilesOfSideAlong(terrain::latticeTexels(map.width(), int(l)), pyramid.side),
                      pyramid.firstLayer[l], texture.id(), rect);
}

std::int64_t HeightTiles::bytes(int width, int height) const {
    return tiled() ? std::int64_t(side.x) * side.y * (resident() ? slots : layers()) * 4 : std::int64_t(width) * height * 4;
}

core::Result<HeightTiles> planHeightTiles(int width, int height, int maxTextureSize, int maxLayers) {
    if (width <= maxTextureSize && height <= maxTextureSize) return HeightTiles{};
    if (maxTextureSize < 2)
        return core::makeError(core::ErrorCode::InvalidValue, "texture limit " + std::to_string(maxTextureSize) + " holds no tile");
    HeightTiles t;
    std::tie(t.count.x, t.side.x) = tilesAlong(width, maxTextureSize);
    std::tie(t.count.y, t.side.y) = tilesAlong(height, maxTextureSize);
    if (t.layers() > maxLayers)
        return core::makeError(core::ErrorCode::ImageTooLarge,
                               std::to_string(width) + "x" + std::to_string(height) + " heights need " + std::to_string(t.layers()) +
                                   " tiles of " + std::to_string(t.side.x) + "x" + std::to_string(t.side.y) +
                                   ", past GL_MAX_ARRAY_TEXTURE_LAYERS " + std::to_string(maxLayers));
    return t;
}

int loadableSide(const gl::ContextInfo& info) {
    // n x n tiles of the largest side hold n (limit - 1) + 1 texels a side.
    int side = info.maxTextureSize;
    for (int n = 2; n * n <= info.maxArrayTextureLayers && side < kMaxMapSide; ++n) side = n * (info.maxTextureSize - 1) + 1;
    return std::min(side, kMaxMapSide);
}

core::Result<PyramidTiles> planPyramid(int width, int height, const std::vector<int>& treeLevels, int maxTextureSize, int maxLayers) {
    const int top = treeLevels.empty() ? 0 : *std::max_element(treeLevels.begin(), treeLevels.end());
    if (top == 0) return PyramidTiles{};
    PyramidTiles best;
    for (int side = 3; side <= maxTextureSize; side = side * 2 - 1) {
        PyramidTiles p;
        p.side = side;
        p.ofTreeLevel = treeLevels;
        p.firstLayer.assign(std::size_t(top) + 1, 0);
        for (int l = 1; l <= top; ++l) {
            p.firstLayer[std::size_t(l)] = p.layers;
            p.layers += tilesOfSideAlong(terrain::latticeTexels(width, l), side) * tilesOfSideAlong(terrain::latticeTexels(height, l), side);
        }
        if (p.layers <= maxLayers && (!best.present() || p.bytes() < best.bytes())) best = p;
        if (side > (maxTextureSize + 1) / 2) break;
    }
    if (!best.present())
        return core::makeError(core::ErrorCode::ImageTooLarge, std::to_string(width) + "x" + std::to_string(height) +
                                                                   " heights' pyramid needs more tiles than GL_MAX_ARRAY_TEXTURE_LAYERS " +
                                                                   std::to_string(maxLayers) + " within the texture limit " +
                                                                   std::to_string(maxTextureSize));
    return best;
}

gl::Texture uploadPyramid(const terrain::Heightmap& map, const PyramidTiles& pyramid, std::string_view label) {
    gl::Texture texture = gl::Texture::create(label, GL_TEXTURE_2D_ARRAY);
    const int side = pyramid.side;
    glTextureStorage3D(texture.id(), 1, GL_R32F, side, side, pyramid.layers);
    std::vector<float> tile;
    for (std::size_t l = 1; l < pyramid.firstLayer.size(); ++l) {
        const int step = 1 << l;
        const int across = tilesOfSideAlong(terrain::latticeTexels(map.width(), int(l)), side),
                  down = tilesOfSideAlong(terrain::latticeTexels(map.height(), int(l)), side);
        for (int j = 0; j < down; ++j)
            for (int i = 0; i < across; ++i) {
                fillTile(map, step, glm::ivec2(i, j) * (side - 1), glm::ivec2(side), tile);
                glTextureSubImage3D(texture.id(), 0, 0, 0, pyramid.firstLayer[l] + j * across + i, side, side, 1, GL_RED, GL_FLOAT,
                                    tile.data());
            }
    }
    setHeightSampling(texture);
    return texture;
}

void setPyramidUniforms(const gl::Program& program, const PyramidTiles& pyramid) {
    program.set("u_pyramid", int(kPyramidUnit));
    program.set("u_pyramidSide", pyramid.side);
    std::vector<int> layers(terrain::kMaxPatchLevels, 0), of(terrain::kMaxPatchLevels, pyramid.ofTreeLevel.back());
    std::copy(pyramid.firstLayer.begin(), pyramid.firstLayer.end(), layers.begin());
    std::copy(pyramid.ofTreeLevel.begin(), pyramid.ofTreeLevel.end(), of.begin());
    program.set("u_pyramidLayer", layers);
    program.set("u_pyramidOf", of);
}

gl::Texture uploadHeights(const terrain::Heightmap& map, const HeightTiles& tiles, std::string_view label) {
    gl::Texture texture = gl::Texture::create(label, tiles.tiled() ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D);
    if (!tiles.tiled()) {
        glTextureStorage2D(texture.id(), 1, GL_R32F, map.width(), map.height());
        glTextureSubImage2D(texture.id(), 0, 0, 0, map.width(), map.height(), GL_RED, GL_FLOAT, map.metres().data());
    } else {
        glTextureStorage3D(texture.id(), 1, GL_R32F, tiles.side.x, tiles.side.y, tiles.layers());
        std::vector<float> tile;
        for (int j = 0; j < tiles.count.y; ++j)
            for (int i = 0; i < tiles.count.x; ++i) {
                fillTile(map, 1, glm::ivec2(i, j) * (tiles.side - 1), tiles.side, tile);
                glTextureSubImage3D(texture.id(), 0, 0, 0, j * tiles.count.x + i, tiles.side.x, tiles.side.y, 1, GL_RED, GL_FLOAT,
                                    tile.data());
            }
    }
    setHeightSampling(texture);
    return texture;
}

void fillTile(const terrain::Heightmap& map, int step, glm::ivec2 start, glm::ivec2 side, std::vector<float>& out) {
    const glm::ivec2 last((map.width() - 1) / step, (map.height() - 1) / step);
    out.resize(static_cast<std::size_t>(side.x) * side.y);
    for (int z = 0; z < side.y; ++z)
        for (int x = 0; x < side.x; ++x)
            out[static_cast<std::size_t>(z) * side.x + x] = map.at(std::min(start.x + x, last.x) * step, std::min(start.y + z, last.y) * step);
}

void setHeightSampling(const gl::Texture& texture) {
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void setHeightUniforms(const gl::Program& program, const HeightTiles& tiles) {
    program.set("u_height", 0);
    if (!tiles.tiled()) return;
    program.set("u_tileSide", tiles.side);
    program.set("u_tileCount", tiles.count);
}

}  // namespace tessera::render
