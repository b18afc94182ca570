// The frame planner, without a context: a scene naming one effect plans exactly that effect's
// defines (in exactly its stages), targets, buffers and passes, and a scene without it none of them.
// The expectations are written out here, not read from the registry, so a wrong registry row fails.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "engine/render/FramePlan.h"
#include "engine/render/TableTexture.h"

using namespace tessera;
using render::FrameBuffer;
using render::FramePass;

namespace {

terrain::PatchTree tree() { return terrain::PatchTree::build(129, 129, 16, 3); }

render::FrameRequest request(const terrain::PatchTree& t) {
    render::FrameRequest r;
    r.key = {render::Shading::Phong, terrain::Spacing::FractionalOdd, terrain::LodPolicy::Distance, 0};
    r.width = 320;
    r.height = 240;
    r.mapWidth = r.mapHeight = 129;
    r.tree = &t;
    r.maxTessLevel = 64;
    return r;
}

std::set<FrameBuffer> buffers(const render::FramePlan& p) {
    std::set<FrameBuffer> s;
    for (const auto& b : p.buffers) s.insert(b.id);
    return s;
}

std::set<std::string> targets(const render::FramePlan& p) {
    std::set<std::string> s;
    for (const auto& t : p.targets) s.insert(t.name);
    return s;
}

template <class T>
std::set<T> minus(const std::set<T>& a, const std::set<T>& b) {
    std::set<T> d;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::inserter(d, d.end()));
    return d;
}

struct EffectCase {
    render::Effect bit;
    const char* define;
    std::set<int> stages;  // indices into kPlannedStages: 0 vertex, 1 control, 2 evaluation, 3 fragment
    std::set<FrameBuffer> buffers;
    std::set<std::string> targets;
};

}  // namespace

TEST(FramePlanTest, AFrameWithoutEffectsPlansOnlyTheTerrainPass) {
    const auto t = tree();
    const auto plan = render::planFrame(request(t));
    ASSERT_EQ(plan.programs.size(), 1u);
    EXPECT_EQ(plan.programs[0].key.name(), "phong/fractional_odd/distance");
    EXPECT_EQ(plan.programs[0].defines[0], std::vector<std::string>{});
    EXPECT_EQ(plan.programs[0].defines[1], std::vector<std::string>{"LOD_DISTANCE"});
    EXPECT_EQ(plan.programs[0].defines[2], std::vector<std::string>{"SPACING fractional_odd_spacing"});
    EXPECT_EQ(plan.programs[0].defines[3], std::vector<std::string>{"SHADING_PHONG"});
    ASSERT_EQ(plan.passes.size(), 1u);
    EXPECT_EQ(plan.passes[0].id, FramePass::Terrain);
    EXPECT_EQ(buffers(plan), (std::set<FrameBuffer>{FrameBuffer::Heightmap, FrameBuffer::PatchCorners, FrameBuffer::DrawnPatches,
                                                    FrameBuffer::DrawnPatchCorners}));
    // 129^2 float heights; 64 + 16 + 4 patches of 4 corners; 64 base patches of 8 ints after the header.
    EXPECT_EQ(plan.bytes(FrameBuffer::Heightmap), 129 * 129 * 4);
    EXPECT_EQ(plan.bytes(FrameBuffer::PatchCorners), 84 * 4 * 8);
    EXPECT_EQ(plan.bytes(FrameBuffer::DrawnPatches), 8 * 16 + 64 * 32);
    EXPECT_EQ(plan.bytes(FrameBuffer::DrawnPatchCorners), 64 * 16);
    EXPECT_EQ(targets(plan), (std::set<std::string>{"colour", "depth"}));
    EXPECT_TRUE(plan.simulation.empty());
}

