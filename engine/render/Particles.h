// GPU particles (snow, rain): state in a GPU buffer, advanced by a compute shader
// (shaders/particles/simulate.glsl) and drawn straight from it (shaders/particles/draw.glsl). The
// CPU allocates the buffer and dispatches; it never writes the state (the GPU seeds it) and reads
// it only for tests (readState()).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/gl/GlObject.h"
#include "engine/render/EffectParams.h"
#include "engine/render/FramePlan.h"
#include "engine/render/HeightTiles.h"
#include "engine/render/ProgramCache.h"

namespace tessera::render {

/// Seconds per simulation step of the warm-up (`[particles] steps`).
inline constexpr float kParticleStep = 1.0f / 60.0f;

/// What the simulation and the draw read of a frame besides the particles.
struct ParticleFrame {
    GLuint heightTexture = 0;
    HeightTiles tiles;
    glm::vec2 mapSize{0.0f}, texelSize{1.0f};
    glm::mat4 worldToModel{1.0f};  // the shaders' world to the map's model space
    glm::vec3 drawEye{0.0f};       // the eye in the shaders' world
    glm::dvec3 trueEye{0.0};       // the eye in the true world (the wrap volume is fixed there)
};

class ParticleSystem {
public:
    /// params.count particles, seeded on the GPU from params.seed, then params.steps warm-up
    /// steps of kParticleStep around `frame`'s camera in one dispatch.
    static core::Result<ParticleSystem> create(const ParticleParams& params, ProgramCache& programs,
                                               const ParticleFrame& frame);
    /// Advances `steps` steps of `dt` seconds in one dispatch (bit-identical to as many
    /// dispatches of one step).
    core::Status advance(ProgramCache& programs, const ParticleFrame& frame, int steps, float dt);
    /// Draws every particle with `p` (the particles draw program, bound, its other uniforms set),
    /// the bound vertex array having no attributes (the quads are pulled from the state).
    void draw(const gl::Program& p, const ParticleFrame& frame) const;

    const ParticleParams& params() const { return mParams; }
    std::uint32_t stepsRun() const { return mSteps; }
    /// The state, 8 floats a particle (tests: the CPU reads nothing of it otherwise).
    std::vector<float> readState() const;

private:
    /// The uniforms both programs read (state.glsl).
    void setVolume(const gl::Program& p, const ParticleFrame& frame) const;

    ParticleParams mParams;
    gl::Buffer mState;
    std::uint32_t mSteps = 0;
};

}  // namespace tessera::render
