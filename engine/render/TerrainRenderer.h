// Draws a heightmap as GL_PATCHES over the patches of its tree the frame selects, and reports the counters.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/gl/GlObject.h"
#include "engine/gl/PipelineQueries.h"
#include "engine/math/Camera.h"
#include "engine/render/FramePlan.h"
#include "engine/render/LodInputs.h"
#include "engine/render/ProgramCache.h"
#include "engine/render/RenderKey.h"
#include "engine/render/TerrainSettings.h"
#include "engine/terrain/ErrorBounds.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchSelection.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::render {

/// A tessellated vertex as the evaluation shader wrote it (the frame's shader world, see render::lodView()).
struct CapturedVertex {
    glm::vec3 world;
    glm::vec3 normal;
};
static_assert(sizeof(CapturedVertex) == kCapturedVertexBytes, "the planner sizes the vertex capture by it");

struct FrameStats {
    int patches = 0;
    gl::PipelineCounts counts;
    /// Triangles predicted from the levels the control shader wrote (level capture only).
    std::optional<std::int64_t> predictedFromLevels;
    /// Patches given outer level 0 (level capture only).
    std::optional<int> patchesCulled;
    /// CPU time of the frame's API work: uniforms, bindings and the draw calls, not the waiting.
    double cpuMs = 0.0;
};

class TerrainRenderer {
public:
    /// Uploads the heightmap (InvalidValue if it exceeds GL_MAX_TEXTURE_SIZE) and builds a tree of
    /// `levels` patch sizes from patchTexels up (1: the fixed grid; 0: as many as fit the map).
    static core::Result<TerrainRenderer> create(const terrain::Heightmap& map, const gl::ContextInfo& info,
                                                int patchTexels, int levels = 1);

    /// Draws into the bound framebuffer (depth test on, clip control and depth function from the
    /// camera's depth mode) and waits for the counters; the wireframe overlay, when asked, is drawn
    /// after the counted pass.
    core::Result<FrameStats> draw(const math::Camera& camera, const TerrainSettings& settings);
    /// Levels written by the last frame drawn with kEffectLevelCapture, one entry per drawn patch.
    std::vector<terrain::QuadLevels> capturedLevels() const;
    /// The patches the last frame drew, in draw order.
    const std::vector<terrain::PatchNode>& drawnPatches() const { return mDrawn; }
    /// The patches a frame of `camera` and `settings` draws (what draw() selects).
    std::vector<terrain::PatchNode> selectPatches(const math::Camera& camera, const TerrainSettings& settings);
    /// The triangles' vertices of the last frame drawn with kEffectVertexCapture, three per
    /// triangle, patch after patch in draw order.
    std::vector<CapturedVertex> capturedVertices(std::int64_t triangles) const;

    const terrain::PatchTree& tree() const { return mTree; }
    const terrain::Heightmap& heightmap() const { return *mMap; }
    int maxLevel() const { return mInfo.maxTessLevel; }
    std::size_t compiledPrograms() const { return mPrograms.size() + (mEdgesProgram ? 1 : 0); }
    std::size_t compiledStages() const { return mPrograms.compiledStages(); }

    /// What a frame of `settings` compiles, allocates and runs, into the caller's framebuffer
    /// (draw() follows it; no targets: the caller owns them).
    FramePlan plan(const TerrainSettings& settings) const;
    /// The same with the targets of a width x height frame.
    FramePlan plan(const TerrainSettings& settings, int width, int height) const;
    /// Error tables and patch bounds, built (timed, on all cores) the first time a frame needs
    /// them; the exact ring tables too when asked (the first error-bounded frame at equal spacing).
    const terrain::ErrorBounds& errorBounds(bool exactRings = false);
    /// The patch bounds alone (culling, the world-position check), unless the tables exist already.
    const terrain::ErrorBounds& patchBounds();
    /// Null until a frame or a caller asked for them.
    const terrain::ErrorBounds* builtErrorBounds() const { return mBounds ? &*mBounds : nullptr; }

    /// The compiled program of a key (compiled on first use), for tests that inspect it.
    core::Result<const gl::Program*> program(const RenderKey& key) { return mPrograms.get(key); }
    /// Sets every uniform a frame of `camera` and `settings` gives the program of `key` (draw()
    /// sets all of them through here), `lod` and `view` being render::lodParams() and lodView() of that
    /// frame: exactly those the program uses, each named under the same conditions as its
    /// declaration in the shaders (ProgramGLTest compares the two for every key).
    void setUniforms(const gl::Program& p, const RenderKey& key, const math::Camera& camera,
                     const TerrainSettings& settings, const terrain::LodParams& lod, const terrain::LodView& view) const;

private:
    void drawPatches(const gl::Program& program) const;
    /// The edges pass over the bound framebuffer's edge data (shaders/render/edges.glsl).
    core::Status drawEdges(const gl::Program& program, const EffectParams& params) const;
    std::vector<terrain::PatchNode> selectPatches(const terrain::LodParams& lod, const terrain::LodView& view);
    /// Makes `drawn` the frame's patches, uploading them where they changed.
    void uploadPatches(std::vector<terrain::PatchNode> drawn);

    const terrain::Heightmap* mMap = nullptr;
    gl::ContextInfo mInfo;
    terrain::PatchTree mTree;
    std::vector<terrain::PatchNode> mDrawn;
    bool mUploadedWithTables = false;  // mDrawn went up with the error tables' edge numbering
    gl::Texture mHeight;
    gl::Buffer mCorners;
    gl::Buffer mNodes, mIndices;  // the frame's patches (PatchNodes in the shaders) and their corners' indices
    gl::VertexArray mVao;
    // Created by the first frame whose plan has them (planFrame()).
    gl::Buffer mLevelCapture, mVertexCapture;
    std::optional<terrain::ErrorBounds> mBounds;  // patch bounds, and the error tables for error-bounded LOD
    gl::Buffer mEdgeErrors, mEdgeRanges, mInteriorErrors, mPatchBounds, mRingWindowErrors, mRingErrors,
        mQuarters;
    gl::PipelineQueries mQueries;
    ProgramCache mPrograms;
    std::unique_ptr<gl::Program> mEdgesProgram;  // built by the first frame that plans the edges pass
};

}  // namespace tessera::render
