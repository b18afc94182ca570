// Terrain upload and drawing.
#include "engine/render/TerrainRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>

#include <glm/matrix.hpp>

#include "engine/core/Check.h"
#include "engine/math/Perspective.h"
#include "engine/render/ImageryTexture.h"
#include "engine/render/RingCapture.h"
#include "engine/terrain/HeightPyramid.h"
#include "engine/terrain/KnobSearch.h"
#include "engine/terrain/PrimitiveCount.h"

namespace tessera::render {

core::Result<TerrainRenderer> TerrainRenderer::create(terrain::Terrain& terrain, const gl::ContextInfo& info,
                                                      ProgramCache& programs, std::int64_t heightBudget) {
    const terrain::Heightmap& map = terrain.heightmap();
    auto tiles = planHeightTiles(map.width(), map.height(), info.maxTextureSize, info.maxArrayTextureLayers);
    if (!tiles) return core::makeError(tiles.error().code, "heightmap '" + map.name() + "': " + tiles.error().message);
    if (terrain.maxSegments() != info.maxTessLevel)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "terrain tables for " + std::to_string(terrain.maxSegments()) +
                                   " segments, but this context's GL_MAX_TESS_GEN_LEVEL is " + std::to_string(info.maxTessLevel));
    TerrainRenderer r;
    r.mTerrain = &terrain;
    r.mInfo = info;
    r.mPrograms = &programs;

    const std::vector<int> levels = terrain::pyramidLevels(terrain.tree(), info.maxTessLevel);
    if (heightBudget > 0 && heightBudget < std::int64_t(map.width()) * map.height() * 4) {
        auto resident = HeightResidency::create(map, terrain.tree(), levels, heightBudget, info.maxTextureSize, info.maxArrayTextureLayers);
        if (!resident) return core::makeError(resident.error().code, "heightmap '" + map.name() + "': " + resident.error().message);
        r.mResidency = std::move(resident).value();
        r.mTiles = r.mResidency->tiles();
    } else {
        r.mTiles = tiles.value();
        r.mHeight = uploadHeights(map, r.mTiles, std::string(frameBufferName(FrameBuffer::Heightmap)) + " " + map.name());
    }
    auto pyramid = planPyramid(map.width(), map.height(), levels, info.maxTextureSize, info.maxArrayTextureLayers);
    if (!pyramid) return core::makeError(pyramid.error().code, "heightmap '" + map.name() + "': " + pyramid.error().message);
    r.mPyramidTiles = pyramid.value();
    if (r.mPyramidTiles.present())
        r.mPyramid = uploadPyramid(map, r.mPyramidTiles, std::string(frameBufferName(FrameBuffer::HeightPyramid)) + " " + map.name());
    map.releasePages();  // out of core, frames read only the resident tiles' pages from here on

    std::vector<glm::vec2> corners;
    for (const terrain::PatchGrid& grid : terrain.tree().levels) corners.insert(corners.end(), grid.corners.begin(), grid.corners.end());
    r.mCorners = gl::Buffer::create(frameBufferName(FrameBuffer::PatchCorners));
    glNamedBufferStorage(r.mCorners.id(), static_cast<GLsizeiptr>(corners.size() * sizeof(glm::vec2)), corners.data(), 0);
    // Sized as every plan sizes them (planFrame()): they exist in every frame.
    const FramePlan plan = r.plan({});
    r.mNodes = gl::Buffer::create(frameBufferName(FrameBuffer::DrawnPatches));
    glNamedBufferStorage(r.mNodes.id(), plan.bytes(FrameBuffer::DrawnPatches), nullptr, GL_DYNAMIC_STORAGE_BIT);
    r.mIndices = gl::Buffer::create(frameBufferName(FrameBuffer::DrawnPatchCorners));
    glNamedBufferStorage(r.mIndices.id(), plan.bytes(FrameBuffer::DrawnPatchCorners), nullptr, GL_DYNAMIC_STORAGE_BIT);
    r.mVao = gl::VertexArray::create("patch tree");
    glVertexArrayVertexBuffer(r.mVao.id(), 0, r.mCorners.id(), 0, sizeof(glm::vec2));
    glEnableVertexArrayAttrib(r.mVao.id(), 0);
    glVertexArrayAttribFormat(r.mVao.id(), 0, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(r.mVao.id(), 0, 0);
    glVertexArrayElementBuffer(r.mVao.id(), r.mIndices.id());
    r.mNoAttributes = gl::VertexArray::create("no attributes");
    r.mQueries = gl::PipelineQueries::create(info.pipelineStatistics);
    return r;
}

namespace {

// Error-bounded LOD under equal spacing joins levels by the driver's measured rings.
bool readsExactRings(const terrain::LodParams& lod) {
    return lod.policy == terrain::LodPolicy::ErrorBounded && lod.spacing == terrain::Spacing::Equal;
}

// While it lives, the bound framebuffer draws into colour attachment 0 alone, or with the edge
// data at 2 (the default framebuffer is left as it is): a pass that writes no world position or
// edge data leaves theirs.
class ColourOnly {
public:
    explicit ColourOnly(bool edgeData = false) {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &mFbo);
        if (mFbo == 0) return;
        for (int i = 0; i < 3; ++i) glGetIntegerv(GL_DRAW_BUFFER0 + i, &mBuffers[i]);
        const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_COLOR_ATTACHMENT2};
        glNamedFramebufferDrawBuffers(GLuint(mFbo), edgeData ? 3 : 1, buffers);
    }
    ~ColourOnly() {
        if (mFbo == 0) return;
        const GLenum restored[] = {GLenum(mBuffers[0]), GLenum(mBuffers[1]), GLenum(mBuffers[2])};
        glNamedFramebufferDrawBuffers(GLuint(mFbo), 3, restored);
    }
    ColourOnly(const ColourOnly&) = delete;
    ColourOnly& operator=(const ColourOnly&) = delete;

private:
    GLint mFbo = 0;
    GLint mBuffers[3] = {GL_NONE, GL_NONE, GL_NONE};
};

}  // namespace

