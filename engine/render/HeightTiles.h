// The map's heights as the shaders sample them (shaders/terrain/height.glsl): one texture, or,
// past the texture limit, a 2-D array of tiles that overlap by one texel. Tile (i, j) holds texels
// (i, j) * (side - 1) onwards, so the two texels of every bilinear footprint lie in one tile,
// which each sample picks from its own position: both patches of a shared edge sample its
// vertices from the same tile, bit for bit.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/gl/GlObject.h"
#include "engine/gl/Program.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::render {

struct HeightTiles {
    glm::ivec2 side{0};   // a tile's texels along x and z; 0: one texture holds the map
    glm::ivec2 count{1};  // tiles along x and z; tile (i, j) is layer j * count.x + i
    /// Resident by view (HeightResidency): the pool's layers, a table giving each tile's; 0: every
    /// tile is its own layer.
    int slots = 0;

    bool tiled() const { return side.x > 0; }
    bool resident() const { return slots > 0; }
    int layers() const { return count.x * count.y; }
    /// The GPU bytes the heights take (R32F).
    std::int64_t bytes(int width, int height) const;
};

/// One texture where the map fits maxTextureSize a side; else, along each axis, the fewest tiles
/// within that limit, each as small as that count allows (a map 16,800 wide takes two of 8,401,
/// not two of 16,384; an axis within the limit takes one tile of the map's length). An error
/// names the limit when the tiles would exceed maxLayers.
core::Result<HeightTiles> planHeightTiles(int width, int height, int maxTextureSize, int maxLayers);

/// Past this side a map would need more than one copy of 4 GiB of floats in memory, which is
/// what loading holds: larger maps wait for reading by blocks.
inline constexpr int kMaxMapSide = 32768;
/// The largest side a map may have on this context: kMaxMapSide, or less where its tiles would
/// not fit GL_MAX_ARRAY_TEXTURE_LAYERS.
int loadableSide(const gl::ContextInfo& info);

/// The map in the texture `tiles` plans (GL_TEXTURE_2D, or GL_TEXTURE_2D_ARRAY by tiles), linear
/// filtering, clamped; a tile past the map's last texel repeats it, as the clamp does.
gl::Texture uploadHeights(const terrain::Heightmap& map, const HeightTiles& tiles, std::string_view label);
/// Texels `rect` of the map uploaded again into `texture` (uploadHeights()'s), after a streamed
/// tile changed them.
void updateHeights(const terrain::Heightmap& map, const HeightTiles& tiles, const gl::Texture& texture, const terrain::TexelRect& rect);
/// The sampler (texture unit 0) and, for tiles, their sides and counts.
void setHeightUniforms(const gl::Program& program, const HeightTiles& tiles);

/// One tile of `side` texels of the map's lattice `step` apart (1: the map itself; the pyramid's
/// levels, terrain/HeightPyramid.h), from lattice point `start`, row after row into out; past the
/// lattice's last point it repeats it, as the clamp does.
void fillTile(const terrain::Heightmap& map, int step, glm::ivec2 start, glm::ivec2 side, std::vector<float>& out);
/// Linear filtering, clamped to the edge: how every height texture is sampled.
void setHeightSampling(const gl::Texture& texture);

/// The height pyramid's levels 1 up to the tree's coarsest (terrain/HeightPyramid.h), each level's
/// lattice in square tiles of `side` overlapping by one texel, in one 2-D array: level L's tile
/// (i, j) is layer firstLayer[L] + j * tiles along x + i (shaders/terrain/height.glsl).
struct PyramidTiles {
    int side = 0;                 // 0: no pyramid, the tree samples the map alone
    std::vector<int> firstLayer;  // per pyramid level; [0], the map itself, unused
    /// The pyramid level each tree level samples.
    std::vector<int> ofTreeLevel;
    int layers = 0;

    bool present() const { return side > 0; }
    /// The GPU bytes the tiles take (R32F).
    std::int64_t bytes() const { return std::int64_t(side) * side * layers * 4; }
};

/// Tiles of `side` along an axis of `points` lattice points.
inline int tilesOfSideAlong(int points, int side) { return points <= side ? 1 : (points - 2) / (side - 1) + 1; }

/// The pyramid for the levels the tree samples (pyramidLevels()): none where they are all 0. The
/// tiles' side is the one of 2^j + 1 within maxTextureSize whose tiles take the fewest bytes; an
/// error names the limit when they would exceed maxLayers.
core::Result<PyramidTiles> planPyramid(int width, int height, const std::vector<int>& treeLevels, int maxTextureSize, int maxLayers);

/// The pyramid `pyramid` plans, decimated from the map tile by tile, linear filtering, clamped.
gl::Texture uploadPyramid(const terrain::Heightmap& map, const PyramidTiles& pyramid, std::string_view label);
/// The pyramid's lattice points in `rect` uploaded again into `texture` (uploadPyramid()'s).
void updatePyramid(const terrain::Heightmap& map, const PyramidTiles& pyramid, const gl::Texture& texture, const terrain::TexelRect& rect);
/// Its sampler (texture unit kPyramidUnit), tile side, layers and the levels the tree samples.
void setPyramidUniforms(const gl::Program& program, const PyramidTiles& pyramid);
inline constexpr unsigned kPyramidUnit = 1;

}  // namespace tessera::render
