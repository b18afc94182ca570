// Program cache.
#include "engine/render/ProgramCache.h"

#include <vector>

namespace tessera::render {

core::Result<const gl::Program*> ProgramCache::get(const RenderKey& key) {
    if (auto it = mPrograms.find(key.bits()); it != mPrograms.end()) return it->second.get();
    using gl::Stage;
    const std::string label = "terrain " + key.name();
    std::vector<const gl::Shader*> shaders;
    // The world position's check that a point lies on its own triangle takes a geometry stage.
    std::vector<Stage> stages{Stage::Vertex, Stage::TessControl, Stage::TessEvaluation, Stage::Fragment};
    if (key.effects & kEffectWorldPosition) stages.insert(stages.begin() + 3, Stage::Geometry);
    for (Stage stage : stages) {
        const std::vector<std::string> defines = key.defines(stage);
        std::string id = std::to_string(static_cast<int>(stage));
        for (const std::string& d : defines) id += "|" + d;
        auto it = mStages.find(id);
        if (it == mStages.end()) {
            auto shader = gl::Program::compileStage(label, "terrain/terrain.glsl", stage, defines);
            if (!shader) return shader.error();
            it = mStages.emplace(id, std::move(shader).value()).first;
        }
        shaders.push_back(&it->second);
    }
    std::vector<std::string> feedback;
    if (key.effects & kEffectVertexCapture) feedback = {"SurfaceData.world", "SurfaceData.normal"};
    auto program = gl::Program::link(label, shaders, feedback);
    if (!program) return program.error();
    auto stored = std::make_unique<gl::Program>(std::move(program).value());
    const gl::Program* p = stored.get();
    mPrograms.emplace(key.bits(), std::move(stored));
    return p;
}

core::Result<const gl::Program*> ProgramCache::fixed(const gl::ProgramDesc& desc) {
    if (auto it = mFixed.find(desc.label); it != mFixed.end()) return it->second.get();
    auto program = gl::Program::build(desc);
    if (!program) return program.error();
    return mFixed.emplace(desc.label, std::make_unique<gl::Program>(std::move(program).value())).first->second.get();
}

}  // namespace tessera::render