FramePlan TerrainRenderer::plan(const TerrainSettings& settings) const { return plan(settings, 0, 0); }

FramePlan TerrainRenderer::plan(const TerrainSettings& settings, int width, int height) const {
    FrameRequest request = withHeightTiles(frameRequest(settings, *mTerrain, mInfo.maxTessLevel, width, height), mTiles, mPyramidTiles);
    request.imagery = mImagerySize;
    return planFrame(request);
}

void TerrainRenderer::setImagery(const raster::Imagery& imagery) {
    mImagery = uploadImagery(imagery, "imagery");
    mImagerySize = {imagery.width, imagery.height};
}

void TerrainRenderer::prepareBounds(const FramePlan& plan, const terrain::LodParams& lod) {
    // What the GPU reads (the plan's tables) or, under given levels, the CPU twin.
    const bool given = plan.has(FrameBuffer::GivenLevels);
    const bool tables = plan.has(FrameBuffer::EdgeErrors) || (given && lod.policy == terrain::LodPolicy::ErrorBounded);
    if (tables) {
        const terrain::ErrorBounds* b = mTerrain->bounds();
        if (!readsExactRings(lod)) {
            mTerrain->errorTables();
        } else if (!b || !b->exactRings()) {
            // This driver's own transition rings, for the strips up to exactRingInner() deep. Only
            // equal spacing reads them, so they are measured the first time such a frame asks.
            const auto rings = captureRingPatterns(mInfo, exactRingInner(mTerrain->tree()),
                                                   terrain::subTexelJoins(mTerrain->tree(), mInfo.maxTessLevel));
            TESSERA_CHECK(rings, "ring capture: %s", rings ? "" : rings.error().message.c_str());
            mTerrain->addRings(rings.value());
        }
    } else if (plan.has(FrameBuffer::PatchBounds) || (given && lod.cull)) {
        mTerrain->patchBounds();
    }
    const terrain::ErrorBounds* b = mTerrain->bounds();
    if (!b) return;
    if (mBoundsVersion != mTerrain->boundsVersion()) {
        mBoundsVersion = mTerrain->boundsVersion();
        mTables = {};  // stale: each goes up again when a plan has it
    }
    const bool errorTables = plan.has(FrameBuffer::EdgeErrors) && b->hasTables();
    // An empty buffer cannot be bound; one unused float stands in until the rings are measured.
    constexpr float kUnused = 0.0f;
    for (const TableParts& t : kTableParts) {
        TableTexture& table = mTables[tableIndex(t.id)];
        if (table.texture || !(t.id == FrameBuffer::PatchBounds ? plan.has(FrameBuffer::PatchBounds) : errorTables)) continue;
        if (t.id == FrameBuffer::RingErrors && !b->exactRings())
            table = makeTable(t.id, {std::span<const float>(&kUnused, 1)});
        else if (t.parts[1])
            table = makeTable(t.id, {(*b).*(t.parts[0]), (*b).*(t.parts[1])});
        else
            table = makeTable(t.id, {(*b).*(t.parts[0])});
    }
}

