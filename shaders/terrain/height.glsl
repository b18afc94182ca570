// The map's heights (engine/render/HeightTiles.h): one texture, or with HEIGHT_TILES an array of
// tiles overlapping by one texel, each sample taking the tile its own position picks, so
// that the two texels of its bilinear footprint lie in it. The includer declares u_mapSize.

// Of tiles `count` along x and z, each `span` + 1 texels overlapping the next by one, the tile
// holding position p (clamped to 0..last) and p within it.
ivec2 tileOf(vec2 p, vec2 last, ivec2 span, ivec2 count, out vec2 local) {
    p = clamp(p, vec2(0.0), last);
    ivec2 tile = clamp(ivec2(floor(p / vec2(span))), ivec2(0), count - 1);
    local = p - vec2(tile * span);
    return tile;
}
#ifdef HEIGHT_TILES
uniform sampler2DArray u_height;
uniform ivec2 u_tileSide;    // texels along x, z; tile (i, j) starts at texel (i, j) * (u_tileSide - 1)
uniform ivec2 u_tileCount;   // tiles along x, z; tile (i, j) is layer j * u_tileCount.x + i
#ifdef HEIGHT_RESIDENT
// Or, resident by view (engine/render/HeightResidency.h), the layer its slot says.
layout(std430, binding = 9) readonly buffer HeightSlots { int slot[]; } u_heightSlots;
#endif

// The tile of a texel position and the position within it; off the map, its border (as one
// texture's clamp to the edge).
ivec3 heightTile(vec2 texel, out vec2 local) {
    ivec2 tile = tileOf(texel, u_mapSize - 1.0, u_tileSide - 1, u_tileCount, local);
#ifdef HEIGHT_RESIDENT
    return ivec3(tile, u_heightSlots.slot[tile.y * u_tileCount.x + tile.x]);
#else
    return ivec3(tile, tile.y * u_tileCount.x + tile.x);
#endif
}

float heightAt(vec2 texel) {
    vec2 local;
    ivec3 tile = heightTile(texel, local);
    return textureLod(u_height, vec3((local + 0.5) / vec2(u_tileSide), float(tile.z)), 0.0).r;
}

float heightTexel(ivec2 texel) {
    vec2 local;
    ivec3 tile = heightTile(vec2(texel), local);
    return texelFetch(u_height, ivec3(ivec2(local), tile.z), 0).r;
}
#else
uniform sampler2D u_height;  // metres; texel (i, j) is the height at texel position (i, j)

float heightAt(vec2 texel) { return textureLod(u_height, (texel + 0.5) / u_mapSize, 0.0).r; }
float heightTexel(ivec2 texel) { return texelFetch(u_height, texel, 0).r; }
#endif

#ifdef HEIGHT_PYRAMID
// The height pyramid's levels above the map (engine/terrain/HeightPyramid.h): one array of square
// tiles of u_pyramidSide overlapping by one texel, level L's lattice (every 2^L-th texel) from
// layer u_pyramidLayer[L] on, row after row (engine/render/HeightTiles.h, PyramidTiles).
uniform sampler2DArray u_pyramid;
uniform int u_pyramidSide;
uniform int u_pyramidLayer[8];  // per pyramid level: its first tile's layer
uniform int u_pyramidOf[8];     // per tree level: the pyramid level its vertices sample

ivec2 latticeSide(int level) { return ((ivec2(u_mapSize) - 1) >> level) + 1; }

// The layer of the tile holding lattice position q of `level`, and q within it.
int pyramidTile(int level, vec2 q, out vec2 local) {
    ivec2 side = latticeSide(level), span = ivec2(u_pyramidSide - 1), tiles = (side - 2) / span + 1;
    ivec2 tile = tileOf(q, vec2(side - 1), span, tiles, local);
    return u_pyramidLayer[level] + tile.y * tiles.x + tile.x;
}

// Level `level`'s surface at map texel position `texel` (level 0: the map's own).
float pyramidHeightAt(int level, vec2 texel) {
    if (level == 0) return heightAt(texel);
    vec2 local;
    int layer = pyramidTile(level, texel / float(1 << level), local);
    return textureLod(u_pyramid, vec3((local + 0.5) / float(u_pyramidSide), float(layer)), 0.0).r;
}

// The height at a lattice point of `level`: the map's own texel, fetched, at every level.
float pyramidTexel(int level, ivec2 texel) {
    if (level == 0) return heightTexel(texel);
    vec2 local;
    int layer = pyramidTile(level, vec2(texel >> level), local);
    return texelFetch(u_pyramid, ivec3(ivec2(local), layer), 0).r;
}
#endif
