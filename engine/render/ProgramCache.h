// Terrain programs compiled on first use and cached by render key. Each stage is compiled once per
// distinct preamble (RenderKey::defines(stage)) and shared by every program that has it, so an
// effect that reaches only the fragment stage compiles only a fragment shader.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <unordered_map>

#include "engine/core/Result.h"
#include "engine/gl/Program.h"
#include "engine/render/RenderKey.h"

namespace tessera::render {

class ProgramCache {
public:
    /// The program for key, compiling it the first time; the pointer stays valid while the cache lives.
    core::Result<const gl::Program*> get(const RenderKey& key);
    std::size_t size() const { return mPrograms.size(); }
    /// Stages compiled so far (each distinct stage preamble once).
    std::size_t compiledStages() const { return mStages.size(); }

private:
    std::unordered_map<std::uint32_t, std::unique_ptr<gl::Program>> mPrograms;
    std::map<std::string, gl::Shader> mStages;  // by STAGE_* define and preamble
};

}  // namespace tessera::render
