// The frame planner.
#include "engine/render/FramePlan.h"

#include <algorithm>

#include "engine/render/ImageryTexture.h"
#include "engine/render/TableTexture.h"
#include "engine/terrain/ErrorBounds.h"
#include "engine/terrain/RingPatterns.h"

namespace tessera::render {
namespace {

constexpr std::string_view kBufferNames[] = {TESSERA_FRAME_BUFFERS(TESSERA_REGISTRY_NAME)};

// What the frame's effects need, from the registry, and what error-bounded LOD needs itself.
// Under given levels the GPU reads no LOD input: neither the culling's bounds nor the error
// tables (the CPU twin reads the terrain's own).
bool lodOnGpu(const FrameRequest& r) { return !(r.key.effects & kEffectGivenLevels); }

unsigned needsOf(const FrameRequest& r) {
    unsigned needs = r.wireframeOverlay ? kNeedOverlayPass : 0u;
    for (const EffectInfo& e : kEffects)
        if ((r.key.effects & e.bit) && (e.bit != kEffectCulling || lodOnGpu(r))) needs |= e.needs;
    if (r.key.policy == terrain::LodPolicy::ErrorBounded && lodOnGpu(r)) needs |= kNeedPatchBounds;
    return needs;
}

PlannedProgram program(std::string name, const RenderKey& key) {
    PlannedProgram p{std::move(name), "terrain", key, {}};
    for (std::size_t i = 0; i < std::size(kPlannedStages); ++i) p.defines[i] = key.defines(kPlannedStages[i]);
    return p;
}

// A table of `floats` floats (TableTexture): its bytes in whole texels, its buffer and texture.
PlannedBuffer table(FrameBuffer id, std::int64_t floats) { return {id, tableBytes(floats), 2}; }

}  // namespace

// Per edge and per patch of every level, a row of maxTessLevel floats; the exact rings for the
// levels up to kExactRingTexels, under equal spacing (ErrorBounds::ringError's blocks) and the
// sub-texel joins' tables after them (ErrorBounds::subTexel); each in whole texels of four floats
// (table()).
std::vector<PlannedBuffer> planErrorTables(const terrain::PatchTree& tree, int maxTessLevel, terrain::Spacing spacing) {
    std::vector<PlannedBuffer> out;
    std::int64_t edges = 0;
    for (const terrain::PatchGrid& g : tree.levels) edges += terrain::EdgeIds{g.patchesX, g.patchesZ}.count();
    const std::int64_t patches = tree.patchCount(), row = maxTessLevel;
    out.push_back(table(FrameBuffer::EdgeErrors, edges * row));
    out.push_back(table(FrameBuffer::EdgeRanges, edges * 3));  // heights, then shifts
    out.push_back(table(FrameBuffer::InteriorErrors, patches * row));
    out.push_back(table(FrameBuffer::RingWindowErrors, patches * row));
    out.push_back(table(FrameBuffer::Quarters, patches * 4 * row + patches * 8));
    if (spacing != terrain::Spacing::Equal) {
        out.push_back(table(FrameBuffer::RingErrors, 1));  // one unused float: an empty buffer cannot be bound
        return out;
    }
    std::int64_t ring = 0;
    for (int k = 0; k < terrain::exactRingLevels(tree); ++k)
        ring += std::int64_t(tree.levels[std::size_t(k)].patchCount()) * 4 * terrain::ringInnerLevels(tree, k, exactRingInner(tree)) *
                terrain::RingPatterns::pairsPerInner();
    out.push_back(table(FrameBuffer::RingErrors, ring + terrain::subTexelFloats(tree, maxTessLevel)));
    return out;
}

int fittedPatchTexels(int mapWidth, int mapHeight, int levels, int maxTessLevel, std::int64_t maxTableTexels) {
    int last = kFittedPatchTexels[0];
    for (int texels : kFittedPatchTexels) {
        if (texels > maxTessLevel) break;
        last = texels;
        const auto tree = terrain::PatchTree::build(mapWidth, mapHeight, texels, levels);
        std::int64_t total = 0;
        bool fits = true;
        for (const PlannedBuffer& b : planErrorTables(tree, maxTessLevel, terrain::Spacing::Equal)) {
            total += b.bytes;
            fits = fits && b.bytes / 16 <= maxTableTexels;
        }
        if (fits && total <= kErrorTableBudget) return texels;
    }
    return last;
}

int exactRingInner(const terrain::PatchTree& tree) {
    return std::min(std::min(tree.levels.back().patchTexels, terrain::kExactRingTexels) - 1, kMaxExactInner);
}

std::string_view frameBufferName(FrameBuffer b) { return kBufferNames[static_cast<std::size_t>(b)]; }

std::string_view framePassName(FramePass p) {
    switch (p) {
        case FramePass::Terrain: return "terrain";
        case FramePass::Objects: return "objects";
        case FramePass::Edges: return "edges";
        case FramePass::WireframeOverlay: return "wireframe overlay";
        case FramePass::Particles: return "particles";
    }
    return "terrain";
}

bool FramePlan::has(FrameBuffer b) const {
    return std::any_of(buffers.begin(), buffers.end(), [b](const PlannedBuffer& x) { return x.id == b; });
}

bool FramePlan::has(FramePass p) const {
    return std::any_of(passes.begin(), passes.end(), [p](const PlannedPass& x) { return x.id == p; });
}

std::int64_t PlannedTarget::bytes() const {
    const std::int64_t perSample = format == "RGBA32F" ? 16 : format == "RGBA16F" ? 8 : 4;
    return std::int64_t(width) * height * std::max(1, samples) * perSample;
}

std::int64_t FramePlan::totalBytes() const {
    std::int64_t total = 0;
    for (const PlannedBuffer& b : buffers) total += b.bytes;
    for (const PlannedTarget& t : targets) total += t.bytes();
    return total;
}

std::int64_t FramePlan::bytes(FrameBuffer b) const {
    for (const PlannedBuffer& x : buffers)
        if (x.id == b) return x.bytes;
    return 0;
}

FrameRequest frameRequest(const TerrainSettings& settings, const terrain::Terrain& terrain, int maxTessLevel, int width,
                          int height) {
    FrameRequest r;
    r.width = width;
    r.height = height;
    r.key = settings.key;
    r.wireframeOverlay = settings.wireframeOverlay;
    r.mapWidth = terrain.heightmap().width();
    r.mapHeight = terrain.heightmap().height();
    r.tree = &terrain.tree();
    r.maxTessLevel = maxTessLevel;
    r.particleCount = settings.params.particles.count;
    r.objectMeshes = meshesOf(settings.objects);
    if (settings.triangleBudget > 0) r.key.effects |= kEffectGivenLevels;
    return r;
}

FrameRequest withHeightTiles(FrameRequest request, const HeightTiles& tiles, const PyramidTiles& pyramid) {
    request.heightTiles = tiles;
    request.pyramid = pyramid;
    if (tiles.tiled()) request.key.effects |= kEffectHeightTiles;
    if (tiles.resident()) request.key.effects |= kEffectHeightResident;
    if (pyramid.present()) request.key.effects |= kEffectHeightPyramid;
    return request;
}

FramePlan planFrame(const FrameRequest& r) {
    FramePlan plan;
    const unsigned needs = needsOf(r);

    // Particles reach no terrain stage: their bit would only link the same stages once more.
    RenderKey terrainKey = r.key;
    terrainKey.effects &= ~std::uint32_t(kEffectParticles);
    plan.programs.push_back(program("terrain", terrainKey));
    plan.passes.push_back({FramePass::Terrain, "terrain"});
    if (!r.objectMeshes.empty()) {
        // Into the terrain's depth and edge data, so the edges pass outlines them too.
        PlannedProgram objects{"objects", std::string(kObjectsProgram), r.key, {}};
        objects.defines[0] = objects.defines[3] = r.key.shadedDefines(kEffectFog | kEffectEdges);
        plan.programs.push_back(objects);
        plan.passes.push_back({FramePass::Objects, "objects"});
    }
    if (needs & kNeedEdgePass) {
        // Over a multisampled target the edge data is too, read at one sample (shaders/render/edges.glsl).
        PlannedProgram edges{"edges", std::string(kEdgesProgram), {}, {}};
        if (r.msaa > 0) edges.defines[3] = {"EDGE_DATA_MULTISAMPLE"};
        plan.programs.push_back(edges);
        plan.passes.push_back({FramePass::Edges, "edges"});
    }
    if (needs & kNeedOverlayPass) {
        plan.programs.push_back(program("wireframe overlay", r.key.wireframeOverlay()));
        plan.passes.push_back({FramePass::WireframeOverlay, "wireframe overlay"});
    }
    if (needs & kNeedParticles) {
        // After the edges and the overlay: particles in front of the terrain cover its lines.
        plan.programs.push_back({"particles simulate", std::string(kParticlesSimulateProgram), {}, {}});
        PlannedProgram draw{"particles", std::string(kParticlesProgram), r.key, {}};
        draw.defines[0] = draw.defines[3] = r.key.shadedDefines(kEffectFog);
        plan.programs.push_back(draw);
        plan.simulation.push_back("particles");
        plan.passes.push_back({FramePass::Particles, "particles"});
    }

    if (r.width > 0 && r.height > 0) {
        const std::string depth = r.floatDepth ? "DEPTH_COMPONENT32F" : "DEPTH_COMPONENT24";
        const int w = r.width * r.supersample, h = r.height * r.supersample;
        plan.targets.push_back({"colour", "RGBA16F", w, h, 0});
        if (r.msaa > 0) plan.targets.push_back({"colour (multisampled)", "RGBA16F", w, h, r.msaa});
        plan.targets.push_back({"depth", depth, w, h, r.msaa});
        if (needs & kNeedWorldTarget) plan.targets.push_back({"world position", "RGBA32F", w, h, 0});
        if (needs & kNeedEdgeData) plan.targets.push_back({"edge data", "RGBA32F", w, h, r.msaa});  // the frame's samples
        plan.outputWidth = r.width;
        plan.outputHeight = r.height;
        plan.supersample = r.supersample;
    }

    if (r.tree) {
        const terrain::PatchTree& tree = *r.tree;
        const std::int64_t base = tree.levels.front().patchCount(), patches = tree.patchCount();
        plan.buffers.push_back({FrameBuffer::Heightmap, r.heightTiles.bytes(r.mapWidth, r.mapHeight)});
        if (r.heightTiles.resident()) plan.buffers.push_back({FrameBuffer::HeightSlots, std::int64_t(r.heightTiles.layers()) * 4});
        if (r.pyramid.present()) plan.buffers.push_back({FrameBuffer::HeightPyramid, r.pyramid.bytes()});
        if (r.key.effects & kEffectImagery) plan.buffers.push_back({FrameBuffer::Imagery, imageryBytes(r.imagery)});
        plan.buffers.push_back({FrameBuffer::PatchCorners, patches * 4 * 8});
        // A frame draws at most one patch per base patch.
        plan.buffers.push_back({FrameBuffer::DrawnPatches, kNodeHeaderBytes + base * kNodeBytes});
        plan.buffers.push_back({FrameBuffer::DrawnPatchCorners, base * 4 * 4});
        if (needs & kNeedPatchBounds) plan.buffers.push_back(table(FrameBuffer::PatchBounds, patches * 8));
        if (r.key.policy == terrain::LodPolicy::ErrorBounded && lodOnGpu(r))
            for (const PlannedBuffer& b : planErrorTables(tree, r.maxTessLevel, r.key.spacing)) plan.buffers.push_back(b);
        if (needs & kNeedLevelBuffer) plan.buffers.push_back({FrameBuffer::LevelCapture, base * 6 * 4});
        if (needs & kNeedGivenLevels) plan.buffers.push_back({FrameBuffer::GivenLevels, base * 6 * 4});
        if (needs & kNeedVertexBuffer) {
            // Every patch at the maximum level: 2 L^2 triangles of 3 vertices.
            const std::int64_t l = r.maxTessLevel;
            plan.buffers.push_back({FrameBuffer::VertexCapture, base * 2 * l * l * 3 * kCapturedVertexBytes});
        }
    }
    if (needs & kNeedParticles) plan.buffers.push_back({FrameBuffer::ParticleState, std::int64_t(r.particleCount) * kParticleBytes});
    if (!r.objectMeshes.empty()) {
        std::int64_t bytes = 0;
        for (MeshKind m : r.objectMeshes) bytes += meshBytes(m);
        plan.buffers.push_back({FrameBuffer::ObjectMeshes, bytes});
    }
    return plan;
}

}  // namespace tessera::render
