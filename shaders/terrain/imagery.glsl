// Imagery draped over the map (engine/raster/Imagery.h): one texture over the map's extent, row 0
// north as texel row 0, mip-mapped and sampled trilinearly; its colours are the surface's albedo.
// Texel t's sample is the centre of image cell t of the map's, so uv = (t + 0.5) / size.
uniform sampler2D u_imagery;

vec3 imageryAt(vec2 texel) { return texture(u_imagery, (texel + 0.5) / u_mapSize).rgb; }
