// Tessellated heightfield terrain, every stage of the program behind STAGE_* defines.
// Outer levels come from each edge alone (lod.glsl), so neighbouring patches agree and the
// surface is watertight; positions are `precise` so both patches evaluate shared edges bit-identically.
// Each stage gets only the defines that reach it (engine/render/RenderKey.h): the policy the
// control stage, the spacing the evaluation stage, the shading model the fragment stage (and the
// evaluation stage for Gouraud).

uniform vec2 u_mapSize;      // width, height in texels
uniform vec2 u_texelSize;    // metres between texels: x east, y south (model z)
uniform mat4 u_modelToWorld;
uniform mat4 u_worldToCamera;
uniform mat4 u_cameraToScreen;
uniform mat3 u_normalMatrix;
uniform vec3 u_cameraPosition;  // the drawing camera in the shaders' world space (shading)

#if defined(STAGE_TESS_CONTROL) || defined(STAGE_TESS_EVALUATION)
// The frame's patches in draw order (engine/terrain/PatchTree.h, PatchNode): cell (level, px, pz),
// join per side; and per tree level (patches along x, along z, first patch, first edge).
struct PatchNode {
    ivec4 cell;
    ivec4 join;
};
layout(std430, binding = 8) readonly buffer PatchNodes {
    ivec4 levels[8];
    PatchNode nodes[];
} u_nodes;
uniform int u_firstPatch;  // draw order of the draw's first patch (gl_PrimitiveID restarts in each draw)
int globalPatch(ivec4 cell) { return u_nodes.levels[cell.x].z + cell.z * u_nodes.levels[cell.x].x + cell.y; }
#include "terrain/height.glsl"
#endif

#ifdef STAGE_VERTEX
layout(location = 0) in vec2 i_texel;
out VertexData { vec2 texel; } o_vertex;
void main() { o_vertex.texel = i_texel; }
#endif

#ifdef STAGE_TESS_CONTROL
layout(vertices = 4) out;
in VertexData { vec2 texel; } i_vertex[];
out VertexData { vec2 texel; } o_vertex[];
#ifdef EFFECT_LEVEL_CAPTURE
layout(std430, binding = 0) writeonly buffer LevelCapture { float levels[]; } u_capture;
#endif
#ifdef EFFECT_LOD_COLOUR
patch out float o_patchLevel;  // the patch's highest level over the maximum, for tinting
#endif
patch out ivec4 o_join;  // PatchNode::join
uniform float u_maxLevel;  // GL_MAX_TESS_GEN_LEVEL

// The patch's levels, written where the stages after it and the instruments read them.
void emitLevels(int drawIndex, ivec4 join, float outer[4], float inner[2]) {
    o_join = join;
    for (int i = 0; i < 4; ++i) gl_TessLevelOuter[i] = outer[i];
    gl_TessLevelInner[0] = inner[0];
    gl_TessLevelInner[1] = inner[1];
#ifdef EFFECT_LOD_COLOUR
    o_patchLevel = max(max(max(outer[0], outer[1]), max(outer[2], outer[3])), max(inner[0], inner[1])) / u_maxLevel;
#endif
#ifdef EFFECT_LEVEL_CAPTURE
    int base = drawIndex * 6;
    for (int i = 0; i < 4; ++i) u_capture.levels[base + i] = outer[i];
    u_capture.levels[base + 4] = inner[0];
    u_capture.levels[base + 5] = inner[1];
#endif
}

