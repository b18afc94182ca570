// Tessellated heightfield terrain, every stage of the program behind STAGE_* defines.
// Outer levels come from each edge alone (lod.glsl), so neighbouring patches agree and the
// surface is watertight; positions are `precise` so both patches evaluate shared edges bit-identically.
#if !defined(SPACING)
#error "SPACING must be defined: equal_spacing, fractional_even_spacing or fractional_odd_spacing"
#endif
#if !defined(SHADING_PHONG) && !defined(SHADING_GOURAUD) && !defined(SHADING_GOOCH)
#error "one of SHADING_PHONG, SHADING_GOURAUD, SHADING_GOOCH must be defined"
#endif

uniform sampler2D u_height;  // metres; texel (i, j) is the height at texel position (i, j)
uniform vec2 u_mapSize;      // width, height in texels
uniform float u_texelSize;   // metres between texels
uniform mat4 u_modelToWorld;
uniform mat4 u_worldToCamera;
uniform mat4 u_cameraToScreen;
uniform mat3 u_normalMatrix;
uniform vec3 u_cameraPosition;  // world space

#ifdef STAGE_VERTEX
layout(location = 0) in vec2 i_texel;
out VertexData { vec2 texel; } o_vertex;
void main() { o_vertex.texel = i_texel; }
#endif

#ifdef STAGE_TESS_CONTROL
#include "terrain/lod.glsl"
layout(vertices = 4) out;
in VertexData { vec2 texel; } i_vertex[];
out VertexData { vec2 texel; } o_vertex[];
#ifdef EFFECT_LEVEL_CAPTURE
layout(std430, binding = 0) writeonly buffer LevelCapture { float levels[]; } u_capture;
#endif

vec3 cornerWorld(vec2 texel) {
    float h = texelFetch(u_height, ivec2(texel), 0).r;
    return (u_modelToWorld * vec4(texel.x * u_texelSize, h, texel.y * u_texelSize, 1.0)).xyz;
}

void main() {
    o_vertex[gl_InvocationID].texel = i_vertex[gl_InvocationID].texel;
    if (gl_InvocationID == 0) {
        vec3 c0 = cornerWorld(i_vertex[0].texel);
        vec3 c1 = cornerWorld(i_vertex[1].texel);
        vec3 c2 = cornerWorld(i_vertex[2].texel);
        vec3 c3 = cornerWorld(i_vertex[3].texel);
        float outer[4] = float[4](edgeLevel(c0, c3), edgeLevel(c0, c1), edgeLevel(c1, c2), edgeLevel(c3, c2));
        vec3 centre = (c0 + c1 + c2 + c3) * 0.25;
        float centreDistance = length(u_cameraPosition - centre);
        float inner[2] = float[2](lodLevel(length(vec2(c1.x - c0.x, c1.z - c0.z)), centreDistance),
                                  lodLevel(length(vec2(c3.x - c0.x, c3.z - c0.z)), centreDistance));
        for (int i = 0; i < 4; ++i) gl_TessLevelOuter[i] = outer[i];
        gl_TessLevelInner[0] = inner[0];
        gl_TessLevelInner[1] = inner[1];
#ifdef EFFECT_LEVEL_CAPTURE
        int base = gl_PrimitiveID * 6;
        for (int i = 0; i < 4; ++i) u_capture.levels[base + i] = outer[i];
        u_capture.levels[base + 4] = inner[0];
        u_capture.levels[base + 5] = inner[1];
#endif
    }
}
#endif

#ifdef STAGE_TESS_EVALUATION
#include "render/shading.glsl"
layout(quads, SPACING, ccw) in;
in VertexData { vec2 texel; } i_vertex[];
out SurfaceData {
    vec3 world;
    vec3 normal;
    float height;
#ifdef SHADING_GOURAUD
    vec3 colour;
#endif
} o_surface;

float heightAt(vec2 texel) { return textureLod(u_height, (texel + 0.5) / u_mapSize, 0.0).r; }

void main() {
    // Corners hold integer texel positions, so mix() at u or v of exactly 0 or 1 is exact and a
    // shared edge is the same expression of the same values in both patches.
    precise vec2 texel = mix(mix(i_vertex[0].texel, i_vertex[1].texel, gl_TessCoord.x),
                             mix(i_vertex[3].texel, i_vertex[2].texel, gl_TessCoord.x), gl_TessCoord.y);
    float h = heightAt(texel);
    precise vec4 world = u_modelToWorld * vec4(texel.x * u_texelSize, h, texel.y * u_texelSize, 1.0);
    // Central differences in world units.
    float dx = (heightAt(texel + vec2(1.0, 0.0)) - heightAt(texel - vec2(1.0, 0.0))) / (2.0 * u_texelSize);
    float dz = (heightAt(texel + vec2(0.0, 1.0)) - heightAt(texel - vec2(0.0, 1.0))) / (2.0 * u_texelSize);
    vec3 normal = normalize(u_normalMatrix * vec3(-dx, 1.0, -dz));
    o_surface.world = world.xyz;
    o_surface.normal = normal;
    o_surface.height = h;
#ifdef SHADING_GOURAUD
    o_surface.colour = shade(world.xyz, normal, h);
#endif
    gl_Position = u_cameraToScreen * (u_worldToCamera * world);
}
#endif

#ifdef STAGE_FRAGMENT
#include "render/shading.glsl"
in SurfaceData {
    vec3 world;
    vec3 normal;
    float height;
#ifdef SHADING_GOURAUD
    vec3 colour;
#endif
} i_surface;
layout(location = 0) out vec4 o_colour;

void main() {
#ifdef SHADING_GOURAUD
    o_colour = vec4(i_surface.colour, 1.0);
#else
    o_colour = vec4(shade(i_surface.world, normalize(i_surface.normal), i_surface.height), 1.0);
#endif
}
#endif