void TerrainRenderer::applyArrivals(const std::vector<terrain::StreamArrival>& arrivals) {
    const terrain::Heightmap& map = mTerrain->heightmap();
    const terrain::ErrorBounds* bounds = mTerrain->bounds();
    // Tables built again since they went up (a rebuild, or the stream's own remeasure) go up whole
    // with the next frame; else only the spans the tiles changed.
    const bool current = bounds && mBoundsVersion == mTerrain->boundsVersion();
    for (const terrain::StreamArrival& a : arrivals) {
        for (const terrain::StreamTile& t : a.tiles) {
            if (t.heights.empty()) continue;
            if (mResidency)
                mResidency->invalidate(t.rect);
            else
                updateHeights(map, mTiles, mHeight, t.rect);
            if (mPyramidTiles.present()) updatePyramid(map, mPyramidTiles, mPyramid, t.rect);
        }
        for (std::size_t i = 0; current && i < a.spans.size(); ++i) {
            std::size_t first = 0;
            const TableParts* t = tableOf(a.spans[i], *bounds, first);
            const TableTexture* table = t ? &mTables[tableIndex(t->id)] : nullptr;
            if (!table || !table->texture) continue;
            glNamedBufferSubData(table->buffer.id(), GLintptr(first * sizeof(float)), GLsizeiptr(a.values[i].size() * sizeof(float)),
                                 a.values[i].data());
        }
    }
    mDrawnVersion = -1;  // levels the CPU gave may have changed with the tables
}

namespace {

// Under TerrainSettings::timePhases, the wall time between laps, each taken after glFinish, so
// that the driver's deferred work lands in the phase that asked for it; else nothing at all.
class PhaseClock {
public:
    explicit PhaseClock(bool on) : mOn(on), mLast(std::chrono::steady_clock::now()) {}
    void lap(double& into) {
        if (!mOn) return;
        glFinish();
        const auto now = std::chrono::steady_clock::now();
        into += std::chrono::duration<double, std::milli>(now - mLast).count();
        mLast = now;
    }

private:
    bool mOn;
    std::chrono::steady_clock::time_point mLast;
};

}  // namespace

