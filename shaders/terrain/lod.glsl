// LOD policies in the control shader (CPU twin: engine/terrain/LodPolicy.cpp; keep the two
// expression for expression). One of LOD_UNIFORM, LOD_DISTANCE, LOD_EDGE_PIXELS, LOD_ERROR_BOUNDED.
#if !defined(LOD_UNIFORM) && !defined(LOD_DISTANCE) && !defined(LOD_EDGE_PIXELS) && !defined(LOD_ERROR_BOUNDED)
#error "one of LOD_UNIFORM, LOD_DISTANCE, LOD_EDGE_PIXELS, LOD_ERROR_BOUNDED must be defined"
#endif

uniform float u_lodKnob;   // see LodParams::knob
uniform float u_maxLevel;  // GL_MAX_TESS_GEN_LEVEL
uniform float u_focalPx;   // viewport height / (2 tan(fovY / 2))
uniform vec3 u_lodEye;       // the camera levels are chosen for, in the shaders' world space
uniform vec3 u_cameraModel;  // that camera in model space

const float kMinLodDistance = 1e-3;

#if defined(LOD_ERROR_BOUNDED) || defined(EFFECT_CULLING)
layout(std430, binding = 1) readonly buffer EdgeErrors { float edgeError[]; } u_edgeErrors;
layout(std430, binding = 2) readonly buffer EdgeRanges { float edgeMinMax[]; } u_edgeRanges;
layout(std430, binding = 3) readonly buffer InteriorErrors { float interiorError[]; } u_interiorErrors;
layout(std430, binding = 4) readonly buffer PatchBounds { float patchBounds[]; } u_patchBounds;
uniform int u_maxSegments;  // row length of the error tables
uniform int u_patchTexels;  // patch side in texels
uniform int u_levelFirst, u_levelLast, u_levelStep;  // candidate levels with the spacing's parity
#endif

float clampLevel(float level) { return clamp(level, 1.0, u_maxLevel); }

void canonical(inout vec3 a, inout vec3 b) {
    if (b.x < a.x || (b.x == a.x && b.z < a.z)) {
        vec3 t = a;
        a = b;
        b = t;
    }
}

#ifdef LOD_DISTANCE
// Level falls off with the 3-D distance from the camera to the edge midpoint.
float distanceEdgeLevel(vec3 a, vec3 b) {
    canonical(a, b);
    vec3 mid = (a + b) * 0.5;
    float len = length(vec2(b.x - a.x, b.z - a.z));
    return clampLevel(u_lodKnob * len / max(length(u_lodEye - mid), kMinLodDistance));
}
#endif

#ifdef LOD_EDGE_PIXELS
// Projected size of the edge's bounding sphere, so an edge seen end-on keeps its full length.
float edgePixelsLevel(vec3 a, vec3 b) {
    canonical(a, b);
    vec3 mid = (a + b) * 0.5;
    float diameter = length(b - a);
    float d = max(length(u_lodEye - mid), kMinLodDistance);
    return clampLevel(diameter * u_focalPx / d / u_lodKnob);
}
#endif

#if defined(LOD_ERROR_BOUNDED) || defined(EFFECT_CULLING)
float boxDistance(vec3 lo, vec3 hi, vec3 p) { return length(max(max(lo - p, vec3(0.0)), p - hi)); }
#endif

#ifdef LOD_ERROR_BOUNDED
// The smallest level whose tabulated error, projected at the nearest distance, meets the target.
float chooseErrorLevel(bool interior, int row, float dist) {
    float scale = u_focalPx / max(dist, kMinLodDistance);
    for (int s = u_levelFirst; s <= u_levelLast; s += u_levelStep) {
        float e = interior ? u_interiorErrors.interiorError[row + s - 1] : u_edgeErrors.edgeError[row + s - 1];
        if (e * scale <= u_lodKnob) return float(s);
    }
    return float(u_levelLast);
}

// The interior level of patch (qx, qz); 1 outside the grid.
float interiorLevel(int qx, int qz) {
    if (qx < 0 || qz < 0 || qx >= u_patchCount.x || qz >= u_patchCount.y) return 1.0;
    int q = qz * u_patchCount.x + qx;
    // The corners of engine/terrain/PatchGrid.cpp: border patches end at the map's last texel.
    vec2 lo = vec2(qx, qz) * float(u_patchTexels), hi = min(lo + float(u_patchTexels), u_mapSize - 1.0);
    float d = boxDistance(vec3(lo.x * u_texelSize, u_patchBounds.patchBounds[q * 8], lo.y * u_texelSize),
                          vec3(hi.x * u_texelSize, u_patchBounds.patchBounds[q * 8 + 1], hi.y * u_texelSize), u_cameraModel);
    return chooseErrorLevel(true, q * u_maxSegments, d);
}

float errorEdgeLevel(vec3 a, vec3 b, int edge) {
    canonical(a, b);
    float d = boxDistance(vec3(a.x, u_edgeRanges.edgeMinMax[edge * 2], a.z),
                          vec3(b.x, u_edgeRanges.edgeMinMax[edge * 2 + 1], b.z), u_cameraModel);
    return chooseErrorLevel(false, edge * u_maxSegments, d);
}
#endif
