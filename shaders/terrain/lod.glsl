// LOD policies in the control shader (CPU twin: engine/terrain/LodPolicy.cpp; keep the two
// expression for expression). One of LOD_UNIFORM, LOD_DISTANCE, LOD_EDGE_PIXELS, LOD_ERROR_BOUNDED.
#if !defined(LOD_UNIFORM) && !defined(LOD_DISTANCE) && !defined(LOD_EDGE_PIXELS) && !defined(LOD_ERROR_BOUNDED)
#error "one of LOD_UNIFORM, LOD_DISTANCE, LOD_EDGE_PIXELS, LOD_ERROR_BOUNDED must be defined"
#endif

uniform float u_lodKnob;   // see LodParams::knob
// u_maxLevel (GL_MAX_TESS_GEN_LEVEL) is terrain.glsl's.
uniform float u_focalPx;   // viewport height / (2 tan(fovY / 2))
#ifdef LOD_ERROR_BOUNDED
uniform float u_cornerSecant;  // LodParams::cornerSecant
uniform vec3 u_forwardModel;   // LodView::forwardModel
uniform mat4 u_modelToClip;    // LodView::modelToClip
#endif
uniform vec3 u_lodEye;       // the camera levels are chosen for, in the shaders' world space
uniform vec3 u_cameraModel;  // that camera in model space
uniform int u_patchTexels;   // the tree's base patch side in texels

const float kMinLodDistance = 1e-3;

// Sides with a 2:1 join take the selection's level (PatchNode::join) on both of its patches.
float[4] joined(float outer[4], ivec4 join) {
    for (int i = 0; i < 4; ++i)
        if (join[i] != 0) outer[i] = float(abs(join[i]));
    return outer;
}

#if defined(LOD_ERROR_BOUNDED) || defined(EFFECT_CULLING)
#include "terrain/tables.glsl"
uniform samplerBuffer u_edgeErrors;
uniform samplerBuffer u_edgeRanges;
uniform samplerBuffer u_interiorErrors;
uniform samplerBuffer u_patchBounds;
uniform int u_maxSegments;  // row length of the error tables
uniform int u_levelFirst, u_levelLast, u_levelStep;  // candidate levels with the spacing's parity
#endif
#ifdef LOD_ERROR_BOUNDED
uniform samplerBuffer u_ringWindow;
uniform int u_edgeShifts;  // ErrorBounds::edgeShift's start in u_edgeRanges
// ErrorBounds::ringError, then ErrorBounds::subTexel from u_subTexel on.
uniform samplerBuffer u_rings;
// ErrorBounds::quarterError, then quarterMinMax from u_quarterRanges on.
uniform samplerBuffer u_quarters;
uniform int u_ringLevels;  // ErrorBounds::ringLevels under equal spacing, else 0
uniform int u_ringBand, u_quarterRanges;
uniform int u_ringBase[8], u_ringInner[8];  // per tree level with rings: ErrorBounds::ringBase, ringInner
uniform int u_subTexel, u_subTexelLevels;   // ErrorBounds::subTexel's start in u_rings, subTexelLevels (0 unless exact)
uniform int u_subTexelPairs[8];             // ErrorBounds::subTexelPairs
const float kInfinity = uintBitsToFloat(0x7F800000u);
#endif

// The drawn patch's tree level: its grid's patch counts, first patch and first edge in the
// tables, and its side in texels (useLevel()).
ivec2 g_count;
int g_patchBase, g_edgeBase, g_texels;
bool g_exact;  // error-bounded: its level has exact rings
int g_ringBase, g_ringInner, g_level;
void useLevel(int level) {
    g_count = u_nodes.levels[level].xy;
    g_patchBase = u_nodes.levels[level].z;
    g_edgeBase = u_nodes.levels[level].w;
    g_texels = u_patchTexels << level;
#ifdef LOD_ERROR_BOUNDED
    g_exact = level < u_ringLevels;
    g_level = level;
    g_ringBase = g_exact ? u_ringBase[level] : 0;
    g_ringInner = g_exact ? u_ringInner[level] : 0;
#endif
}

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
// errorScale(), seenDepth() and boxDepth() in engine/terrain/LodPolicy.cpp.
float errorScale(float depth) { return u_focalPx * u_cornerSecant / max(depth, kMinLodDistance); }

float seenDepth(vec3 lo, vec3 hi) {
    vec2 least = (u_modelToClip * vec4(lo, 1.0)).xy, most = least;
    for (int i = 0; i < 3; ++i) {
        vec2 step = u_modelToClip[i].xy * (hi[i] - lo[i]);
        least += min(step, vec2(0.0));
        most += max(step, vec2(0.0));
    }
    vec2 across = max(max(least, -most), vec2(0.0));
    float g = max(abs(u_modelToClip[1][0]), abs(u_modelToClip[1][1])) + abs(u_modelToClip[1][3]);
    return max(across.x, across.y) / (1.0 + u_lodKnob * g / (u_focalPx * u_cornerSecant));
}