core::Result<FrameStats> TerrainRenderer::draw(const math::Camera& camera, const TerrainSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    PhaseClock clock(settings.timePhases);
    double setupMs = 0.0;  // the bounds, the buffers, the programs and their uniforms: uploads
    const FramePlan plan = this->plan(settings);
    if (auto fits = tablesFit(plan, mInfo); !fits) return fits.error();
    const terrain::LodParams lod = lodParams(camera, settings, mInfo.maxTessLevel);
    const terrain::LodView view = lodView(camera, settings);
    // The planned buffers, created the first time a frame plans them.
    prepareBounds(plan, lod);
    if (plan.has(FrameBuffer::LevelCapture) && !mLevelCapture) {
        mLevelCapture = gl::Buffer::create(frameBufferName(FrameBuffer::LevelCapture));
        glNamedBufferStorage(mLevelCapture.id(), plan.bytes(FrameBuffer::LevelCapture), nullptr, GL_DYNAMIC_STORAGE_BIT);
    }
    if (plan.has(FrameBuffer::GivenLevels) && !mGivenLevels) {
        mGivenLevels = gl::Buffer::create(frameBufferName(FrameBuffer::GivenLevels));
        glNamedBufferStorage(mGivenLevels.id(), plan.bytes(FrameBuffer::GivenLevels), nullptr, GL_DYNAMIC_STORAGE_BIT);
    }
    if (plan.has(FrameBuffer::VertexCapture) && !mVertexCapture) {
        mVertexCapture = gl::Buffer::create(frameBufferName(FrameBuffer::VertexCapture));
        glNamedBufferStorage(mVertexCapture.id(), plan.bytes(FrameBuffer::VertexCapture), nullptr, 0);
    }
    std::vector<const gl::Program*> programs;
    for (const PlannedProgram& planned : plan.programs) {
        if (planned.family == kEdgesProgram) {
            // The edge data's samples are the caller's target's (draw() plans no targets): read from
            // the framebuffer drawn into, as a plan with that target names them.
            const std::vector<std::string> defines =
                edgeDataSamples() > 0 ? std::vector<std::string>{"EDGE_DATA_MULTISAMPLE"} : std::vector<std::string>{};
            auto edges = mPrograms->fixed({std::string(kEdgesProgram) + (defines.empty() ? "" : " " + defines[0]), "render/edges.glsl",
                                           defines, {gl::Stage::Vertex, gl::Stage::Fragment}, {}});
            if (!edges) return edges.error();
            programs.push_back(edges.value());
            continue;
        }
        if (planned.family == kObjectsProgram || planned.family == kParticlesProgram) {
            const bool objects = planned.family == kObjectsProgram;
            auto shaded = shadedProgram(planned, objects ? "objects/object.glsl" : "particles/draw.glsl", settings, view);
            if (!shaded) return shaded.error();
            programs.push_back(shaded.value());
            if (!objects) shaded.value()->set("u_focalPx", float(math::focalPixels(settings.viewportHeight, camera.desc().fovYDegrees)));
            continue;
        }
        if (planned.family == kParticlesSimulateProgram) continue;  // the simulation step's own
        auto program = mPrograms->get(planned.key);
        if (!program) return program.error();
        programs.push_back(program.value());
        setUniforms(*program.value(), planned.key, camera, settings, lod, view);
    }
    if (plan.has(FrameBuffer::Imagery) && !mImagery.id())
        return core::makeError(core::ErrorCode::InvalidValue, "the frame asks for imagery, and none was draped (setImagery)");
    if (mResidency && plan.has(FrameBuffer::ParticleState))
        return core::makeError(core::ErrorCode::InvalidValue,
                               "particles read the map's heights anywhere, so they need all of them on the GPU: drop the height budget");
    const ParticleFrame particleInputs = plan.simulation.empty() ? ParticleFrame{} : particleFrame(camera, view);
    clock.lap(setupMs);
    double otherMs = 0.0;
    if (!plan.simulation.empty())
        if (auto st = simulateParticles(settings, particleInputs); !st) return st.error();
    clock.lap(otherMs);
    // After the bounds, whose edge numbering it passes on.
    FrameStats stats;
    terrain::Terrain::Frame frame = choosePatches(plan, settings, lod, view, stats);
    clock.lap(stats.phases.selectMs);
    if (auto st = uploadFrame(std::move(frame), plan.has(FrameBuffer::GivenLevels), stats); !st) return st.error();
    if (plan.has(FrameBuffer::PatchBounds))
        for (GLuint i = 0; i < mTables.size(); ++i) glBindTextureUnit(kFirstTableUnit + i, mTables[i].texture.id());
    if (plan.has(FrameBuffer::LevelCapture)) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mLevelCapture.id());
    const bool vertices = plan.has(FrameBuffer::VertexCapture);
    if (vertices) glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, mVertexCapture.id());
    clock.lap(stats.phases.uploadMs);
    stats.phases.uploadMs += setupMs;
    stats.phases.otherMs = otherMs;

    const bool reversed = camera.desc().depth == math::DepthMode::ReversedZ;
    glEnable(GL_DEPTH_TEST);
    glClipControl(GL_LOWER_LEFT, reversed ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    glDepthFunc(reversed ? GL_GREATER : GL_LESS);
    glBindTextureUnit(0, mResidency ? mResidency->texture() : mHeight.id());
    if (mPyramidTiles.present()) glBindTextureUnit(kPyramidUnit, mPyramid.id());
    if (plan.has(FrameBuffer::Imagery)) glBindTextureUnit(kImageryUnit, mImagery.id());
    glBindVertexArray(mVao.id());
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    for (std::size_t i = 0; i < plan.passes.size(); ++i) {
        const gl::Program& p = *programs[i];
        glUseProgram(p.id());
        if (plan.passes[i].id == FramePass::Terrain) {
            mQueries.begin();
            if (vertices) glBeginTransformFeedback(GL_TRIANGLES);
            drawPatches(p);
            if (vertices) glEndTransformFeedback();
            mQueries.end();
            clock.lap(stats.phases.terrainMs);
            continue;
        } else if (plan.passes[i].id == FramePass::Objects) {
            if (!mObjects || !mObjects->holds(settings.objects)) mObjects = ObjectPass::create(meshesOf(settings.objects));
            const ColourOnly colourOnly(settings.key.effects & kEffectEdges);
            mObjects->draw(p, settings.objects, modelToShaderWorld(camera, settings));
            glBindVertexArray(mVao.id());
        } else if (plan.passes[i].id == FramePass::Edges) {
            glBindVertexArray(mNoAttributes.id());
            if (auto s = drawEdges(p, settings.params); !s) return s.error();
            glBindVertexArray(mVao.id());
        } else if (plan.passes[i].id == FramePass::Particles) {
            // Blended over the frame, tested against its depth without writing it, into the colour alone.
            const ColourOnly colourOnly;
            glDepthMask(GL_FALSE);
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glBindVertexArray(mNoAttributes.id());
            mParticles->draw(p, particleInputs);
            glBindVertexArray(mVao.id());
            glDisable(GL_BLEND);
            glDepthMask(GL_TRUE);
        } else {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glEnable(GL_POLYGON_OFFSET_LINE);
            // Pulled towards the camera: smaller depth, or larger with reversed-Z.
            glPolygonOffset(reversed ? 1.0f : -1.0f, reversed ? 1.0f : -1.0f);
            glDepthFunc(reversed ? GL_GEQUAL : GL_LEQUAL);
            drawPatches(p);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glDisable(GL_POLYGON_OFFSET_LINE);
            glDepthFunc(reversed ? GL_GREATER : GL_LESS);
        }
        clock.lap(stats.phases.otherMs);
    }
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glDepthFunc(GL_LESS);
    glBindVertexArray(0);
    glUseProgram(0);

    stats.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats.patches = static_cast<int>(mDrawn.size());
    stats.counts = mQueries.read();
    if (plan.has(FrameBuffer::LevelCapture)) {
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        const auto levels = capturedLevels();
        stats.predictedFromLevels = terrain::predictTriangles(levels, settings.key.spacing, maxLevel());
        stats.patchesCulled = static_cast<int>(
            std::count_if(levels.begin(), levels.end(), [](const terrain::QuadLevels& l) { return !(l.outer[0] > 0.0f); }));
    }
    clock.lap(stats.phases.readbackMs);
    return stats;
}

