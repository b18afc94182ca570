// Tessellates one quad per patch with levels read from a buffer, six a patch (outer 0-3, inner
// 0-1), and hands on its domain points: the driver's primitive count against PrimitiveCount's
// prediction (tests/gl/PrimitiveCountGLTest.cpp), and the transition rings captured by transform
// feedback (engine/render/RingCapture.cpp).
#if !defined(SPACING)
#error "SPACING must be defined"
#endif

#ifdef STAGE_VERTEX
void main() { gl_Position = vec4(0.0); }
#endif

#ifdef STAGE_TESS_CONTROL
layout(vertices = 1) out;
layout(std430, binding = 0) readonly buffer Levels { float levels[]; } u_levels;
uniform int u_firstPatch;  // gl_PrimitiveID restarts at 0 in every draw
void main() {
    int base = (u_firstPatch + gl_PrimitiveID) * 6;
    for (int i = 0; i < 4; ++i) gl_TessLevelOuter[i] = u_levels.levels[base + i];
    gl_TessLevelInner[0] = u_levels.levels[base + 4];
    gl_TessLevelInner[1] = u_levels.levels[base + 5];
}
#endif

#ifdef STAGE_TESS_EVALUATION
layout(quads, SPACING) in;
out vec2 o_uv;
void main() {
    o_uv = gl_TessCoord.xy;
    gl_Position = vec4(gl_TessCoord.xy, 0.0, 1.0);
}
#endif

#ifdef STAGE_FRAGMENT
layout(location = 0) out vec4 o_colour;
void main() { o_colour = vec4(1.0); }
#endif
