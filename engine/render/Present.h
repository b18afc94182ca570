// Shows an offscreen frame in the bound framebuffer (a window, which the edges pass and
// supersampling cannot draw into directly): a full-screen pass, box-filtered when supersampled.
#pragma once

#include "engine/core/Result.h"
#include "engine/gl/GlObject.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/render/ProgramCache.h"

namespace tessera::render {

class PresentPass {
public:
    static PresentPass create();
    /// Draws `frame` (factor times the bound viewport's size in each direction) over the whole
    /// viewport; sets and restores its own state.
    core::Status draw(ProgramCache& programs, const gl::OffscreenTarget& frame, int factor) const;

private:
    gl::VertexArray mEmpty;  // core profile draws need one; the triangle comes from gl_VertexID
};

}  // namespace tessera::render
