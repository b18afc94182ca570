// Distance LOD (CPU twin: engine/terrain/DistanceLod.cpp; keep the two expression for expression).
uniform float u_lodScale;  // level of an edge seen from a distance equal to its length
uniform float u_maxLevel;  // GL_MAX_TESS_GEN_LEVEL

const float kMinLodDistance = 1e-3;

float lodLevel(float len, float dist) {
    return clamp(u_lodScale * len / max(dist, kMinLodDistance), 1.0, u_maxLevel);
}

// From the edge's two end points alone, taken in a canonical order so both patches sharing the
// edge evaluate the same expression.
float edgeLevel(vec3 a, vec3 b) {
    if (b.x < a.x || (b.x == a.x && b.z < a.z)) {
        vec3 t = a;
        a = b;
        b = t;
    }
    vec3 mid = (a + b) * 0.5;
    float len = length(vec2(b.x - a.x, b.z - a.z));
    return lodLevel(len, length(u_cameraPosition - mid));
}
