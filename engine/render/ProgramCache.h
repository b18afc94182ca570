// Terrain programs compiled on first use and cached by render key.
#pragma once

#include <memory>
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

private:
    std::unordered_map<std::uint32_t, std::unique_ptr<gl::Program>> mPrograms;
};

}  // namespace tessera::render
