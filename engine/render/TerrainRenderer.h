// Draws a heightmap as GL_PATCHES over the patches of its tree the frame selects, and reports the counters.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/gl/GlObject.h"
#include "engine/gl/PipelineQueries.h"
#include "engine/math/Camera.h"
#include "engine/raster/Imagery.h"
#include "engine/render/FramePlan.h"
#include "engine/render/HeightResidency.h"
#include "engine/render/LodInputs.h"
#include "engine/render/ObjectPass.h"
#include "engine/render/Particles.h"
#include "engine/render/ProgramCache.h"
#include "engine/render/RenderKey.h"
#include "engine/render/TableTexture.h"
#include "engine/render/TerrainSettings.h"
#include "engine/terrain/HeightStream.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchSelection.h"
#include "engine/terrain/PatchTree.h"
#include "engine/terrain/Terrain.h"
#include "engine/terrain/TriangleBudget.h"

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
    /// The knob the frame was drawn at: the settings' own, or what the triangle budget left of it.
    float knob = 0.0f;
    terrain::Binding binding = terrain::Binding::Knob;
    /// Under a triangle budget: the triangles of the levels handed to the control shader, the
    /// frames the search predicted, and its CPU time (selection and levels of each, within cpuMs).
    std::optional<std::int64_t> predictedGiven;
    int budgetProbes = 0;
    double budgetMs = 0.0;
    /// Under TerrainSettings::timePhases, wall ms with the driver's work finished after each:
    /// selection (and the budget's search), uploads (bounds, patches, levels, tiles, uniforms and
    /// bindings), the terrain pass, the other passes (particles' step, objects, edges, the
    /// overlay) and the read-back of the counters and levels. 0 otherwise.
    struct Phases {
        double selectMs = 0.0, uploadMs = 0.0, terrainMs = 0.0, otherMs = 0.0, readbackMs = 0.0;
    } phases;
};

/// The terrain pass: draws a terrain::Terrain through the programs of its context's cache. It
/// keeps the GPU copies of the terrain's data (heights, corners, bounds) and the frame's buffers;
/// the terrain and the cache must outlive it and stay where they are.
class TerrainRenderer {
public:
    /// Uploads the heightmap (ImageTooLarge if it exceeds GL_MAX_TEXTURE_SIZE); the terrain's
    /// tables must be sized for this context's GL_MAX_TESS_GEN_LEVEL.
    /// heightBudget: the most bytes the map's own heights may take on the GPU (0: the whole map);
    /// past it they are resident by view (HeightResidency).
    static core::Result<TerrainRenderer> create(terrain::Terrain& terrain, const gl::ContextInfo& info, ProgramCache& programs,
                                                std::int64_t heightBudget = 0);

    /// Draws into the bound framebuffer (depth test on, clip control and depth function from the
    /// camera's depth mode) and waits for the counters; the wireframe overlay, when asked, is drawn
    /// after the counted pass.
    core::Result<FrameStats> draw(const math::Camera& camera, const TerrainSettings& settings);
    /// Levels written by the last frame drawn with kEffectLevelCapture, one entry per drawn patch.
    std::vector<terrain::QuadLevels> capturedLevels() const;
    /// The patches the last frame drew, in draw order.
    const std::vector<terrain::PatchNode>& drawnPatches() const { return mDrawn; }
    /// How the heights lie on the GPU (one texture, or tiles past the texture limit).
    const HeightTiles& heightTiles() const { return mTiles; }
    const PyramidTiles& pyramid() const { return mPyramidTiles; }
    /// Drapes `imagery` (on the map's extent, raster/Imagery.h) over the terrain for the frames
    /// whose key has kEffectImagery: RGBA8 with its full mip chain (imageryBytes()).
    void setImagery(const raster::Imagery& imagery);
    /// Uploads what streamed tiles changed (HeightStream::take() applied them to the terrain):
    /// their heights, pyramid levels and table entries.
    void applyArrivals(const std::vector<terrain::StreamArrival>& arrivals);
    /// Past the height budget, the resident tiles; else null.
    const HeightResidency* residency() const { return mResidency ? &*mResidency : nullptr; }
    /// The triangles' vertices of the last frame drawn with kEffectVertexCapture, three per
    /// triangle, patch after patch in draw order.
    std::vector<CapturedVertex> capturedVertices(std::int64_t triangles) const;

    const terrain::Terrain& terrain() const { return *mTerrain; }
    /// Null until a frame with the particles effect made them.
    const ParticleSystem* particles() const { return mParticles ? &*mParticles : nullptr; }
    int maxLevel() const { return mInfo.maxTessLevel; }