float boxDepth(vec3 lo, vec3 hi) {
    float z = dot(lo - u_cameraModel, u_forwardModel);
    for (int i = 0; i < 3; ++i) z += min(0.0, u_forwardModel[i] * (hi[i] - lo[i]));
    return max(max(z, boxDistance(lo, hi, u_cameraModel) / u_cornerSecant), seenDepth(lo, hi));
}

// The smallest level whose tabulated error, projected at the nearest distance, meets the target:
// an interior's (with the ring window bound too, without exact rings) or an edge's; where none
// does, the last above the base (the selection splits such a patch), the finest with a finite
// error at the base.
float chooseErrorLevel(bool interior, int row, float dist) {
    float scale = errorScale(dist);
    int finest = u_levelFirst;
    for (int s = u_levelFirst; s <= u_levelLast; s += u_levelStep) {
        float e = tableAt(u_edgeErrors, row + s - 1);
        if (interior) {
            e = tableAt(u_interiorErrors, row + s - 1);
            if (!g_exact) e = max(e, tableAt(u_ringWindow, row + s - 1));
        }
        if (e * scale <= u_lodKnob) return float(s);
        if (e < kInfinity) finest = s;
    }
    return float(g_level == 0 ? finest : u_levelLast);
}

// The corners of engine/terrain/PatchGrid.cpp: border patches end at the map's last texel.
vec2 patchLo(int qx, int qz) { return vec2(qx, qz) * float(g_texels); }
vec2 patchHi(int qx, int qz) { return min(patchLo(qx, qz) + float(g_texels), u_mapSize - 1.0); }

float patchDepth(int qx, int qz) {
    int q = g_patchBase + qz * g_count.x + qx;
    vec2 lo = patchLo(qx, qz), hi = patchHi(qx, qz);
    return boxDepth(vec3(lo.x * u_texelSize.x, tableAt(u_patchBounds, q * 8), lo.y * u_texelSize.y),
                    vec3(hi.x * u_texelSize.x, tableAt(u_patchBounds, q * 8 + 1), hi.y * u_texelSize.y));
}

// quarterDepths(), quartersError() and chooseQuarterLevel() in engine/terrain/LodPolicy.cpp.
vec4 quarterDepths(int qx, int qz) {
    int q = g_patchBase + qz * g_count.x + qx;
    vec2 lo = patchLo(qx, qz), hi = patchHi(qx, qz);
    vec2 mid = vec2(ivec2(lo + hi) / 2);
    vec4 d;
    for (int k = 0; k < 4; ++k) {
        vec2 a = vec2((k & 1) != 0 ? mid.x : lo.x, (k & 2) != 0 ? mid.y : lo.y);
        vec2 c = vec2((k & 1) != 0 ? hi.x : mid.x, (k & 2) != 0 ? hi.y : mid.y);
        int h = u_quarterRanges + (q * 4 + k) * 2;
        d[k] = boxDepth(vec3(a.x * u_texelSize.x, tableAt(u_quarters, h), a.y * u_texelSize.y),
                        vec3(c.x * u_texelSize.x, tableAt(u_quarters, h + 1), c.y * u_texelSize.y));
    }
    return d;
}

float worse(float a, float b) { return b <= a ? a : b; }

float quartersError(int q, int s, vec4 d) {
    float worst = 0.0;
    for (int k = 0; k < 4; ++k) worst = worse(worst, tableAt(u_quarters, (q * 4 + k) * u_maxSegments + s - 1) * errorScale(d[k]));
    return worst;
}

// The interior level of patch (qx, qz); 1 outside the grid.
float interiorLevel(int qx, int qz) {
    if (qx < 0 || qz < 0 || qx >= g_count.x || qz >= g_count.y) return 1.0;
    if (g_exact) {
        vec4 d = quarterDepths(qx, qz);
        int q = g_patchBase + qz * g_count.x + qx;
        ivec2 extent = ivec2(patchHi(qx, qz) - patchLo(qx, qz));
        int best = u_levelLast;
        float least = kInfinity;
        for (int s = u_levelFirst; s <= u_levelLast; s += u_levelStep) {
            float e = quartersError(q, s, d);
            if (e <= u_lodKnob) return float(s);
            if (e < least) {
                least = e;
                best = s;
            }
        }
        return float(best > max(extent.x, extent.y) ? best : u_levelLast);
    }
    return chooseErrorLevel(true, (g_patchBase + qz * g_count.x + qx) * u_maxSegments, patchDepth(qx, qz));
}