void TerrainRenderer::setUniforms(const gl::Program& p, const RenderKey& key, const math::Camera& camera,
                                  const TerrainSettings& settings, const terrain::LodParams& lod,
                                  const terrain::LodView& view) const {
    using terrain::LodPolicy;
    // Given levels: no policy or culling reaches the control stage (RenderKey::defines()).
    const bool given = key.effects & kEffectGivenLevels;
    const bool errorBounded = key.policy == LodPolicy::ErrorBounded && !given;
    const bool culling = (key.effects & kEffectCulling) && !given, nudge = key.effects & kEffectEdgeNudge;
    const terrain::Heightmap& map = mTerrain->heightmap();
    const terrain::ErrorBounds* bounds = mTerrain->bounds();
    setHeightUniforms(p, mTiles);
    if (mPyramidTiles.present()) setPyramidUniforms(p, mPyramidTiles);
    p.set("u_mapSize", glm::vec2(map.width(), map.height()));
    p.set("u_texelSize", map.spacing());
    p.set("u_modelToWorld", view.modelToWorld);
    p.set("u_worldToCamera", view.worldToCamera);
    p.set("u_cameraToScreen", camera.cameraToScreen());
    if (!given) p.set("u_lodKnob", lod.knob);
    p.set("u_firstPatch", 0);  // drawPatches() moves it on per split draw
    // Error-bounded levels are table entries, not clamped products.
    if (!given || (key.effects & kEffectLodColour)) p.set("u_maxLevel", lod.maxLevel);
    const bool projected = key.policy == LodPolicy::Distance || key.policy == LodPolicy::EdgePixels;
    if (projected && !given) p.set("u_lodEye", view.cameraWorld);
    if ((key.policy == LodPolicy::EdgePixels && !given) || errorBounded) p.set("u_focalPx", lod.focalPx);
    if (errorBounded || culling) p.set("u_cameraModel", view.cameraModel);
    if (culling) p.set("u_worldToClip", view.worldToClip);
    if (errorBounded || culling || (key.effects & kEffectWorldPosition)) setTableSamplers(p, errorBounded);
    if (errorBounded) {
        const terrain::LevelRange range = terrain::levelRange(key.spacing, mInfo.maxTessLevel);
        p.set("u_cornerSecant", lod.cornerSecant);
        p.set("u_forwardModel", view.forwardModel);
        p.set("u_modelToClip", view.modelToClip);
        const bool exact = bounds && bounds->exactRings() && key.spacing == terrain::Spacing::Equal;
        p.set("u_ringLevels", exact ? bounds->ringLevels : 0);
        std::vector<int> ringBase(terrain::kMaxPatchLevels, 0), ringInner(terrain::kMaxPatchLevels, 0);
        if (exact) {
            TESSERA_CHECK(bounds->ringError.size() + bounds->subTexel.size() <= std::size_t(std::numeric_limits<int>::max()),
                          "ring table of %zu floats", bounds->ringError.size() + bounds->subTexel.size());
            for (std::size_t k = 0; k < bounds->ringBase.size(); ++k) {
                ringBase[k] = static_cast<int>(bounds->ringBase[k]);
                ringInner[k] = bounds->ringInner[k];
            }
        }
        p.set("u_ringBase", ringBase);
        p.set("u_ringInner", ringInner);
        std::vector<int> subTexelPairs(terrain::kMaxPatchLevels, 0);
        if (exact) std::copy(bounds->subTexelPairs.begin(), bounds->subTexelPairs.end(), subTexelPairs.begin());
        p.set("u_subTexel", exact ? static_cast<int>(bounds->ringError.size()) : 0);
        p.set("u_subTexelLevels", exact ? bounds->subTexelLevels : 0);
        p.set("u_subTexelPairs", subTexelPairs);
        p.set("u_ringBand", terrain::kRingBand);
        p.set("u_quarterRanges", bounds ? static_cast<int>(bounds->quarterError.size()) : 0);
        p.set("u_edgeShifts", bounds ? static_cast<int>(bounds->edgeMinMax.size()) : 0);
        p.set("u_maxSegments", mInfo.maxTessLevel);
        p.set("u_patchTexels", mTerrain->tree().basePatchTexels());
        p.set("u_levelFirst", range.first);
        p.set("u_levelLast", range.last);
        p.set("u_levelStep", range.step);
    }
    if (nudge) {
        p.set("u_nudgeTexels", settings.edgeNudge.texels);
        p.set("u_nudgeBreak", settings.edgeNudge.breakLowestBit ? 1 : 0);
    }
    if (key.effects & kEffectWireframe) return;  // flat line colour: no lighting
    p.set("u_normalMatrix", math::normalMatrix(view.modelToWorld));
    // The imagery is the albedo in place of the height ramp.
    if (key.effects & kEffectImagery) p.set("u_imagery", static_cast<int>(kImageryUnit));
    else p.set("u_heightRange", glm::vec2(map.minHeight(), map.maxHeight()));
    setLighting(p, key, settings, view);
    const EffectParams& e = settings.params;
    if (key.effects & kEffectContours) {
        p.set("u_contourInterval", e.contourInterval);
        p.set("u_contourWidthPx", e.contourWidthPx);
        p.set("u_contourPrefilter", e.contourPrefilter ? 1 : 0);
    }
}

