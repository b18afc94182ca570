// Patch culling (EFFECT_CULLING): outside the view frustum by the patch's height bounds, or
// back-facing by its cone of normals. CPU twin: culled() in engine/terrain/LodPolicy.cpp.
#ifdef EFFECT_CULLING
uniform mat4 u_worldToClip;  // the LOD camera's world to [-1, 1] clip space, multiplied on the CPU

bool patchCulled(vec3 cornerLo, vec3 cornerHi, int pb) {
    vec3 lo = vec3(cornerLo.x, tableAt(u_patchBounds, pb), cornerLo.z);
    vec3 hi = vec3(cornerHi.x, tableAt(u_patchBounds, pb + 1), cornerHi.z);
    int outside[6] = int[6](0, 0, 0, 0, 0, 0);
    for (int i = 0; i < 8; ++i) {
        vec3 p = vec3((i & 1) != 0 ? hi.x : lo.x, (i & 2) != 0 ? hi.y : lo.y, (i & 4) != 0 ? hi.z : lo.z);
        vec4 c = u_worldToClip * (u_modelToWorld * vec4(p, 1.0));
        outside[0] += c.x < -c.w ? 1 : 0;
        outside[1] += c.x > c.w ? 1 : 0;
        outside[2] += c.y < -c.w ? 1 : 0;
        outside[3] += c.y > c.w ? 1 : 0;
        outside[4] += c.z < -c.w ? 1 : 0;
        outside[5] += c.z > c.w ? 1 : 0;
    }
    for (int i = 0; i < 6; ++i)
        if (outside[i] == 8) return true;
    // Back-facing: every normal in the cone faces away from every point of the bounding sphere.
    float sinAlpha = tableAt(u_patchBounds, pb + 5);
    if (sinAlpha > 1.0) return false;
    vec3 centre = (lo + hi) * 0.5;
    float radius = length(hi - lo) * 0.5;
    vec3 toCamera = u_cameraModel - centre;
    float d = length(toCamera);
    if (d <= radius) return false;
    float angle = asin(sinAlpha) + asin(radius / d);
    if (angle >= 1.5707963) return false;
    vec3 axis = vec3(tableAt(u_patchBounds, pb + 2), tableAt(u_patchBounds, pb + 3), tableAt(u_patchBounds, pb + 4));
    return dot(toCamera / d, axis) < -sin(angle);
}
#endif