TEST(FramePlanTest, EachEffectPlansExactlyItsDefinesBuffersTargetsAndNothingElse) {
    const auto t = tree();
    const render::FrameRequest base = request(t);
    const auto without = render::planFrame(base);
    const EffectCase cases[] = {
        {render::kEffectCulling, "EFFECT_CULLING", {1}, {FrameBuffer::PatchBounds}, {}},
        {render::kEffectLodColour, "EFFECT_LOD_COLOUR", {1, 2, 3}, {}, {}},
        {render::kEffectLevelCapture, "EFFECT_LEVEL_CAPTURE", {1}, {FrameBuffer::LevelCapture}, {}},
        {render::kEffectWorldPosition, "EFFECT_WORLD_POSITION", {2, 3}, {FrameBuffer::PatchBounds}, {"world position"}},
        {render::kEffectVertexCapture, "EFFECT_VERTEX_CAPTURE", {}, {FrameBuffer::VertexCapture}, {}},
        {render::kEffectEdgeNudge, "EFFECT_EDGE_NUDGE", {2}, {}, {}},
    };
    for (const EffectCase& c : cases) {
        render::FrameRequest r = base;
        r.key.effects = c.bit;
        const auto with = render::planFrame(r);
        const std::string name(r.key.name());
        ASSERT_EQ(with.programs.size(), 1u) << name;
        for (int s = 0; s < 4; ++s) {
            std::vector<std::string> expected = without.programs[0].defines[std::size_t(s)];
            if (c.stages.count(s)) expected.emplace_back(c.define);
            EXPECT_EQ(with.programs[0].defines[std::size_t(s)], expected) << name << " stage " << s;
        }
        EXPECT_EQ(minus(buffers(with), buffers(without)), c.buffers) << name;
        EXPECT_TRUE(minus(buffers(without), buffers(with)).empty()) << name;
        EXPECT_EQ(minus(targets(with), targets(without)), c.targets) << name;
        EXPECT_EQ(with.passes.size(), 1u) << name;
    }
    // Sizes: 84 patches of 8 floats; 64 base patches of 6 levels; every base patch at level 64
    // as 2 * 64^2 triangles of 3 vertices of 24 bytes.
    render::FrameRequest all = base;
    all.key.effects = render::kEffectCulling | render::kEffectLevelCapture | render::kEffectVertexCapture;
    const auto plan = render::planFrame(all);
    EXPECT_EQ(plan.bytes(FrameBuffer::PatchBounds), 84 * 8 * 4);
    EXPECT_EQ(plan.bytes(FrameBuffer::LevelCapture), 64 * 6 * 4);
    EXPECT_EQ(plan.bytes(FrameBuffer::VertexCapture), std::int64_t(64) * 2 * 64 * 64 * 3 * 24);
}

// Under a triangle budget the CPU's levels replace the policy's and the culling's in the control
// stage: the plan holds their buffer, and none of the LOD inputs only the GPU's policy read (the
// error tables, the culling's patch bounds).
TEST(FramePlanTest, GivenLevelsPlanTheirBufferInPlaceOfTheGpusLodInputs) {
    const auto t = tree();
    auto r = request(t);
    r.key.policy = terrain::LodPolicy::ErrorBounded;
    r.key.effects = render::kEffectCulling;
    const auto own = render::planFrame(r);
    EXPECT_TRUE(own.has(FrameBuffer::EdgeErrors));
    EXPECT_TRUE(own.has(FrameBuffer::PatchBounds));
    EXPECT_FALSE(own.has(FrameBuffer::GivenLevels));
    r.key.effects |= render::kEffectGivenLevels;
    const auto given = render::planFrame(r);
    EXPECT_EQ(minus(buffers(given), buffers(own)), std::set<FrameBuffer>{FrameBuffer::GivenLevels});
    EXPECT_EQ(buffers(given), (std::set<FrameBuffer>{FrameBuffer::Heightmap, FrameBuffer::PatchCorners, FrameBuffer::DrawnPatches,
                                                     FrameBuffer::DrawnPatchCorners, FrameBuffer::GivenLevels}));
    EXPECT_EQ(given.bytes(FrameBuffer::GivenLevels), 64 * 6 * 4);  // six levels per base patch
    EXPECT_EQ(given.programs[0].defines[1], std::vector<std::string>{"EFFECT_GIVEN_LEVELS"});
    // The world-position check still reads the patch bounds on the GPU.
    r.key.effects |= render::kEffectWorldPosition;
    EXPECT_TRUE(render::planFrame(r).has(FrameBuffer::PatchBounds));
}

// A map in tiles: the heights' bytes are the tiles', and the terrain and overlay programs sample
// them (HEIGHT_TILES in the control and evaluation stages only); one texture plans neither.
TEST(FramePlanTest, HeightTilesPlanTheirBytesAndTheirPermutation) {
    const auto t = tree();
    auto r = request(t);
    r.wireframeOverlay = true;
    render::HeightTiles tiles;
    EXPECT_EQ(render::withHeightTiles(r, tiles).key.effects, 0u);
    tiles.side = {53, 41};
    tiles.count = {3, 4};
    const auto plan = render::planFrame(render::withHeightTiles(r, tiles));
    EXPECT_EQ(plan.bytes(FrameBuffer::Heightmap), 53 * 41 * 12 * 4);
    ASSERT_EQ(plan.programs.size(), 2u);
    for (const auto& p : plan.programs) {
        EXPECT_TRUE(p.key.effects & render::kEffectHeightTiles) << p.name;
        for (int stage : {1, 2}) EXPECT_NE(std::find(p.defines[stage].begin(), p.defines[stage].end(), "HEIGHT_TILES"), p.defines[stage].end());
        for (int stage : {0, 3}) EXPECT_EQ(std::find(p.defines[stage].begin(), p.defines[stage].end(), "HEIGHT_TILES"), p.defines[stage].end());
    }
}