core::Result<const gl::Program*> TerrainRenderer::shadedProgram(const PlannedProgram& planned, const char* file,
                                                               const TerrainSettings& settings, const terrain::LodView& view) {
    std::string label = planned.family;
    for (const std::string& d : planned.defines[0]) label += " " + d;
    auto p = mPrograms->fixed({label, file, planned.defines[0], {gl::Stage::Vertex, gl::Stage::Fragment}, {}});
    if (!p) return p.error();
    setLighting(*p.value(), planned.key, settings, view);
    p.value()->set("u_worldToCamera", view.worldToCamera);
    p.value()->set("u_cameraToScreen", view.cameraToScreen);
    return p;
}

void TerrainRenderer::setLighting(const gl::Program& p, const RenderKey& key, const TerrainSettings& settings,
                                  const terrain::LodView& view) const {
    const ShadingParams& s = settings.shading;
    p.set("u_lightPosition", glm::vec3(s.lightPosition - view.origin));
    if (key.shading == Shading::Gooch) {
        p.set("u_goochCool", s.goochCool);
        p.set("u_goochWarm", s.goochWarm);
        p.set("u_goochAlpha", s.goochAlpha);
        p.set("u_goochBeta", s.goochBeta);
    } else {
        p.set("u_ambient", s.ambient);
        p.set("u_specular", s.specular);
        p.set("u_shininess", s.shininess);
    }
    if (key.shading != Shading::Gooch || key.effects & kEffectFog) p.set("u_cameraPosition", view.drawEye);
    if (key.effects & kEffectFog) {
        const EffectParams& e = settings.params;
        p.set("u_fogDensity", e.fogDensity);
        p.set("u_fogFalloff", e.fogFalloff);
        p.set("u_fogColour", e.fogColour);
        p.set("u_fogOriginHeight", static_cast<float>(view.origin.y));
    }
}

ParticleFrame TerrainRenderer::particleFrame(const math::Camera& camera, const terrain::LodView& view) const {
    const terrain::Heightmap& map = mTerrain->heightmap();
    ParticleFrame f;
    f.heightTexture = mHeight.id();
    f.tiles = mTiles;
    f.mapSize = glm::vec2(map.width(), map.height());
    f.texelSize = map.spacing();
    f.worldToModel = glm::inverse(view.modelToWorld);
    f.drawEye = view.drawEye;
    f.trueEye = camera.desc().eye;
    return f;
}

core::Status TerrainRenderer::simulateParticles(const TerrainSettings& settings, const ParticleFrame& frame) {
    if (!mParticles || !(mParticles->params() == settings.params.particles)) {
        mParticles.reset();  // its buffer goes before the next is made
        auto made = ParticleSystem::create(settings.params.particles, *mPrograms, frame);
        if (!made) return made.error();
        mParticles = std::move(made).value();
        return core::Ok{};
    }
    if (settings.particleDt > 0.0f) return mParticles->advance(*mPrograms, frame, 1, settings.particleDt);
    return core::Ok{};
}