#ifdef EFFECT_GIVEN_LEVELS
// The CPU twin's levels, six a drawn patch (outer 0-3, inner 0-1): the triangle budget searched
// them, so the tessellator makes exactly the triangles it predicted (terrain/TriangleBudget.h).
layout(std430, binding = 1) readonly buffer GivenLevels { float levels[]; } u_given;
void main() {
    o_vertex[gl_InvocationID].texel = i_vertex[gl_InvocationID].texel;
    if (gl_InvocationID != 0) return;
    int drawIndex = u_firstPatch + gl_PrimitiveID, base = drawIndex * 6;
    float outer[4] = float[4](u_given.levels[base], u_given.levels[base + 1], u_given.levels[base + 2], u_given.levels[base + 3]);
    emitLevels(drawIndex, u_nodes.nodes[drawIndex].join, outer, float[2](u_given.levels[base + 4], u_given.levels[base + 5]));
}
#else
#include "terrain/lod.glsl"
#include "terrain/culling.glsl"

// A corner's height is the map's texel; under HEIGHT_PYRAMID fetched from the level the patch
// samples (the same value), so that patches above the base read no tile of the map itself.
vec3 cornerModel(vec2 texel, int level) {
#ifdef HEIGHT_PYRAMID
    float h = pyramidTexel(u_pyramidOf[level], ivec2(texel));
#else
    float h = heightTexel(ivec2(texel));
#endif
    return vec3(texel.x * u_texelSize.x, h, texel.y * u_texelSize.y);
}

#ifdef LOD_ERROR_BOUNDED
// Error-bounded LOD shares its search among the four invocations, which run side by side: lane i
// finds side i's outer level (p_side), then every fourth inner candidate (p_inner, 0: none met;
// p_best of error p_least where none did); invocation 0 gathers them after each barrier. On
// llvmpipe this took a frame of Everest's low flight from 11.0 to 9.4 ms of CPU time (its
// overview: within the noise).
patch out float p_side[4], p_inner[4], p_best[4], p_least[4];
const ivec2 kNeighbour[4] = ivec2[4](ivec2(-1, 0), ivec2(0, -1), ivec2(1, 0), ivec2(0, 1));
const ivec2 kSideCorners[4] = ivec2[4](ivec2(0, 3), ivec2(0, 1), ivec2(1, 2), ivec2(3, 2));
#endif

