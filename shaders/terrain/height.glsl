// The map's heights (engine/render/HeightTiles.h): one texture, or with HEIGHT_TILES an array of
// tiles overlapping by one texel, each sample taking the tile its own position picks, so
// that the two texels of its bilinear footprint lie in it. The includer declares u_mapSize.
#ifdef HEIGHT_TILES
uniform sampler2DArray u_height;
uniform ivec2 u_tileSide;    // texels along x, z; tile (i, j) starts at texel (i, j) * (u_tileSide - 1)
uniform ivec2 u_tileCount;   // tiles along x, z; tile (i, j) is layer j * u_tileCount.x + i

// The tile of a texel position and the position within it; off the map, its border (as one
// texture's clamp to the edge).
ivec3 heightTile(vec2 texel, out vec2 local) {
    texel = clamp(texel, vec2(0.0), u_mapSize - 1.0);
    ivec2 step = u_tileSide - 1;
    ivec2 tile = clamp(ivec2(floor(texel / vec2(step))), ivec2(0), u_tileCount - 1);
    local = texel - vec2(tile * step);
    return ivec3(tile, tile.y * u_tileCount.x + tile.x);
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
