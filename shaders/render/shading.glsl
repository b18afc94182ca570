// Shading models: Phong (per fragment), Gouraud (per tessellated vertex), Gooch (cool to warm,
// Gooch et al. 1998).
uniform vec3 u_lightPosition;  // world space
uniform vec2 u_heightRange;    // lowest and highest metres of the map, for the albedo ramp

#if defined(SHADING_PHONG) || defined(SHADING_GOURAUD)
uniform float u_ambient;
uniform float u_specular;
uniform float u_shininess;
#endif
#ifdef SHADING_GOOCH
uniform vec3 u_goochCool;  // k_blue  (Gooch et al. 1998: b = 0.4)
uniform vec3 u_goochWarm;  // k_yellow (y = 0.4)
uniform float u_goochAlpha;  // share of the albedo in the cool colour (0.2)
uniform float u_goochBeta;   // share of the albedo in the warm colour (0.6)
#endif

// The surface colour at height h with unit world normal n: a ramp over the map's height range, or
// (EFFECT_MATERIALS) grass, rock and snow by height and slope.
vec3 albedo(float h, vec3 n) {
    float t = clamp((h - u_heightRange.x) / max(u_heightRange.y - u_heightRange.x, 1e-6), 0.0, 1.0);
#ifdef EFFECT_MATERIALS
    // 1 - cos(slope): 0.13 at 30 degrees, 0.29 at 45. Rock from about 35 degrees; snow in the top
    // third of the range where the slope is gentle enough to hold it.
    float steep = 1.0 - clamp(n.y, 0.0, 1.0);
    vec3 grass = vec3(0.27, 0.43, 0.17), rock = vec3(0.46, 0.42, 0.38), snow = vec3(0.93, 0.94, 0.97);
    float rockiness = smoothstep(0.18, 0.29, steep);
    float snowiness = smoothstep(0.62, 0.72, t) * (1.0 - smoothstep(0.22, 0.32, steep));
    return mix(mix(grass, rock, rockiness), snow, snowiness);
#else
    vec3 low = vec3(0.30, 0.46, 0.22), mid = vec3(0.50, 0.44, 0.36), high = vec3(0.92, 0.92, 0.95);
    return t < 0.6 ? mix(low, mid, t / 0.6) : mix(mid, high, (t - 0.6) / 0.4);
#endif
}

// The shading model at a world point with unit normal n and albedo a.
vec3 shadeAlbedo(vec3 world, vec3 n, vec3 a) {
    vec3 l = normalize(u_lightPosition - world);
#ifdef SHADING_GOOCH
    float t = (1.0 + dot(n, l)) * 0.5;
    return mix(u_goochCool + u_goochAlpha * a, u_goochWarm + u_goochBeta * a, t);
#else
    vec3 v = normalize(u_cameraPosition - world);
    vec3 r = reflect(-l, n);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(r, v), 0.0), u_shininess) : 0.0;
    return u_ambient * a + diffuse * a + u_specular * specular;
#endif
}

vec3 shade(vec3 world, vec3 n, float h) { return shadeAlbedo(world, n, albedo(h, n)); }
