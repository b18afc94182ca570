// What one frame of the terrain asks for: the program key, the policy's knob, where the terrain
// lies, the camera LOD is chosen for, and the shading and effect parameters.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/math/Camera.h"
#include "engine/render/EffectParams.h"
#include "engine/render/Meshes.h"
#include "engine/render/RenderKey.h"

namespace tessera::render {

struct ShadingParams {
    glm::dvec3 lightPosition{0.0, 1000.0, 0.0};  // world space
    float ambient = 0.25f;
    float specular = 0.2f;
    float shininess = 24.0f;
    // Gooch et al. 1998: k_cool = (0,0,b) + alpha kd, k_warm = (y,y,0) + beta kd.
    glm::vec3 goochCool{0.0f, 0.0f, 0.4f};
    glm::vec3 goochWarm{0.4f, 0.4f, 0.0f};
    float goochAlpha = 0.2f;
    float goochBeta = 0.6f;
};

struct TerrainSettings {
    RenderKey key;
    float knob = 256.0f;  // the policy's knob (terrain::LodParams::knob)
    /// At most this many triangles a frame (0: no limit): the knob is coarsened until the CPU
    /// twin's frame fits (terrain::fitTriangleBudget()), and its levels are handed to the control
    /// shader (kEffectGivenLevels), so the GPU generates exactly the triangles predicted.
    std::int64_t triangleBudget = 0;
    /// Time each phase of the frame with glFinish after it (FrameStats::phases): the benchmark's
    /// timed frames; it serialises what a driver could overlap.
    bool timePhases = false;
    int viewportHeight = 480;  // pixels, for the projected-size policies
    bool wireframeOverlay = false;
    /// Where the terrain lies in the world, in double: it may be millions of metres out.
    glm::dmat4 modelToWorld{1.0};
    /// Camera-relative transforms (true): model to eye-centred world is composed in double on the
    /// CPU and only then rounded to float. False is the naive float path (float world matrices
    /// multiplied on the GPU), kept so tests can show what it loses far from the origin.
    bool cameraRelative = true;
    /// Levels chosen (and patches culled) as if seen from this camera instead of the drawing one:
    /// the popping measure draws this frame's view with the previous frame's levels.
    std::optional<math::Camera> lodCamera;
    ShadingParams shading;
    EffectParams params;  // read by the effects the key names
    /// Particles: seconds they advance (one step) before this frame is drawn; 0 keeps them still.
    float particleDt = 0.0f;
    /// Scene objects, in the terrain's model space (scene::placeObjects()); none: no objects pass.
    std::vector<PlacedObject> objects;
    /// kEffectEdgeNudge only: the nudge in texels, and the deliberate one-bit break (a negative control).
    struct EdgeNudge {
        float texels = 1.0f;
        bool breakLowestBit = false;
    } edgeNudge;
};

}  // namespace tessera::render
