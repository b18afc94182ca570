// The programs of one GL context, compiled on first use: terrain programs by render key, and the
// fixed programs of other passes (the edges pass) by name. Each stage is compiled once per
// distinct preamble (RenderKey::defines(stage)) and shared by every program that has it, so an
// effect that reaches only the fragment stage compiles only a fragment shader. Make one per
// context and hand it to every renderer on that context.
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
    /// The terrain program for key, compiling it the first time; the pointer stays valid while the cache lives.
    core::Result<const gl::Program*> get(const RenderKey& key);
    /// A program without variants, by its desc's label (the same label must mean the same desc).
    core::Result<const gl::Program*> fixed(const gl::ProgramDesc& desc);
    /// Programs linked so far.
    std::size_t size() const { return mPrograms.size() + mFixed.size(); }
    /// Terrain stages compiled so far (each distinct stage preamble once).
    std::size_t compiledStages() const { return mStages.size(); }

private:
    std::unordered_map<std::uint32_t, std::unique_ptr<gl::Program>> mPrograms;
    std::map<std::string, std::unique_ptr<gl::Program>> mFixed;
    std::map<std::string, gl::Shader> mStages;  // by STAGE_* define and preamble
};

}  // namespace tessera::render