void main() {
    o_vertex[gl_InvocationID].texel = i_vertex[gl_InvocationID].texel;
#ifndef LOD_ERROR_BOUNDED
    if (gl_InvocationID != 0) return;  // the other policies' levels are a few lines: one invocation
#endif
    int drawIndex = u_firstPatch + gl_PrimitiveID;
    PatchNode node = u_nodes.nodes[drawIndex];
    useLevel(node.cell.x);
    int px = node.cell.y, pz = node.cell.z, patchId = globalPatch(node.cell);
    vec3 l[4], c[4];
    for (int i = 0; i < 4; ++i) {
        l[i] = cornerModel(i_vertex[i].texel, node.cell.x);
        c[i] = (u_modelToWorld * vec4(l[i], 1.0)).xyz;
    }
    bool culled = false;
#ifdef EFFECT_CULLING
    culled = patchCulled(l[0], l[2], patchId * 8);
#endif
#ifdef LOD_ERROR_BOUNDED
    // Edge numbering of engine/terrain/ErrorBounds.h (EdgeIds). An edge takes at least the
    // interior levels on both its sides; with exact rings the interior may rise above it.
    int lane = gl_InvocationID;
    float level = 0.0;
    int alongZ = g_edgeBase + g_count.x * (g_count.y + 1) + pz * (g_count.x + 1) + px, alongX = g_edgeBase + pz * g_count.x + px;
    ivec4 edges = ivec4(alongZ, alongX, alongZ + 1, alongX + g_count.x);  // as GL's outer levels
    if (!culled) {
        level = interiorLevel(px, pz);
        ivec2 n = ivec2(px, pz) + kNeighbour[lane];
        p_side[lane] = max(max(errorEdgeLevel(l[kSideCorners[lane].x], l[kSideCorners[lane].y], edges[lane]), level),
                           interiorLevel(n.x, n.y));
    }
    barrier();
    float sides[4] = joined(float[4](p_side[0], p_side[1], p_side[2], p_side[3]), node.join);
    if (!culled && g_exact) {
        float best, least;
        p_inner[lane] = chooseInnerLevel(px, pz, edges, node.join, sides, level, lane, 4, best, least);
        p_best[lane] = best;
        p_least[lane] = least;
    }
    barrier();
    if (gl_InvocationID != 0) return;
#endif
    float outer[4] = float[4](0.0, 0.0, 0.0, 0.0);
    float inner[2] = float[2](0.0, 0.0);
    if (!culled) {
#if defined(LOD_UNIFORM)
        float level = clampLevel(u_lodKnob);
        outer = float[4](level, level, level, level);
        inner = float[2](level, level);
#elif defined(LOD_DISTANCE)
        outer = float[4](distanceEdgeLevel(c[0], c[3]), distanceEdgeLevel(c[0], c[1]), distanceEdgeLevel(c[1], c[2]),
                         distanceEdgeLevel(c[3], c[2]));
        vec3 centre = (c[0] + c[1] + c[2] + c[3]) * 0.25;
        float d = max(length(u_lodEye - centre), kMinLodDistance);
        inner = float[2](clampLevel(u_lodKnob * length(vec2(c[1].x - c[0].x, c[1].z - c[0].z)) / d),
                         clampLevel(u_lodKnob * length(vec2(c[3].x - c[0].x, c[3].z - c[0].z)) / d));
#elif defined(LOD_EDGE_PIXELS)
        outer = float[4](edgePixelsLevel(c[0], c[3]), edgePixelsLevel(c[0], c[1]), edgePixelsLevel(c[1], c[2]),
                         edgePixelsLevel(c[3], c[2]));
        vec3 centre = (c[0] + c[1] + c[2] + c[3]) * 0.25;
        float d = max(length(u_lodEye - centre), kMinLodDistance);
        inner = float[2](clampLevel(length(c[1] - c[0]) * u_focalPx / d / u_lodKnob),
                         clampLevel(length(c[3] - c[0]) * u_focalPx / d / u_lodKnob));
#elif defined(LOD_ERROR_BOUNDED)
        outer = sides;
        inner = float[2](level, level);
        if (g_exact) {
            float found = 0.0, best = 0.0, least = kInfinity;
            for (int i = 0; i < 4; ++i) {
                if (p_inner[i] > 0.0 && (found == 0.0 || p_inner[i] < found)) found = p_inner[i];
                if (p_least[i] < least || (p_least[i] == least && p_best[i] > 0.0 && p_best[i] < best)) {
                    least = p_least[i];
                    best = p_best[i];
                }
            }
            inner[0] = inner[1] = found > 0.0 ? found : best > 0.0 ? best : innerFallback(px, pz);
        }
#endif
#ifndef LOD_ERROR_BOUNDED
        outer = joined(outer, node.join);
#endif
    }
    emitLevels(drawIndex, node.join, outer, inner);
}
#endif  // EFFECT_GIVEN_LEVELS
#endif

#ifdef STAGE_TESS_EVALUATION
#if !defined(SPACING)
#error "SPACING must be defined: equal_spacing, fractional_even_spacing or fractional_odd_spacing"
#endif
#ifdef SHADING_GOURAUD
#include "render/shading.glsl"
#endif
layout(quads, SPACING, ccw) in;
in VertexData { vec2 texel; } i_vertex[];
#ifdef EFFECT_LOD_COLOUR
patch in float o_patchLevel;
#endif
patch in ivec4 o_join;
out SurfaceData {
#include "terrain/surface_data.glsl"
} o_surface;

