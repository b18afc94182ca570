// Members of the SurfaceData block between the evaluation and fragment stages (one list for both).
vec3 world;
vec3 normal;
float height;
#ifdef SHADING_GOURAUD
vec3 colour;
#endif
#ifdef EFFECT_LOD_COLOUR
flat float lodLevel;
#endif
#if defined(EFFECT_WORLD_POSITION) || defined(EFFECT_IMAGERY)
vec2 texel;              // the surface position in texels, interpolated like world
#endif
#ifdef EFFECT_WORLD_POSITION
flat vec4 patchTexels;   // the patch's texel box: lo.xy, hi.xy
flat vec2 patchHeights;  // and its height range
vec3 barycentric;        // its weights on its own triangle's corners (the geometry stage's)
#endif