// Imagery plans its texture (RGBA8 and every mip level: 1000x500, 500x250, ... 1x1) and reaches
// the terrain's evaluation and fragment stages; the wireframe overlay draws no colour and does
// not sample it. Without the effect there is no texture, whatever size is given.
TEST(FramePlanTest, ImageryPlansItsMipChainAndReachesTheTerrainAlone) {
    const auto t = tree();
    auto r = request(t);
    r.wireframeOverlay = true;
    r.imagery = {1000, 500};
    EXPECT_FALSE(render::planFrame(r).has(FrameBuffer::Imagery));
    r.key.effects |= render::kEffectImagery;
    const auto plan = render::planFrame(r);
    std::int64_t bytes = 0;
    for (int w = 1000, h = 500; ; w = std::max(1, w / 2), h = std::max(1, h / 2)) {
        bytes += std::int64_t(w) * h * 4;
        if (w == 1 && h == 1) break;
    }
    EXPECT_EQ(plan.bytes(FrameBuffer::Imagery), bytes);
    ASSERT_EQ(plan.programs.size(), 2u);
    const auto& terrain = plan.programs[0].defines;
    for (int stage : {2, 3}) EXPECT_NE(std::find(terrain[stage].begin(), terrain[stage].end(), "EFFECT_IMAGERY"), terrain[stage].end());
    EXPECT_FALSE(plan.programs[1].key.effects & render::kEffectImagery);
}

TEST(FramePlanTest, TheWireframeIsASecondPassWithItsOwnProgram) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.key.effects = render::kEffectCulling | render::kEffectLodColour;
    r.wireframeOverlay = true;
    const auto plan = render::planFrame(r);
    ASSERT_EQ(plan.passes.size(), 2u);
    EXPECT_EQ(plan.passes[1].id, FramePass::WireframeOverlay);
    ASSERT_EQ(plan.programs.size(), 2u);
    EXPECT_EQ(plan.programs[1].name, plan.passes[1].program);
    // Line colour only: no shading model, no tint; culling stays, so it draws the same patches.
    EXPECT_EQ(plan.programs[1].key.name(), "phong/fractional_odd/distance+culling+wireframe");
    EXPECT_EQ(plan.programs[1].defines[3], std::vector<std::string>{"EFFECT_WIREFRAME"});
    r.wireframeOverlay = false;
    EXPECT_EQ(render::planFrame(r).passes.size(), 1u);
}

TEST(FramePlanTest, EdgesAreAPassOverTheirOwnTargetAfterTheTerrain) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.key.effects = render::kEffectEdges;
    r.wireframeOverlay = true;
    const auto plan = render::planFrame(r);
    ASSERT_EQ(plan.passes.size(), 3u);
    EXPECT_EQ(plan.passes[0].id, FramePass::Terrain);
    EXPECT_EQ(plan.passes[1].id, FramePass::Edges);  // before the overlay, whose lines are not surface edges
    EXPECT_EQ(plan.passes[2].id, FramePass::WireframeOverlay);
    ASSERT_EQ(plan.programs.size(), 3u);
    EXPECT_EQ(plan.programs[1].family, "edges");
    EXPECT_EQ(plan.programs[0].defines[3], (std::vector<std::string>{"SHADING_PHONG", "EFFECT_EDGES"}));
    EXPECT_EQ(plan.programs[0].defines[2], std::vector<std::string>{"SPACING fractional_odd_spacing"});
    EXPECT_EQ(minus(targets(plan), targets(render::planFrame(request(t)))), std::set<std::string>{"edge data"});
    EXPECT_EQ(buffers(plan), buffers(render::planFrame(request(t))));
    EXPECT_TRUE(plan.programs[1].defines[3].empty());
    // Under msaa the edge data takes the frame's samples and the pass reads one of them.
    r.msaa = 4;
    const auto multi = render::planFrame(r);
    EXPECT_EQ(multi.programs[1].defines[3], std::vector<std::string>{"EDGE_DATA_MULTISAMPLE"});
    const auto edgeData = std::find_if(multi.targets.begin(), multi.targets.end(), [](const auto& x) { return x.name == "edge data"; });
    ASSERT_NE(edgeData, multi.targets.end());
    EXPECT_EQ(edgeData->samples, 4);
}