// A vertex on a side with a 2:1 join (PatchNode::join), placed along the side: its index i among
// the coarse side's 2f segments from that side's low end, then start + i * (length / 2f), the
// same expression of the same numbers in the coarse patch and in both fine ones, so the join is
// bit-identical; the ends and the middle are the integer corners themselves (`corner` set true).
// Under fractional odd spacing the coarse side has 2f + 1 segments and its middle one folds to
// nothing. coord: the tessellation coordinate along the side; lo and size: this patch's along that axis.
float alongJoin(int join, float coord, float lo, float size, inout bool corner) {
    int f, i;
    float start, length;
    if (join > 0) {
        f = join / 2;
        start = lo;
        length = size;
        int n = int(round(coord * float(join)));
        i = (join % 2 == 1 && n > f) ? n - 1 : n;
    } else {
        f = -join;
        length = size * 2.0;
        start = floor(lo / length) * length;
        i = int(round(coord * float(f))) + (lo > start ? f : 0);
    }
    corner = corner || i == 0 || i == f || i == 2 * f;
    if (i == 0) return start;
    if (i == f) return start + size * (join > 0 ? 0.5 : 1.0);
    if (i == 2 * f) return start + length;
    precise float at = start + float(i) * (length / float(2 * f));
    return at;
}
#ifdef EFFECT_WORLD_POSITION
// The patch's height range (engine/terrain/ErrorBounds.h, patchBounds), which every genuine
// fragment of the patch lies within.
#include "terrain/tables.glsl"
uniform samplerBuffer u_patchBounds;
#endif

#ifdef EFFECT_EDGE_NUDGE
// As in the conformance suites' common_edge tests: every vertex on a patch edge (and off the map's
// border) moves sideways by +-u_nudgeTexels, by the parity of its texel coordinates' bits, with its
// height kept, so a shared vertex that differs in one bit between its two patches opens a gap the
// background shows through. Interior vertices stay, so no patch spills over its neighbour and
// hides the gap. u_nudgeBreak flips the lowest bit of x in the black squares of a checkerboard of
// patches: the negative control that proves the test can see such a gap.
uniform float u_nudgeTexels;
uniform bool u_nudgeBreak;
vec2 edgeNudge(vec2 t) {
    bool onEdge = gl_TessCoord.x == 0.0 || gl_TessCoord.x == 1.0 || gl_TessCoord.y == 0.0 || gl_TessCoord.y == 1.0;
    if (!onEdge || t.x <= 0.0 || t.y <= 0.0 || t.x >= u_mapSize.x - 1.0 || t.y >= u_mapSize.y - 1.0) return t;
    ivec4 cell = u_nodes.nodes[u_firstPatch + gl_PrimitiveID].cell;
    if (u_nudgeBreak && ((cell.y + cell.z) & 1) == 1)
        t.x = uintBitsToFloat(floatBitsToUint(t.x) ^ 1u);
    uvec2 b = floatBitsToUint(t);
    return t + (((bitCount(b.x) + bitCount(b.y)) & 1) == 1 ? u_nudgeTexels : -u_nudgeTexels);
}
#endif