terrain::Terrain::Frame TerrainRenderer::choosePatches(const FramePlan& plan, const TerrainSettings& settings, terrain::LodParams lod,
                                                      const terrain::LodView& view, FrameStats& stats) {
    stats.knob = lod.knob;
    const float own = lod.knob;
    std::vector<char> coarse;
    if (mResidency) coarse.assign(std::size_t(mTerrain->tree().levels.front().patchCount()), 0);
    const std::vector<char>* keptOut = mResidency ? &coarse : nullptr;
    terrain::Terrain::Frame frame;
    // Under the budget: the finest knob whose frame fits, searched from the last frame's; the
    // frame of the last probe that fitted is the one drawn (fitTriangleBudget() returns it).
    const auto fit = [&] {
        const auto start = std::chrono::steady_clock::now();
        const std::optional<float> warm = mBudgetPolicy == lod.policy ? mBudgetKnob : std::nullopt;
        const terrain::BudgetFit f = terrain::fitTriangleBudget(lod.policy, own, warm, settings.triangleBudget,
                                                                terrain::wholeKnobs(lod.policy, lod.spacing), [&](float k) {
            lod.knob = k;
            terrain::Terrain::Frame probe = mTerrain->frame(lod, view, keptOut);
            const std::int64_t t = probe.triangles;
            if (t <= settings.triangleBudget || frame.drawn.empty()) frame = std::move(probe);
            return t;
        });
        if (f.binding == terrain::Binding::Floor || frame.triangles != f.triangles) {
            lod.knob = f.knob;
            frame = mTerrain->frame(lod, view, keptOut);
        }
        lod.knob = f.knob;
        mBudgetKnob = f.knob;
        mBudgetPolicy = lod.policy;
        stats.knob = f.knob;
        stats.binding = f.binding;
        stats.budgetProbes += f.probes;
        stats.budgetMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    };
    const bool budget = plan.has(FrameBuffer::GivenLevels);
    if (budget) fit();
    else frame.drawn = mTerrain->select(lod, view);
    if (mResidency) {
        // Each round keeps out the farthest tiles the last selection's base patches read past the
        // pool; a handful settle any frame (the rounds only add).
        const glm::vec2 eye(view.cameraModel.x / mTerrain->heightmap().spacing().x, view.cameraModel.z / mTerrain->heightmap().spacing().y);
        for (int round = 0; round < 8 && mResidency->keepOut(frame.drawn, eye, coarse); ++round) {
            if (!budget) {
                frame.drawn = mTerrain->select(lod, view, &coarse);
                continue;
            }
            frame = mTerrain->frame(lod, view, &coarse);
            if (frame.triangles > settings.triangleBudget) fit();  // coarser base patches may take higher levels
        }
    }
    return frame;
}

core::Status TerrainRenderer::uploadFrame(terrain::Terrain::Frame frame, bool givenLevels, FrameStats& stats) {
    if (mResidency) {
        if (auto st = mResidency->makeResident(frame.drawn, mTerrain->heightmap()); !st) return st.error();
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 9, mResidency->slotTable());
    }
    if (givenLevels) {
        std::vector<float> raw;
        raw.reserve(frame.levels.size() * 6);
        for (const terrain::QuadLevels& l : frame.levels) raw.insert(raw.end(), {l.outer[0], l.outer[1], l.outer[2], l.outer[3], l.inner[0], l.inner[1]});
        glNamedBufferSubData(mGivenLevels.id(), 0, static_cast<GLsizeiptr>(raw.size() * sizeof(float)), raw.data());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mGivenLevels.id());
        stats.predictedGiven = frame.triangles;
    }
    uploadPatches(std::move(frame.drawn));
    return core::Ok{};
}