TEST(FramePlanTest, ErrorBoundedLodPlansItsTablesAndEqualSpacingItsExactRings) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.key.policy = terrain::LodPolicy::ErrorBounded;
    const std::set<FrameBuffer> tables{FrameBuffer::PatchBounds, FrameBuffer::EdgeErrors,     FrameBuffer::EdgeRanges,
                                       FrameBuffer::InteriorErrors, FrameBuffer::RingWindowErrors, FrameBuffer::Quarters,
                                       FrameBuffer::RingErrors};
    const auto fractional = render::planFrame(r);
    EXPECT_EQ(minus(buffers(fractional), buffers(render::planFrame(request(t)))), tables);
    // Edges: 8 x 9 + 9 x 8 at the base, 4 x 5 x 2 and 2 x 3 x 2 above; rows of 64 floats.
    EXPECT_EQ(fractional.bytes(FrameBuffer::EdgeErrors), (144 + 40 + 12) * 64 * 4);
    EXPECT_EQ(fractional.bytes(FrameBuffer::RingErrors), 16);  // unread without equal spacing: one texel
    r.key.spacing = terrain::Spacing::Equal;
    // All three levels (16..64 texels) have exact rings, 4 sides a patch, with 17 outer levels for
    // each inner level up to kMaxExactInner (24), or up to the patch's side less one: 64 patches of
    // 16 texels with 15 inner levels, 16 of 32 and 4 of 64 texels with 24. Then the sub-texel
    // tables of the levels whose patches take a segment per texel (all three): 8 floats a patch,
    // and per side 2 floats for each outer level 1..64 beside each inner multiple of the side up
    // to 64 (4, 2 and 1 of them).
    EXPECT_EQ(render::planFrame(r).bytes(FrameBuffer::RingErrors),
              ((64 * 15 + 16 * 24 + 4 * 24) * 4 * 17 + (64 + 16 + 4) * 8 + 4 * (4 + 2 + 1) * 64 * 2) * 4);
}

TEST(FramePlanTest, MultisamplingPlansAMultisampledColourAndDepth) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.msaa = 4;
    r.floatDepth = true;
    const auto plan = render::planFrame(r);
    ASSERT_EQ(plan.targets.size(), 3u);
    EXPECT_EQ(plan.targets[1].name, "colour (multisampled)");
    EXPECT_EQ(plan.targets[1].samples, 4);
    EXPECT_EQ(plan.targets[2].format, "DEPTH_COMPONENT32F");
    EXPECT_EQ(plan.targets[2].samples, 4);
    EXPECT_EQ(plan.targets[0].samples, 0);  // the resolve target read back
    // 320 x 240 pixels: 8 bytes of colour, 4 x 8 of multisampled colour, 4 x 4 of depth.
    EXPECT_EQ(plan.targets[1].bytes(), 320 * 240 * 4 * 8);
    EXPECT_EQ(plan.totalBytes() - render::planFrame(request(t)).totalBytes(), 320 * 240 * (4 * 8 + 4 * 4 - 4));
}

TEST(FramePlanTest, SupersamplingDrawsLargerTargetsForTheSameOutput) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.supersample = 3;
    const auto plan = render::planFrame(r);
    for (const auto& target : plan.targets) {
        EXPECT_EQ(target.width, 960) << target.name;
        EXPECT_EQ(target.height, 720) << target.name;
    }
    EXPECT_EQ(plan.outputWidth, 320);
    EXPECT_EQ(plan.outputHeight, 240);
    EXPECT_EQ(plan.supersample, 3);
    // The program and buffers are the output's: LOD does not see the factor.
    EXPECT_EQ(buffers(plan), buffers(render::planFrame(request(t))));
}