    /// What a frame of `settings` compiles, allocates and runs, into the caller's framebuffer
    /// (draw() follows it; no targets: the caller owns them).
    FramePlan plan(const TerrainSettings& settings) const;
    /// The same with the targets of a width x height frame.
    FramePlan plan(const TerrainSettings& settings, int width, int height) const;

    /// Sets every uniform a frame of `camera` and `settings` gives the program of `key` (draw()
    /// sets all of them through here), `lod` and `view` being render::lodParams() and lodView() of that
    /// frame: exactly those the program uses, each named under the same conditions as its
    /// declaration in the shaders (ProgramGLTest compares the two for every key).
    void setUniforms(const gl::Program& p, const RenderKey& key, const math::Camera& camera,
                     const TerrainSettings& settings, const terrain::LodParams& lod, const terrain::LodView& view) const;

private:
    /// A program drawn with the terrain's shading (particles, objects) from `file` by its planned
    /// defines (compiled once per context), its light, shading, fog and camera uniforms set.
    core::Result<const gl::Program*> shadedProgram(const PlannedProgram& planned, const char* file,
                                                   const TerrainSettings& settings, const terrain::LodView& view);
    /// The uniforms of the light, the shading model and fog, which the terrain and the particles share.
    void setLighting(const gl::Program& p, const RenderKey& key, const TerrainSettings& settings,
                     const terrain::LodView& view) const;
    /// The particles' simulation step: made (and warmed up) the first time, or again when their
    /// parameters changed; else advanced by settings.particleDt.
    core::Status simulateParticles(const TerrainSettings& settings, const ParticleFrame& frame);
    ParticleFrame particleFrame(const math::Camera& camera, const terrain::LodView& view) const;
    /// Builds what the frame's plan reads of the terrain (the driver's rings too, measured here)
    /// and uploads what changed.
    void prepareBounds(const FramePlan& plan, const terrain::LodParams& lod);
    void drawPatches(const gl::Program& program) const;
    /// The samples of the bound framebuffer's edge data (0: single-sampled, or none).
    int edgeDataSamples() const;
    /// The edges pass over the bound framebuffer's edge data (shaders/render/edges.glsl).
    core::Status drawEdges(const gl::Program& program, const EffectParams& params) const;
    /// Makes `drawn` the frame's patches, uploading them where they changed.
    void uploadPatches(std::vector<terrain::PatchNode> drawn);
    /// The frame's patches: the policy's selection at the settings' knob, or under a triangle
    /// budget the CPU twin's frame (with its levels) at the knob that fits it.
    terrain::Terrain::Frame choosePatches(const FramePlan& plan, const TerrainSettings& settings, terrain::LodParams lod,
                                          const terrain::LodView& view, FrameStats& stats);
    /// Makes the frame's patches the drawn ones: resident past the height budget, their levels
    /// handed to the control shader where given, uploaded where they changed.
    core::Status uploadFrame(terrain::Terrain::Frame frame, bool givenLevels, FrameStats& stats);

    terrain::Terrain* mTerrain = nullptr;
    gl::ContextInfo mInfo;
    ProgramCache* mPrograms = nullptr;
    // The terrain's data on the GPU.
    gl::Texture mHeight, mPyramid, mImagery;
    glm::ivec2 mImagerySize{0};
    HeightTiles mTiles;
    PyramidTiles mPyramidTiles;
    gl::Buffer mCorners;
    std::array<TableTexture, std::size(kTables)> mTables;  // in kTables' order
    int mBoundsVersion = 0;  // the terrain's bounds these buffers hold
    // The frame's patches (PatchNodes in the shaders) and their corners' indices.
    gl::Buffer mNodes, mIndices;
    gl::VertexArray mVao;
    gl::VertexArray mNoAttributes;  // for the passes whose vertices come from gl_VertexID (edges, particles)
    std::vector<terrain::PatchNode> mDrawn;
    int mDrawnVersion = -1;  // the bounds version mNodes went up with (their edge numbering)
    // Created by the first frame whose plan has them (planFrame()).
    gl::Buffer mLevelCapture, mVertexCapture, mGivenLevels;
    std::optional<float> mBudgetKnob;  // the last frame's knob under a triangle budget, where the next search starts
    terrain::LodPolicy mBudgetPolicy = terrain::LodPolicy::Distance;  // whose knob that is
    std::optional<ParticleSystem> mParticles;
    std::optional<HeightResidency> mResidency;
    std::optional<ObjectPass> mObjects;  // made by the first frame with objects, again for new meshes
    gl::PipelineQueries mQueries;
};

}  // namespace tessera::render
