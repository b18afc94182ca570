// Height fog for the terrain and what is drawn over it (particles); the includer declares
// u_cameraPosition, the eye in the shaders' world.
uniform float u_fogDensity;      // per metre, at height 0
uniform float u_fogFalloff;      // per metre of height
uniform vec3 u_fogColour;
uniform float u_fogOriginHeight;  // the true height of the shaders' world origin (camera-relative: the eye's)
// Exponential height fog, density d exp(-k y), integrated along the ray from the eye (Quilez,
// "better fog"): optical depth d L exp(-k y_eye) (1 - exp(-k dy)) / (k dy).
vec3 fogged(vec3 colour, vec3 world) {
    float yEye = u_cameraPosition.y + u_fogOriginHeight, dy = world.y - u_cameraPosition.y;
    float kdy = u_fogFalloff * dy;
    float shape = abs(kdy) < 1e-4 ? 1.0 : (1.0 - exp(-kdy)) / kdy;
    float depth = u_fogDensity * length(world - u_cameraPosition) * exp(-u_fogFalloff * yEye) * shape;
    return mix(colour, u_fogColour, 1.0 - exp(-depth));
}