// Particles: a simulation step, their state buffer (32 bytes each), their two programs and a pass
// after the terrain's others; the terrain program is the one without them.
TEST(FramePlanTest, ParticlesPlanTheirStateTheirStepAndALastPass) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.key.shading = render::Shading::Gooch;
    r.key.effects = render::kEffectParticles | render::kEffectFog | render::kEffectEdges;
    r.wireframeOverlay = true;
    r.particleCount = 1000;
    const auto plan = render::planFrame(r);
    EXPECT_EQ(plan.simulation, std::vector<std::string>{"particles"});
    ASSERT_EQ(plan.passes.size(), 4u);
    EXPECT_EQ(plan.passes[3].id, FramePass::Particles);  // over the edges and the wireframe
    EXPECT_EQ(plan.bytes(FrameBuffer::ParticleState), 1000 * 32);
    ASSERT_EQ(plan.programs.size(), 5u);
    EXPECT_EQ(plan.programs[0].key.name(), "gooch/fractional_odd/distance+fog+edges");
    EXPECT_EQ(plan.programs[3].family, "particles-simulate");
    EXPECT_EQ(plan.programs[4].family, "particles");
    EXPECT_EQ(plan.programs[4].name, plan.passes[3].program);
    const std::vector<std::string> drawDefines{"SHADING_GOOCH", "EFFECT_FOG"};
    EXPECT_EQ(plan.programs[4].defines[0], drawDefines);
    EXPECT_EQ(plan.programs[4].defines[3], drawDefines);
    EXPECT_TRUE(plan.programs[4].defines[1].empty() && plan.programs[4].defines[2].empty());
    // Without them: no step, no state, no programs and no pass of theirs.
    r.key.effects &= ~std::uint32_t(render::kEffectParticles);
    const auto without = render::planFrame(r);
    EXPECT_TRUE(without.simulation.empty());
    EXPECT_EQ(minus(buffers(plan), buffers(without)), std::set<FrameBuffer>{FrameBuffer::ParticleState});
    EXPECT_EQ(without.programs.size(), 3u);
    EXPECT_EQ(without.passes.size(), 3u);
    EXPECT_EQ(targets(plan), targets(without));
}

// Objects: their program (shading, fog and edges in both its stages), their meshes' buffer and a
// pass right after the terrain, so the edges pass outlines them. A scene of objects alone, naming
// no effect, has no terrain effect's define, buffer or pass.
TEST(FramePlanTest, ObjectsPlanTheirMeshesAndAPassBeforeTheEdges) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.key.shading = render::Shading::Gouraud;
    r.key.effects = render::kEffectEdges | render::kEffectFog | render::kEffectCulling;
    r.objectMeshes = {render::MeshKind::Sphere, render::MeshKind::Cone};
    const auto plan = render::planFrame(r);
    ASSERT_EQ(plan.passes.size(), 3u);
    EXPECT_EQ(plan.passes[1].id, FramePass::Objects);
    EXPECT_EQ(plan.passes[2].id, FramePass::Edges);
    ASSERT_EQ(plan.programs.size(), 3u);
    EXPECT_EQ(plan.programs[1].family, "objects");
    const std::vector<std::string> defines{"SHADING_GOURAUD", "EFFECT_FOG", "EFFECT_EDGES"};
    EXPECT_EQ(plan.programs[1].defines[0], defines);
    EXPECT_EQ(plan.programs[1].defines[3], defines);
    // A 33 x 17 sphere grid with 16 x 32 quads less one triangle each at the poles; a cone of 33
    // side pairs and a 34-vertex base.
    const std::int64_t sphere = 33 * 17 * 24 + (16 * 32 * 2 - 2 * 32) * 3 * 4, cone = (66 + 34) * 24 + (32 + 32) * 3 * 4;
    EXPECT_EQ(plan.bytes(FrameBuffer::ObjectMeshes), sphere + cone);

    render::FrameRequest alone = request(t);
    alone.objectMeshes = {render::MeshKind::Box};
    const auto objectsOnly = render::planFrame(alone);
    EXPECT_EQ(minus(buffers(objectsOnly), buffers(render::planFrame(request(t)))), std::set<FrameBuffer>{FrameBuffer::ObjectMeshes});
    EXPECT_EQ(objectsOnly.bytes(FrameBuffer::ObjectMeshes), 24 * 24 + 36 * 4);
    ASSERT_EQ(objectsOnly.programs.size(), 2u);
    for (const auto& p : objectsOnly.programs)
        for (const auto& stage : p.defines)
            for (const std::string& d : stage) EXPECT_EQ(d.rfind("EFFECT_", 0), std::string::npos) << p.name << ": " << d;
    EXPECT_EQ(objectsOnly.passes.size(), 2u);
    EXPECT_TRUE(objectsOnly.simulation.empty());
}