// ErrorBounds::subTexelStrip() in engine/terrain/ErrorBounds.h: the patch's level side is g_texels.
float subTexelStrip(int q, int side, int outer, int inner, ivec2 extent) {
    int n = g_texels, m = u_maxSegments / n;
    if (g_level >= u_subTexelLevels || extent.x != n || extent.y != n || inner % n != 0 || inner < n || inner > u_maxSegments ||
        outer < 1 || outer > u_maxSegments)
        return kInfinity;
    int pattern = u_subTexel + u_subTexelPairs[g_level] + ((side * m + inner / n - 1) * u_maxSegments + outer - 1) * 2;
    int roughness = u_subTexel + q * 8 + side * 2;
    return tableAt(u_rings, pattern) * tableAt(u_rings, roughness) + tableAt(u_rings, pattern + 1) * tableAt(u_rings, roughness + 1);
}

// innerError() in engine/terrain/LodPolicy.cpp; shift: PatchRef::shift.
float innerError(int q, ivec4 edges, float outer[4], int s, ivec2 extent, vec4 d, vec4 strip, vec4 shift, float limit) {
    int size = max(extent.x, extent.y);
    float worst = quartersError(q, s, d);
    for (int e = 0; e < 4 && worst <= limit; ++e) {
        int o = int(outer[e]), k = o - s;
        float error = 0.0;
        if (s >= size) {
            if (o != s) {
                float bound = subTexelStrip(q, e, o, s, extent);
                error = isinf(bound) ? bound : worse(tableAt(u_edgeErrors, edges[e] * u_maxSegments + o - 1), bound);
            }
        } else if (s >= (e % 2 == 0 ? extent.x : extent.y)) {
            error = 0.0;
        } else if (k < -u_ringBand || k > u_ringBand || s > g_ringInner) {
            error = kInfinity;
        } else {
            int row = g_ringBase + ((q - g_patchBase) * 4 + e) * g_ringInner * (2 * u_ringBand + 1);  // + RingPatterns::pairRow(outer, s)
            error = tableAt(u_rings, row + (s - 1) * (2 * u_ringBand + 1) + k + u_ringBand);
        }
        worst = worse(worst, (error + shift[e]) * errorScale(strip[e]));
    }
    return worst;
}

// chooseInnerLevel() in engine/terrain/LodPolicy.cpp (edges: the patch's edge numbers, as GL's
// outer levels; join: PatchNode::join), split over the control shader's invocations:
// `lane` of `lanes` tries every lanes-th candidate from the first and returns the first that meets
// the target, or 0; the smallest of the lanes' answers is the serial scan's. Where it finds none,
// `best` is its candidate of least error `least` (the first of equals; 0 and +infinity where all
// are infinite), and the least of the lanes' is the twin's fall-back; past those, innerFallback().
float chooseInnerLevel(int px, int pz, ivec4 edges, ivec4 join, float outer[4], float interior, int lane, int lanes, out float best,
                       out float least) {
    int q = g_patchBase + pz * g_count.x + px;
    vec4 shift = vec4(0.0);
    for (int e = 0; e < 4; ++e)
        if (join[e] < 0) shift[e] = tableAt(u_edgeRanges, u_edgeShifts + edges[e]);
    vec4 d = quarterDepths(px, pz);
    vec4 strip = vec4(min(d[0], d[2]), min(d[0], d[1]), min(d[1], d[3]), min(d[2], d[3]));
    ivec2 extent = ivec2(patchHi(px, pz) - patchLo(px, pz));
    int last = int(u_maxLevel);
    bool coarsest = outer[0] == 1.0 && outer[1] == 1.0 && outer[2] == 1.0 && outer[3] == 1.0;
    int first = max(int(interior), coarsest ? 1 : 2) + lane;
    best = 0.0;
    least = kInfinity;
    for (int s = first; s <= last; s += lanes)
        if (innerError(q, edges, outer, s, extent, d, strip, shift, u_lodKnob) <= u_lodKnob) return float(s);
    for (int s = first; s <= last; s += lanes) {
        float e = innerError(q, edges, outer, s, extent, d, strip, shift, least);
        if (e < least) {
            least = e;
            best = float(s);
        }
    }
    return 0.0;
}

float innerFallback(int px, int pz) {
    ivec2 extent = ivec2(patchHi(px, pz) - patchLo(px, pz));
    return float(min(int(u_maxLevel), max(extent.x, extent.y)));
}

float errorEdgeLevel(vec3 a, vec3 b, int edge) {
    canonical(a, b);
    float d = boxDepth(vec3(a.x, tableAt(u_edgeRanges, edge * 2), a.z), vec3(b.x, tableAt(u_edgeRanges, edge * 2 + 1), b.z));
    return chooseErrorLevel(false, edge * u_maxSegments, d);
}
#endif
