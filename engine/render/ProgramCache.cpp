// Program cache.
#include "engine/render/ProgramCache.h"

namespace tessera::render {

core::Result<const gl::Program*> ProgramCache::get(const RenderKey& key) {
    if (auto it = mPrograms.find(key.bits()); it != mPrograms.end()) return it->second.get();
    using gl::Stage;
    std::vector<std::string> feedback;
    if (key.effects & kEffectVertexCapture) feedback = {"SurfaceData.world", "SurfaceData.normal"};
    auto program = gl::Program::build({"terrain " + key.name(), "terrain/terrain.glsl", key.defines(),
                                       {Stage::Vertex, Stage::TessControl, Stage::TessEvaluation, Stage::Fragment},
                                       feedback});
    if (!program) return program.error();
    auto stored = std::make_unique<gl::Program>(std::move(program).value());
    const gl::Program* p = stored.get();
    mPrograms.emplace(key.bits(), std::move(stored));
    return p;
}

}  // namespace tessera::render
