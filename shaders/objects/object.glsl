// Scene objects (built-in meshes placed through the scene graph), lit by the scene's shading
// model as the terrain is, fogged with its fog, and writing the edge data the edges pass reads.
// The lecture's uniform pipeline: modelToWorld (composed in double on the CPU, camera-relative,
// rounded to float last), worldToCamera and cameraToScreen, each set by name.
uniform vec3 u_cameraPosition;  // the eye in the shaders' world (shading and fog)
uniform vec3 u_colour;          // the object's albedo
#include "render/shading.glsl"
#ifdef EFFECT_FOG
#include "render/fog.glsl"
#endif

#ifdef STAGE_VERTEX
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_modelToWorld;
uniform mat3 u_normalMatrix;  // inverse transpose of modelToWorld's upper 3x3
uniform mat4 u_worldToCamera;
uniform mat4 u_cameraToScreen;
out vec3 v_world;
out vec3 v_normal;
#ifdef SHADING_GOURAUD
out vec3 v_colour;
#endif

void main() {
    vec4 world = u_modelToWorld * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = normalize(u_normalMatrix * a_normal);
#ifdef SHADING_GOURAUD
    v_colour = shadeAlbedo(v_world, v_normal, u_colour);
#endif
    gl_Position = u_cameraToScreen * (u_worldToCamera * world);
}
#endif

#ifdef STAGE_FRAGMENT
in vec3 v_world;
in vec3 v_normal;
#ifdef SHADING_GOURAUD
in vec3 v_colour;
#endif
layout(location = 0) out vec4 o_colour;
#ifdef EFFECT_EDGES
layout(location = 2) out vec4 o_edgeData;  // unit world normal, view depth (the terrain's layout)
#endif

void main() {
    vec3 n = normalize(v_normal);
#ifdef SHADING_GOURAUD
    vec3 colour = v_colour;
#else
    vec3 colour = shadeAlbedo(v_world, n, u_colour);
#endif
#ifdef EFFECT_FOG
    colour = fogged(colour, v_world);
#endif
    o_colour = vec4(colour, 1.0);
#ifdef EFFECT_EDGES
    o_edgeData = vec4(n, 1.0 / gl_FragCoord.w);
#endif
}
#endif
