// Gooch illustration edges (Gooch et al. 1998; Saito and Takahashi 1990's G-buffer edges): a
// full-screen pass over the terrain pass's edge data (unit world normal, view depth), blended
// black over the frame where the surface ends (silhouettes) or folds (creases). An image-space
// pass rather than back faces in heavy black: core-profile GL has no wide lines, back faces give
// silhouettes only, and a heightfield's ridges are creases seen from the front.
#include "render/fullscreen.glsl"

#ifdef STAGE_FRAGMENT
// xyz: unit world normal; w: view depth, 0 where no surface was drawn. Multisampled with the frame
// (EDGE_DATA_MULTISAMPLE), read at its first sample: the edge data of a single-sampled frame, so
// the lines are the same, drawn over the antialiased surface.
#ifdef EDGE_DATA_MULTISAMPLE
uniform sampler2DMS u_edgeData;
ivec2 edgeDataSize() { return textureSize(u_edgeData); }
#else
uniform sampler2D u_edgeData;
ivec2 edgeDataSize() { return textureSize(u_edgeData, 0); }
#endif
vec4 edgeData(ivec2 p) { return texelFetch(u_edgeData, p, 0); }  // sample 0, or level 0
uniform int u_edgeWidthPx;     // neighbours this many pixels away are compared
uniform float u_creaseCos;     // cosine of the crease angle
layout(location = 0) out vec4 o_colour;

// 1 / depth is affine across the screen on a plane, so its second difference over three pixels
// in a row is zero there and large where the row steps from one surface to another.
const float kSilhouetteStep = 0.06;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy), last = edgeDataSize() - 1;
    vec4 c = edgeData(p);
    if (c.w <= 0.0) discard;  // the sky: edges are drawn on the surface's side
    float edge = 0.0;
    for (int axis = 0; axis < 2; ++axis) {
        ivec2 d = axis == 0 ? ivec2(u_edgeWidthPx, 0) : ivec2(0, u_edgeWidthPx);
        vec4 a = edgeData(clamp(p - d, ivec2(0), last));
        vec4 b = edgeData(clamp(p + d, ivec2(0), last));
        if (a.w <= 0.0 || b.w <= 0.0) {
            edge = 1.0;
            break;
        }
        float step = abs(c.w / a.w + c.w / b.w - 2.0);
        edge = max(edge, smoothstep(kSilhouetteStep, 2.0 * kSilhouetteStep, step));
        float turn = min(dot(a.xyz, c.xyz), dot(b.xyz, c.xyz));
        edge = max(edge, 1.0 - smoothstep(u_creaseCos - 0.03, u_creaseCos + 0.03, turn));
    }
    o_colour = vec4(0.0, 0.0, 0.0, edge);
}
#endif
