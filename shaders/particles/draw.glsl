// GPU particles drawn as camera-facing quads pulled from the state buffer (six vertices each, no
// vertex attributes): snowflakes as soft discs, raindrops as streaks along their motion on screen,
// splashes as small flat discs. Depth-tested against the terrain without writing depth, blended,
// shaded by the scene's model as flat ground facing the sky is, and fogged with the terrain's fog.
uniform vec3 u_cameraPosition;  // the eye in the shaders' world (shading and fog)
#include "particles/state.glsl"
#include "render/shading.glsl"
#ifdef EFFECT_FOG
#include "render/fog.glsl"
#endif

uniform int u_rain;  // 1 rain, 0 snow

#ifdef STAGE_VERTEX
uniform mat4 u_worldToCamera;
uniform mat4 u_cameraToScreen;
uniform float u_focalPx;  // pixels per metre at distance 1

out vec2 v_corner;  // the quad's own coordinates, [-1, 1]^2
flat out int v_streak;  // a falling raindrop: fades across its width, not from its centre
out float v_alpha;
out vec3 v_world;
#ifdef SHADING_GOURAUD
out vec3 v_colour;
#endif

const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
#endif

#ifdef STAGE_FRAGMENT
in vec2 v_corner;
flat in int v_streak;
in float v_alpha;
in vec3 v_world;
#ifdef SHADING_GOURAUD
in vec3 v_colour;
#endif
layout(location = 0) out vec4 o_colour;
#endif

vec3 particleAlbedo() { return u_rain == 1 ? vec3(0.70, 0.75, 0.82) : vec3(0.95, 0.96, 0.98); }

#ifdef STAGE_VERTEX
void main() {
    Particle p = u_particles[gl_VertexID / 6];
    vec2 corner = kCorners[gl_VertexID % 6];
    vec3 world = u_drawEye + offsetFromEye(p.placeAge.xyz);
    vec4 centre = u_worldToCamera * vec4(world, 1.0);
    float depth = max(-centre.z, 1e-3), age = p.placeAge.w;
    bool landed = p.velocityPhase.w == kLanded;
    float alpha = u_rain == 1 ? 0.7 : 0.9;
    vec2 axis = vec2(0.0, 1.0), halfSize;  // metres across and along axis
    if (u_rain == 1 && !landed) {
        // A streak as long as the drop falls in 1/15 s (a camera's shutter), along its motion on screen.
        vec2 v = (mat3(u_worldToCamera) * p.velocityPhase.xyz).xy;
        if (length(v) > 1e-6) axis = normalize(v);
        halfSize = vec2(0.008, 0.5 * length(p.velocityPhase.xyz) / 15.0);
    } else if (u_rain == 1) {
        halfSize = vec2(0.03 + 0.4 * age);  // the splash spreads and fades over its 0.2 s
        alpha *= 1.0 - age / 0.2;
    } else {
        halfSize = vec2(0.03);
        if (landed) alpha *= 1.0 - age / 3.0;  // settled snow melts away
    }
    // At least 1.5 pixels across: a smaller particle is drawn that wide and fainter by as much,
    // keeping its coverage, instead of flickering between pixels.
    float minHalf = 0.75 * depth / u_focalPx;
    for (int k = 0; k < 2; ++k)
        if (halfSize[k] < minHalf) {
            alpha *= halfSize[k] / minHalf;
            halfSize[k] = minHalf;
        }
    vec2 side = vec2(-axis.y, axis.x);
    vec3 placed = centre.xyz + vec3(side * corner.x * halfSize.x + axis * corner.y * halfSize.y, 0.0);
    gl_Position = u_cameraToScreen * vec4(placed, 1.0);
    v_corner = corner;
    v_streak = u_rain == 1 && !landed ? 1 : 0;
    v_alpha = max(alpha, 0.0);
    v_world = world;
#ifdef SHADING_GOURAUD
    v_colour = shadeAlbedo(world, vec3(0.0, 1.0, 0.0), particleAlbedo());
#endif
}
#endif

#ifdef STAGE_FRAGMENT
void main() {
    // Discs for snow and splashes; a streak fades across its width.
    float r = v_streak == 1 ? abs(v_corner.x) : length(v_corner);
    if (r > 1.0) discard;
    float alpha = v_alpha * (1.0 - smoothstep(0.5, 1.0, r));
#ifdef SHADING_GOURAUD
    vec3 colour = v_colour;
#else
    vec3 colour = shadeAlbedo(v_world, vec3(0.0, 1.0, 0.0), particleAlbedo());
#endif
#ifdef EFFECT_FOG
    colour = fogged(colour, v_world);
#endif
    o_colour = vec4(colour, alpha);
}
#endif
