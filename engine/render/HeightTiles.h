// The map's heights as the shaders sample them (shaders/terrain/height.glsl): one texture, or,
// past the texture limit, a 2-D array of tiles that overlap by one texel. Tile (i, j) holds texels
// (i, j) * (side - 1) onwards, so the two texels of every bilinear footprint lie in one tile,
// which each sample picks from its own position: both patches of a shared edge sample its
// vertices from the same tile, bit for bit.
#pragma once

#include <cstdint>
#include <string_view>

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

    bool tiled() const { return side.x > 0; }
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
/// The sampler (texture unit 0) and, for tiles, their sides and counts.
void setHeightUniforms(const gl::Program& program, const HeightTiles& tiles);

}  // namespace tessera::render
