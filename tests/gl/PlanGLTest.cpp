// The renderer follows its plan: after a frame, the live GL objects are exactly the planned
// buffers and textures, the compiled programs and stages, and the renderer's fixed few (vertex
// array, queries), whatever the effects; and the planned sizes of the error tables are the sizes
// of the tables built.
#include <optional>

#include <gtest/gtest.h>

#include "engine/gl/GlObject.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;

namespace {

class PlanGLTest : public test::GlTest {};

struct Frame {
    render::FramePlan plan;
    int created = 0;  // live GL objects the renderer and its frame added
    std::size_t programs = 0, stages = 0;  // in the cache after the frame
    std::optional<terrain::ErrorBounds> bounds;
};

// One frame of a new renderer over `map` on `programs` (a fresh cache unless given).
Frame drawOnce(const terrain::Heightmap& map, const render::TerrainSettings& s, render::ProgramCache* shared = nullptr) {
    auto target = gl::OffscreenTarget::create(160, 120, 0, s.key.effects & render::kEffectWorldPosition, false,
                                              s.key.effects & render::kEffectEdges);
    EXPECT_TRUE(target) << target.error().message;
    target.value().bind();
    target.value().clear(0.0f, 0.0f, 0.0f);
    const int before = gl::liveObjectCount();
    render::ProgramCache own;
    render::ProgramCache& programs = shared ? *shared : own;
    auto t = terrain::Terrain::create(map, 16, 0, test::contextInfo().maxTessLevel);
    EXPECT_TRUE(t) << t.error().message;
    auto r = render::TerrainRenderer::create(t.value(), test::contextInfo(), programs);
    EXPECT_TRUE(r) << r.error().message;
    if (s.key.effects & render::kEffectImagery) r.value().setImagery({"grey", 4, 4, std::vector<std::uint8_t>(64, 128), "", {}, {}});
    const auto camera = math::Camera::create(terrain::overviewCamera(map, 4.0 / 3.0, 50.0)).value();
    const auto stats = r.value().draw(camera, s);
    EXPECT_TRUE(stats) << stats.error().message;
    Frame f{r.value().plan(s), gl::liveObjectCount() - before, programs.size(), programs.compiledStages(), {}};
    if (t.value().bounds()) f.bounds = *t.value().bounds();
    return f;
}

// The GL objects of the planned buffers: a table is a buffer and its texture.
int bufferObjects(const render::FramePlan& plan) {
    int objects = 0;
    for (const render::PlannedBuffer& b : plan.buffers) objects += b.objects;
    return objects;
}

int unplanned(const Frame& f) { return f.created - int(bufferObjects(f.plan) + f.programs + f.stages); }

}  // namespace

TEST_F(PlanGLTest, TheLiveObjectsAreThePlannedOnes) {
    const terrain::Heightmap map = test::shippedHills();
    render::TerrainSettings plain;
    plain.key = {render::Shading::Phong, terrain::Spacing::FractionalOdd, terrain::LodPolicy::Distance, 0};
    plain.knob = 64.0f;
    plain.viewportHeight = 120;
    const int fixed = unplanned(drawOnce(map, plain));
    EXPECT_GE(fixed, 1);  // at least the vertex array
    std::vector<render::TerrainSettings> cases;
    for (const render::EffectInfo& e : render::kEffects) {
        if (e.bit == render::kEffectWireframe) continue;  // only as the overlay's program
        render::TerrainSettings s = plain;
        s.key.effects = e.bit == render::kEffectVertexCapture ? e.bit | render::kEffectLevelCapture : e.bit;
        cases.push_back(s);
    }
    render::TerrainSettings overlay = plain, bounded = plain;
    overlay.wireframeOverlay = true;
    bounded.key.policy = terrain::LodPolicy::ErrorBounded;
    bounded.knob = 2.0f;
    cases.push_back(overlay);
    cases.push_back(bounded);
    for (const render::TerrainSettings& s : cases) {
        const Frame f = drawOnce(map, s);
        EXPECT_EQ(unplanned(f), fixed) << s.key.name() << (s.wireframeOverlay ? " with the overlay" : "") << ": "
                                       << f.created << " objects for " << bufferObjects(f.plan) << " of planned buffers, "
                                       << f.programs << " programs, " << f.stages << " stages";
    }
    // Objects: their meshes' buffer is planned; their vertex array is the one object that is not
    // (as the terrain's is among the fixed few).
    render::TerrainSettings withObjects = plain;
    withObjects.objects = {{render::MeshKind::Sphere, glm::dmat4(1.0), glm::vec3(0.8f)},
                           {render::MeshKind::Cone, glm::dmat4(2.0), glm::vec3(0.5f)}};
    const Frame f = drawOnce(map, withObjects);
    EXPECT_TRUE(f.plan.has(render::FramePass::Objects));
    EXPECT_EQ(unplanned(f), fixed + 1) << f.created << " objects for " << bufferObjects(f.plan) << " of planned buffers";
}

TEST_F(PlanGLTest, PlannedTableSizesAreTheBuiltTables) {
    const terrain::Heightmap map = test::shippedHills();
    for (terrain::Spacing spacing : {terrain::Spacing::Equal, terrain::Spacing::FractionalEven}) {
        render::TerrainSettings s;
        s.key = {render::Shading::Phong, spacing, terrain::LodPolicy::ErrorBounded, render::kEffectCulling};
        s.knob = 2.0f;
        s.viewportHeight = 120;
        const Frame f = drawOnce(map, s);
        ASSERT_TRUE(f.bounds && f.bounds->hasTables());
        const terrain::ErrorBounds* b = &*f.bounds;
        using render::FrameBuffer;
        // In whole texels of four floats (render::tableBytes()).
        const auto bytes = [](std::size_t floats) { return (std::int64_t(floats) + 3) / 4 * 16; };
        EXPECT_EQ(f.plan.bytes(FrameBuffer::PatchBounds), bytes(b->patchBounds.size()));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::EdgeErrors), bytes(b->edgeError.size()));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::EdgeRanges), bytes(b->edgeMinMax.size() + b->edgeShift.size()));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::InteriorErrors), bytes(b->interiorError.size()));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::RingWindowErrors), bytes(b->ringWindowError.size()));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::Quarters), bytes(b->quarterError.size() + b->quarterMinMax.size()));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::RingErrors),
                  spacing == terrain::Spacing::Equal ? bytes(b->ringError.size() + b->subTexel.size()) : 16);
    }
}

// One cache per context: a second renderer (another terrain, the same frame) compiles and links
// nothing, and adds only its own buffers, vertex array and queries.
TEST_F(PlanGLTest, RenderersOnOneContextShareItsPrograms) {
    const terrain::Heightmap map = test::shippedHills();
    render::TerrainSettings s;
    s.key = {render::Shading::Gooch, terrain::Spacing::FractionalEven, terrain::LodPolicy::Distance, render::kEffectEdges};
    s.knob = 64.0f;
    s.viewportHeight = 120;
    render::ProgramCache programs;
    const Frame first = drawOnce(map, s, &programs);
    ASSERT_EQ(first.programs, 2u);  // the terrain program and the edges pass
    const int stages = int(first.stages), linked = int(first.programs);
    const Frame second = drawOnce(map, s, &programs);
    EXPECT_EQ(second.programs, first.programs);
    EXPECT_EQ(second.stages, first.stages);
    // The edges program's own two stages are deleted once linked, so only the terrain stages stay.
    EXPECT_EQ(second.created, first.created - linked - stages);
}