// A table past the driver's texture buffer is refused before anything is built, naming the table,
// its bytes and the limit: the largest here is the exact rings (equal spacing).
TEST(FramePlanTest, TablesPastTheTextureBufferLimitAreRefusedByName) {
    const auto t = tree();
    render::FrameRequest r = request(t);
    r.key.policy = terrain::LodPolicy::ErrorBounded;
    r.key.spacing = terrain::Spacing::Equal;
    const render::FramePlan plan = render::planFrame(r);
    const std::int64_t rings = plan.bytes(FrameBuffer::RingErrors);
    for (const render::PlannedBuffer& b : plan.buffers) EXPECT_LE(b.bytes, rings) << render::frameBufferName(b.id);
    gl::ContextInfo info;
    info.maxTextureBufferTexels = rings / 16;
    EXPECT_TRUE(render::tablesFit(plan, info));
    info.maxTextureBufferTexels = rings / 16 - 1;
    const auto refused = render::tablesFit(plan, info);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message, "the exact ring errors would take " + std::to_string(rings) +
                                           " bytes, past this driver's GL_MAX_TEXTURE_BUFFER_SIZE of " +
                                           std::to_string(rings / 16 - 1) +
                                           " texels of 16 bytes: draw the map in larger patches (--patch-texels)");
}

namespace {

// The error tables over a map in patches of `texels`: their bytes together and their largest.
std::pair<std::int64_t, std::int64_t> errorTableBytes(int side, int texels, int maxTessLevel) {
    const auto t = terrain::PatchTree::build(side, side, texels, 0);
    std::int64_t total = 0, largest = 0;
    for (const render::PlannedBuffer& b : render::planErrorTables(t, maxTessLevel, terrain::Spacing::Equal)) {
        total += b.bytes;
        largest = std::max(largest, b.bytes);
    }
    return {total, largest};
}

}  // namespace

// The default patch side is 12 texels on the shared maps and grows where a map's error tables
// would pass 2 GiB or the driver's texture-buffer limit: each side chosen is the smallest whose
// tables fit, checked against the planned tables themselves, smaller sides' not fitting.
TEST(FramePlanTest, PatchesAreFittedToTheMapSoItsTablesStayWithinTheirBudgetAndTheDriversLimit) {
    constexpr std::int64_t kLlvmpipeTexels = std::int64_t(1) << 27;  // llvmpipe's GL_MAX_TEXTURE_BUFFER_SIZE
    EXPECT_EQ(render::fittedPatchTexels(1025, 1025, 0, 64, kLlvmpipeTexels), 12);
    EXPECT_EQ(render::fittedPatchTexels(1201, 1201, 0, 64, kLlvmpipeTexels), 12);
    EXPECT_EQ(render::fittedPatchTexels(317, 460, 0, 64, kLlvmpipeTexels), 12);
    const auto fits = [&](int side, int texels, std::int64_t limit) {
        const auto [total, largest] = errorTableBytes(side, texels, 64);
        return total <= render::kErrorTableBudget && largest / 16 <= limit;
    };
    for (int side : {8193, 16800}) {
        const int fitted = render::fittedPatchTexels(side, side, 0, 64, kLlvmpipeTexels);
        EXPECT_GT(fitted, 12) << side;
        EXPECT_TRUE(fits(side, fitted, kLlvmpipeTexels)) << side << "^2 in " << fitted;
        for (int texels : render::kFittedPatchTexels) {
            if (texels < fitted) {
                EXPECT_FALSE(fits(side, texels, kLlvmpipeTexels)) << side << "^2 in " << texels;
            }
        }
    }
    // A driver whose table limit sets the side rather than the budget: the 16,800^2 map's largest
    // table in 48-texel patches is one texel past it.
    const std::int64_t limit = errorTableBytes(16800, 48, 64).second / 16 - 1;
    EXPECT_EQ(render::fittedPatchTexels(8193, 8193, 0, 64, kLlvmpipeTexels), 24);
    EXPECT_EQ(render::fittedPatchTexels(16800, 16800, 0, 64, kLlvmpipeTexels), 48);
    EXPECT_EQ(render::fittedPatchTexels(16800, 16800, 0, 64, limit), 64);
    // No side past the driver's tessellation limit (full resolution would be out of reach); where
    // none fits, the largest tried, which tablesFit() then refuses by name.
    EXPECT_EQ(render::fittedPatchTexels(16800, 16800, 0, 24, 1), 24);
    EXPECT_EQ(render::fittedPatchTexels(16800, 16800, 0, 64, 1), 64);
}