void TerrainRenderer::uploadPatches(std::vector<terrain::PatchNode> drawn) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, mNodes.id());
    // A frame that draws what the last one drew (always, for the fixed grid) uploads nothing.
    if (drawn == mDrawn && mDrawnVersion == mTerrain->boundsVersion()) return;
    mDrawn = std::move(drawn);
    mDrawnVersion = mTerrain->boundsVersion();
    const terrain::PatchTree& tree = mTerrain->tree();
    const terrain::ErrorBounds* bounds = mTerrain->bounds();
    std::vector<GLint> nodes(kNodeHeaderBytes / sizeof(GLint), 0);
    for (int k = 0; k < tree.levelCount(); ++k) {
        const terrain::PatchGrid& grid = tree.levels[std::size_t(k)];
        const auto row = nodes.begin() + k * 4;
        row[0] = grid.patchesX;
        row[1] = grid.patchesZ;
        row[2] = tree.patchBase[std::size_t(k)];
        row[3] = bounds ? bounds->edgeBase[std::size_t(k)] : 0;
    }
    std::vector<GLuint> indices;
    indices.reserve(mDrawn.size() * 4);
    for (const terrain::PatchNode& n : mDrawn) {
        nodes.insert(nodes.end(), {n.level, n.px, n.pz, 0, n.join[0], n.join[1], n.join[2], n.join[3]});
        const auto first = static_cast<GLuint>(tree.global(n.level, n.px, n.pz)) * 4;
        indices.insert(indices.end(), {first, first + 1, first + 2, first + 3});
    }
    glNamedBufferSubData(mNodes.id(), 0, static_cast<GLsizeiptr>(nodes.size() * sizeof(GLint)), nodes.data());
    glNamedBufferSubData(mIndices.id(), 0, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data());
}

namespace {

// The bound framebuffer's edge data: its colour attachment 2 (gl::OffscreenTarget's edgeData), 0 for none.
GLuint boundEdgeData() {
    GLint fbo = 0, edgeData = 0, type = GL_NONE;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    if (fbo == 0) return 0;
    glGetNamedFramebufferAttachmentParameteriv(GLuint(fbo), GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_TEXTURE)
        glGetNamedFramebufferAttachmentParameteriv(GLuint(fbo), GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &edgeData);
    return GLuint(edgeData);
}

}  // namespace

int TerrainRenderer::edgeDataSamples() const {
    const GLuint edgeData = boundEdgeData();
    GLint samples = 0;
    if (edgeData != 0) glGetTextureLevelParameteriv(edgeData, 0, GL_TEXTURE_SAMPLES, &samples);
    return samples;
}

core::Status TerrainRenderer::drawEdges(const gl::Program& p, const EffectParams& params) const {
    const GLuint edgeData = boundEdgeData();
    if (edgeData == 0)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "the edges effect draws into an offscreen target with edge data (colour attachment 2); "
                               "this framebuffer has none");
    // Reads attachment 2 while writing attachment 0 alone, so no texel is both read and written;
    // sets and restores its own state.
    const ColourOnly colourOnly;
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBindTextureUnit(1, edgeData);
    p.set("u_edgeData", 1);
    p.set("u_edgeWidthPx", params.edgeWidthPx);
    p.set("u_creaseCos", std::cos(params.edgeCreaseDegrees * 3.14159265f / 180.0f));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTextureUnit(1, 0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    return core::Ok{};
}

void TerrainRenderer::drawPatches(const gl::Program& program) const {
    // One draw, unless the driver limits the tessellated vertices per draw: then as many patches
    // as fit at the maximum level, each draw told where its patches start.
    const int side = mInfo.maxTessLevel + 1, patches = static_cast<int>(mDrawn.size());
    const int perDraw = mInfo.tessVerticesPerDraw > 0 ? std::max(1, mInfo.tessVerticesPerDraw / (side * side)) : patches;
    for (int first = 0; first < patches; first += perDraw) {
        program.set("u_firstPatch", first);
        const int count = std::min(perDraw, patches - first);
        glDrawElements(GL_PATCHES, count * 4, GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * 4 * sizeof(GLuint)));
    }
}

std::vector<CapturedVertex> TerrainRenderer::capturedVertices(std::int64_t triangles) const {
    std::vector<CapturedVertex> v(static_cast<std::size_t>(triangles) * 3);
    if (mVertexCapture && !v.empty())
        glGetNamedBufferSubData(mVertexCapture.id(), 0, static_cast<GLsizeiptr>(v.size() * sizeof(CapturedVertex)), v.data());
    return v;
}

std::vector<terrain::QuadLevels> TerrainRenderer::capturedLevels() const {
    std::vector<terrain::QuadLevels> levels(mDrawn.size());
    if (!mLevelCapture) return levels;
    std::vector<float> raw(levels.size() * 6);
    glGetNamedBufferSubData(mLevelCapture.id(), 0, static_cast<GLsizeiptr>(raw.size() * sizeof(float)), raw.data());
    for (std::size_t i = 0; i < levels.size(); ++i) {
        for (int k = 0; k < 4; ++k) levels[i].outer[k] = raw[i * 6 + k];
        levels[i].inner = {raw[i * 6 + 4], raw[i * 6 + 5]};
    }
    return levels;
}

}  // namespace tessera::render