void main() {
    // Corners hold integer texel positions, so mix() at u or v of exactly 0 or 1 is exact and a
    // shared edge is the same expression of the same values in both patches.
    precise vec2 texel = mix(mix(i_vertex[0].texel, i_vertex[1].texel, gl_TessCoord.x),
                             mix(i_vertex[3].texel, i_vertex[2].texel, gl_TessCoord.x), gl_TessCoord.y);
    vec2 first = i_vertex[0].texel, size = i_vertex[2].texel - i_vertex[0].texel;
    // Under HEIGHT_PYRAMID the patch samples its tree level's pyramid level, a fine side of a join
    // the coarse side's, and every corner (and a join's middle) fetches its texel, which all
    // levels hold alike: so both patches of any shared vertex take the same height.
    bool corner = (gl_TessCoord.x == 0.0 || gl_TessCoord.x == 1.0) && (gl_TessCoord.y == 0.0 || gl_TessCoord.y == 1.0);
    bool fineSide = false;
    for (int side = 0; side < 4; ++side) {
        bool on = side % 2 == 0 ? gl_TessCoord.x == float(side / 2) : gl_TessCoord.y == float(side / 2);
        if (o_join[side] == 0 || !on) continue;
        if (side % 2 == 0)
            texel.y = alongJoin(o_join[side], gl_TessCoord.y, first.y, size.y, corner);
        else
            texel.x = alongJoin(o_join[side], gl_TessCoord.x, first.x, size.x, corner);
        fineSide = fineSide || o_join[side] < 0;
    }
#ifdef HEIGHT_PYRAMID
    int treeLevel = u_nodes.nodes[u_firstPatch + gl_PrimitiveID].cell.x;
    int level = u_pyramidOf[fineSide ? min(treeLevel + 1, 7) : treeLevel];
    float h = corner ? pyramidTexel(level, ivec2(texel)) : pyramidHeightAt(level, texel);
#else
    float h = heightAt(texel);
#endif
#ifdef EFFECT_EDGE_NUDGE
    vec2 placed = edgeNudge(texel);
#else
    vec2 placed = texel;
#endif
    precise vec4 world = u_modelToWorld * vec4(placed.x * u_texelSize.x, h, placed.y * u_texelSize.y, 1.0);
    o_surface.world = world.xyz;
    o_surface.height = h;
#ifndef EFFECT_WIREFRAME
    // Central differences in world units, one-sided at the map's border over the distance there
    // is (clamped samples over the full 2 texels would halve the gradient): Heightmap::normalAt().
    // Under HEIGHT_PYRAMID over the lattice of the level the height came from.
#ifdef HEIGHT_PYRAMID
    float step = float(1 << level);
    vec2 lo = max(texel - step, vec2(0.0)), hi = min(texel + step, vec2(latticeSide(level) - 1) * step);
#define HEIGHT_SAMPLE(at) pyramidHeightAt(level, at)
#else
    vec2 lo = max(texel - 1.0, vec2(0.0)), hi = min(texel + 1.0, u_mapSize - 1.0);
#define HEIGHT_SAMPLE(at) heightAt(at)
#endif
    float dx = (HEIGHT_SAMPLE(vec2(hi.x, texel.y)) - HEIGHT_SAMPLE(vec2(lo.x, texel.y))) / ((hi.x - lo.x) * u_texelSize.x);
    float dz = (HEIGHT_SAMPLE(vec2(texel.x, hi.y)) - HEIGHT_SAMPLE(vec2(texel.x, lo.y))) / ((hi.y - lo.y) * u_texelSize.y);
#undef HEIGHT_SAMPLE
    vec3 normal = normalize(u_normalMatrix * vec3(-dx, 1.0, -dz));
    o_surface.normal = normal;
#else
    o_surface.normal = vec3(0.0, 1.0, 0.0);
#endif
#if defined(SHADING_GOURAUD) && defined(EFFECT_IMAGERY)
    o_surface.colour = shadeAlbedo(world.xyz, normal, vec3(1.0));  // the fragment stage multiplies in the imagery
#elif defined(SHADING_GOURAUD)
    o_surface.colour = shade(world.xyz, normal, h);
#endif
#if defined(EFFECT_WORLD_POSITION) || defined(EFFECT_IMAGERY)
    o_surface.texel = texel;
#endif
#ifdef EFFECT_LOD_COLOUR
    o_surface.lodLevel = o_patchLevel;
#endif
#ifdef EFFECT_WORLD_POSITION
    o_surface.patchTexels = vec4(min(i_vertex[0].texel, i_vertex[2].texel), max(i_vertex[0].texel, i_vertex[2].texel));
    int boundsBase = globalPatch(u_nodes.nodes[u_firstPatch + gl_PrimitiveID].cell) * 8;
    o_surface.patchHeights = vec2(tableAt(u_patchBounds, boundsBase), tableAt(u_patchBounds, boundsBase + 1));
    o_surface.barycentric = vec3(0.0);  // set per triangle by the geometry stage
#endif
    gl_Position = u_cameraToScreen * (u_worldToCamera * world);
}
#endif

