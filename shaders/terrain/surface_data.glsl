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
