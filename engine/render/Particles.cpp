// GPU particles: allocation, dispatches and the draw call.
#include "engine/render/Particles.h"

#include <cmath>
#include <string>

namespace tessera::render {
namespace {

constexpr GLuint kLocalSize = 256;    // simulate.glsl's local_size_x
constexpr GLuint kStateBinding = 9;  // state.glsl's (the terrain pass binds 0 to 8)

core::Result<const gl::Program*> simulateProgram(ProgramCache& programs, bool tiled) {
    if (tiled) return programs.fixed({"particles simulate tiled", "particles/simulate.glsl", {"HEIGHT_TILES"}, {gl::Stage::Compute}, {}});
    return programs.fixed({"particles simulate", "particles/simulate.glsl", {}, {gl::Stage::Compute}, {}});
}

}  // namespace

core::Result<ParticleSystem> ParticleSystem::create(const ParticleParams& params, ProgramCache& programs,
                                                    const ParticleFrame& frame) {
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    if (GLint64(params.count) * kParticleBytes > maxBlock)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "[particles] count " + std::to_string(params.count) + " needs " +
                                   std::to_string(GLint64(params.count) * kParticleBytes) +
                                   " bytes of state, over this driver's GL_MAX_SHADER_STORAGE_BLOCK_SIZE " + std::to_string(maxBlock));
    ParticleSystem s;
    s.mParams = params;
    s.mState = gl::Buffer::create("particles state");
    glNamedBufferStorage(s.mState.id(), GLsizeiptr(params.count) * kParticleBytes, nullptr, 0);
    if (auto st = s.advance(programs, frame, 0, 0.0f); !st) return st.error();
    if (params.steps > 0)
        if (auto st = s.advance(programs, frame, params.steps, kParticleStep); !st) return st.error();
    return s;
}

void ParticleSystem::setVolume(const gl::Program& p, const ParticleFrame& frame) const {
    const double l = mParams.volume;
    const auto wrapped = [l](double v) { return std::fmod(std::fmod(v, l) + l, l); };  // into [0, l)
    const glm::dvec3 wrap(wrapped(frame.trueEye.x), wrapped(frame.trueEye.y), wrapped(frame.trueEye.z));
    p.set("u_volume", mParams.volume);
    p.set("u_cameraWrap", glm::vec3(wrap));
    p.set("u_drawEye", frame.drawEye);
}

core::Status ParticleSystem::advance(ProgramCache& programs, const ParticleFrame& frame, int steps, float dt) {
    auto program = simulateProgram(programs, frame.tiles.tiled());
    if (!program) return program.error();
    const gl::Program& p = *program.value();
    glUseProgram(p.id());
    setVolume(p, frame);
    p.set("u_count", std::uint32_t(mParams.count));
    p.set("u_seed", mParams.seed);
    p.set("u_steps", steps);
    p.set("u_rain", mParams.kind == ParticleKind::Rain ? 1 : 0);
    if (steps > 0) {
        // The initialising dispatch (steps 0) reads neither the terrain nor the time.
        setHeightUniforms(p, frame.tiles);
        p.set("u_mapSize", frame.mapSize);
        p.set("u_texelSize", frame.texelSize);
        p.set("u_worldToModel", frame.worldToModel);
        p.set("u_firstStep", mSteps);
        p.set("u_dt", dt);
        p.set("u_wind", mParams.wind);
        glBindTextureUnit(0, frame.heightTexture);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStateBinding, mState.id());
    glDispatchCompute((GLuint(mParams.count) + kLocalSize - 1) / kLocalSize, 1, 1);
    // The next dispatch and the draw's vertex stage read what this one wrote.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(0);
    mSteps += std::uint32_t(steps);
    return core::Ok{};
}

void ParticleSystem::draw(const gl::Program& p, const ParticleFrame& frame) const {
    setVolume(p, frame);
    p.set("u_rain", mParams.kind == ParticleKind::Rain ? 1 : 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStateBinding, mState.id());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(mParams.count) * 6);
}

std::vector<float> ParticleSystem::readState() const {
    std::vector<float> state(std::size_t(mParams.count) * kParticleBytes / sizeof(float));
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(mState.id(), 0, GLsizeiptr(state.size() * sizeof(float)), state.data());
    return state;
}

}  // namespace tessera::render
