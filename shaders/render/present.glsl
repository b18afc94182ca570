// Presents an offscreen frame in the bound framebuffer (a window): each output pixel the mean of
// its u_factor x u_factor texels (the box filter of render::boxDownsample; 1 copies), in linear
// float before the 8-bit store.
#include "render/fullscreen.glsl"

#ifdef STAGE_FRAGMENT
uniform sampler2D u_image;
uniform int u_factor;
layout(location = 0) out vec4 o_colour;

void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * u_factor;
    vec4 sum = vec4(0.0);
    for (int y = 0; y < u_factor; ++y)
        for (int x = 0; x < u_factor; ++x) sum += texelFetch(u_image, first + ivec2(x, y), 0);
    o_colour = sum / float(u_factor * u_factor);
}
#endif
