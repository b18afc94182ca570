// GPU particles, advanced by a compute shader: each invocation owns one particle and reads
// nothing of the others, so the state is updated in place (no ping-pong between two copies) and
// u_steps steps run in one dispatch bit-identically to as many dispatches of one step. Random
// numbers come from a hash of (seed, particle, step) (Jarzynski and Olano 2020, PCG): a seed and a
// step count give the same state on every run. u_steps 0 initialises the state.
#ifdef STAGE_COMPUTE
layout(local_size_x = 256) in;

#include "particles/state.glsl"

uniform vec2 u_mapSize;       // texels
#include "terrain/height.glsl"
uniform vec2 u_texelSize;     // metres
uniform mat4 u_worldToModel;  // the shaders' world to the map's model space
uniform uint u_count;
uniform uint u_seed;
uniform uint u_firstStep;     // the steps already run: the random streams go on from there
uniform int u_steps;
uniform float u_dt;           // seconds per step
uniform vec3 u_wind;          // metres per second
uniform int u_rain;           // 1 rain, 0 snow

uint pcg(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}
// Uniform in [0, 1): the top 24 bits of the hash of (seed, particle, step, which).
float random01(uint particle, uint step, uint which) {
    return float(pcg(pcg(pcg(u_seed ^ 0x9e3779b9u) + particle) + step * 4u + which) >> 8) * (1.0 / 16777216.0);
}

// Falling at terminal speed, blown by the wind; snow drifts on a slow sway of its own.
vec3 fallVelocity(uint i, float time) {
    if (u_rain == 1) return vec3(0.0, -9.0, 0.0) + u_wind;
    float phase = 6.2831853 * random01(i, 0xffffffffu, 0u);
    return vec3(0.4 * sin(0.9 * time + phase), -1.0, 0.4 * cos(0.7 * time + phase)) + u_wind;
}

// The map's height under a model-space point, bilinear as the terrain's evaluation stage samples
// it; off the map there is no ground.
float groundAt(vec3 model) {
    vec2 texel = model.xz / u_texelSize;
    if (any(lessThan(texel, vec2(0.0))) || any(greaterThan(texel, u_mapSize - 1.0))) return -1e30;
    return heightAt(texel);
}

vec3 toModel(vec3 offset) { return (u_worldToModel * vec4(u_drawEye + offset, 1.0)).xyz; }

// Anew in the top tenth of the volume, at a random place across it.
Particle respawn(uint i, uint step, float time) {
    vec3 place = vec3(random01(i, step, 1u), 0.0, random01(i, step, 2u)) * u_volume;
    place.y = mod(u_cameraWrap.y + u_volume * (0.5 - 0.1 * random01(i, step, 3u)), u_volume);
    return Particle(vec4(place, 0.0), vec4(fallVelocity(i, time), kFalling));
}

Particle advance(Particle p, uint i, uint step) {
    float time = float(step) * u_dt;
    vec3 place = p.placeAge.xyz;
    float age = p.placeAge.w + u_dt;
    vec3 before = toModel(offsetFromEye(place));
    float ground = groundAt(before);
    if (p.velocityPhase.w == kLanded) {
        // Settled snow fades over 3 s, a splash lasts 0.2 s; one the camera's move wrapped off
        // the spot it landed on goes at once.
        float life = u_rain == 1 ? 0.2 : 3.0;
        if (age > life || abs(before.y - ground) > 0.5) return respawn(i, step, time);
        return Particle(vec4(place, age), p.velocityPhase);
    }
    vec3 v = fallVelocity(i, time);
    vec3 moved = place + v * u_dt;
    vec3 after = toModel(offsetFromEye(moved));
    float groundAfter = groundAt(after);
    if (after.y < groundAfter) {
        // Under the ground after a step: landed if it was above it before; a particle the
        // camera's move wrapped into the ground starts again instead.
        if (before.y < ground) return respawn(i, step, time);
        moved.y += groundAfter - after.y;  // onto the surface (model y is world up: the map is not tilted)
        return Particle(vec4(mod(moved, u_volume), 0.0), vec4(v, kLanded));
    }
    return Particle(vec4(mod(moved, u_volume), age), vec4(v, kFalling));
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    if (u_steps == 0) {
        vec3 place = vec3(random01(i, 0u, 1u), random01(i, 0u, 2u), random01(i, 0u, 3u)) * u_volume;
        u_particles[i] = Particle(vec4(place, 0.0), vec4(fallVelocity(i, 0.0), kFalling));
        return;
    }
    Particle p = u_particles[i];
    for (int s = 0; s < u_steps; ++s) p = advance(p, i, u_firstStep + uint(s) + 1u);
    u_particles[i] = p;
}
#endif