#ifdef STAGE_GEOMETRY
// Under EFFECT_WORLD_POSITION only, passing the evaluation stage's block on: each corner of a
// triangle takes its own weight, so that the fragment stage can tell a point on its triangle from
// one the rasterizer extrapolated off it.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in SurfaceData {
#include "terrain/surface_data.glsl"
} i_surface[];
out SurfaceData {
#include "terrain/surface_data.glsl"
} o_surface;
void main() {
    for (int i = 0; i < 3; ++i) {
        o_surface.world = i_surface[i].world;
        o_surface.normal = i_surface[i].normal;
        o_surface.height = i_surface[i].height;
#ifdef SHADING_GOURAUD
        o_surface.colour = i_surface[i].colour;
#endif
#ifdef EFFECT_LOD_COLOUR
        o_surface.lodLevel = i_surface[i].lodLevel;
#endif
        o_surface.texel = i_surface[i].texel;
        o_surface.patchTexels = i_surface[i].patchTexels;
        o_surface.patchHeights = i_surface[i].patchHeights;
        o_surface.barycentric = vec3(i == 0, i == 1, i == 2);
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
}
#endif

#ifdef STAGE_FRAGMENT
#if !defined(SHADING_PHONG) && !defined(SHADING_GOURAUD) && !defined(SHADING_GOOCH) && !defined(EFFECT_WIREFRAME)
#error "one of SHADING_PHONG, SHADING_GOURAUD, SHADING_GOOCH (or EFFECT_WIREFRAME) must be defined"
#endif
#if !defined(EFFECT_WIREFRAME) && !defined(SHADING_GOURAUD)
#include "render/shading.glsl"
#endif
in SurfaceData {
#include "terrain/surface_data.glsl"
} i_surface;
layout(location = 0) out vec4 o_colour;
#ifdef EFFECT_EDGES
// For the edges pass (shaders/render/edges.glsl): the unit world normal and the view depth
// (1 / gl_FragCoord.w, the clip w of a perspective projection).
layout(location = 2) out vec4 o_edgeData;
#endif
#ifdef EFFECT_WORLD_POSITION
// Alpha 1 marks covered pixels, 2 those whose interpolated position lies off their own triangle
// or outside their own patch's box: the rasterizer extrapolated a sliver triangle's attributes
// (render::pixelErrors() reports them). Such a point slides along its pixel's ray, so neither the
// reprojection nor the depth check sees it; its weights on the triangle's corners (interpolated
// as the position is) leave [0, 1]. The slack: float rounding of the weights, positions and heights.
layout(location = 1) out vec4 o_world;
const float kPatchSlackTexels = 1e-3;
const float kPatchSlackMetres = 1e-2;
const float kTriangleSlack = 1e-3;
#endif

#ifdef EFFECT_LOD_COLOUR
// Blue for level 1 through green to red at the maximum.
vec3 lodTint(float t) { return clamp(vec3(2.0 * t - 0.5, 1.5 - abs(2.0 * t - 1.0) * 1.5, 1.0 - 2.0 * t), 0.15, 1.0); }
#endif

#ifdef EFFECT_CONTOURS
uniform float u_contourInterval;  // metres of height between lines
uniform float u_contourWidthPx;   // line width in pixels
uniform bool u_contourPrefilter;  // false: point-sampled (the antialiasing test's foil)
// How much of the pixel the contour lines cover. The lines are a pulse train in height h: 1 within
// W/2 of every multiple of the interval I, W being the width in pixels times |grad h| (metres per
// pixel across the lines), so they keep their pixel width at any distance. Prefiltered: the
// train's exact mean over the pixel's square, across which h is linear in the screen, h0 + a u +
// b v (a, b = |dFdx h|, |dFdy h|, u and v in [-1/2, 1/2]): the second difference of the train's
// second antiderivative at the square's corners over a b (analytic box prefiltering, as in Ebert
// et al., "Texturing and Modeling", and Quilez's filtered grids); a square that h crosses along
// one axis only takes the first antiderivative's difference.
// y from the start of a period: F(y) = floor(y / I) W + min(mod(y, I), W), and pulseG its integral.
float pulseF(float y, float I, float W) { return floor(y / I) * W + min(mod(y, I), W); }
float pulseG(float y, float I, float W) {
    float n = floor(y / I), r = y - n * I;
    return I * W * n * (n - 1.0) * 0.5 + n * (W * I - 0.5 * W * W) + n * W * r +
           (r <= W ? 0.5 * r * r : 0.5 * W * W + W * (r - W));
}
float contourCoverage(float h) {
    float a = abs(dFdx(h)), b = abs(dFdy(h));
    // Lines wider than their interval merge: the surface is all line (and the antiderivatives below
    // assume W <= I).
    float I = u_contourInterval, W = min(u_contourWidthPx * max(length(vec2(a, b)), 1e-6), I);
    float c = h + 0.5 * W;  // the train shifted so that each line starts a period
    if (!u_contourPrefilter) return mod(c, I) < W ? 1.0 : 0.0;
    float lo = c - 0.5 * (a + b), base = floor(lo / I) * I;  // corners from the period below: small values
    if (min(a, b) < 1e-2 * max(a, b)) {
        float m = max(max(a, b), 1e-6);
        return clamp((pulseF(c + 0.5 * m - base, I, W) - pulseF(c - 0.5 * m - base, I, W)) / m, 0.0, 1.0);
    }
    float y00 = lo - base, y10 = y00 + a, y01 = y00 + b, y11 = y00 + a + b;
    return clamp((pulseG(y11, I, W) - pulseG(y10, I, W) - pulseG(y01, I, W) + pulseG(y00, I, W)) / (a * b), 0.0, 1.0);
}
#endif

#ifdef EFFECT_FOG
#include "render/fog.glsl"
#endif
#ifdef EFFECT_IMAGERY
#include "terrain/imagery.glsl"
#endif

void main() {
#ifdef EFFECT_WIREFRAME
    o_colour = vec4(0.04, 0.05, 0.08, 1.0);
#else
#if defined(SHADING_GOURAUD) && defined(EFFECT_IMAGERY)
    vec3 colour = i_surface.colour * imageryAt(i_surface.texel);
#elif defined(SHADING_GOURAUD)
    vec3 colour = i_surface.colour;
#elif defined(EFFECT_IMAGERY)
    vec3 colour = shadeAlbedo(i_surface.world, normalize(i_surface.normal), imageryAt(i_surface.texel));
#else
    vec3 colour = shade(i_surface.world, normalize(i_surface.normal), i_surface.height);
#endif
#ifdef EFFECT_LOD_COLOUR
    colour *= lodTint(i_surface.lodLevel);
#endif
#ifdef EFFECT_CONTOURS
    colour = mix(colour, vec3(0.24, 0.16, 0.09), contourCoverage(i_surface.height));
#endif
#ifdef EFFECT_FOG
    colour = fogged(colour, i_surface.world);
#endif
    o_colour = vec4(colour, 1.0);
#ifdef EFFECT_EDGES
    o_edgeData = vec4(normalize(i_surface.normal), 1.0 / gl_FragCoord.w);
#endif
#endif
#ifdef EFFECT_WORLD_POSITION
    vec2 t = i_surface.texel;
    vec4 box = i_surface.patchTexels;
    bool inside = all(greaterThanEqual(t, box.xy - kPatchSlackTexels)) && all(lessThanEqual(t, box.zw + kPatchSlackTexels)) &&
                  i_surface.height >= i_surface.patchHeights.x - kPatchSlackMetres &&
                  i_surface.height <= i_surface.patchHeights.y + kPatchSlackMetres &&
                  all(greaterThanEqual(i_surface.barycentric, vec3(-kTriangleSlack)));
    o_world = vec4(i_surface.world, inside ? 1.0 : 2.0);
#endif
}
#endif
