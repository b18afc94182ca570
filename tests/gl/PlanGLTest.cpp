// The renderer follows its plan: after a frame, the live GL objects are exactly the planned
// buffers and textures, the compiled programs and stages, and the renderer's fixed few (vertex
// array, queries), whatever the effects; and the planned sizes of the error tables are the sizes
// of the tables built.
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
    std::size_t programs = 0, stages = 0;
};

Frame drawOnce(const terrain::Heightmap& map, const render::TerrainSettings& s, render::TerrainRenderer* keep = nullptr) {
    auto target = gl::OffscreenTarget::create(160, 120, 0, s.key.effects & render::kEffectWorldPosition, false,
                                              s.key.effects & render::kEffectEdges);
    EXPECT_TRUE(target) << target.error().message;
    target.value().bind();
    target.value().clear(0.0f, 0.0f, 0.0f);
    const int before = gl::liveObjectCount();
    auto r = render::TerrainRenderer::create(map, test::contextInfo(), 16, 0);
    EXPECT_TRUE(r) << r.error().message;
    const auto camera = math::Camera::create(terrain::overviewCamera(map, 4.0 / 3.0, 50.0)).value();
    const auto stats = r.value().draw(camera, s);
    EXPECT_TRUE(stats) << stats.error().message;
    Frame f{r.value().plan(s), gl::liveObjectCount() - before, r.value().compiledPrograms(), r.value().compiledStages()};
    if (keep) *keep = std::move(r).value();
    return f;
}

int unplanned(const Frame& f) { return f.created - int(f.plan.buffers.size() + f.programs + f.stages); }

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
                                       << f.created << " objects for " << f.plan.buffers.size() << " planned buffers, "
                                       << f.programs << " programs, " << f.stages << " stages";
    }
}

TEST_F(PlanGLTest, PlannedTableSizesAreTheBuiltTables) {
    const terrain::Heightmap map = test::shippedHills();
    for (terrain::Spacing spacing : {terrain::Spacing::Equal, terrain::Spacing::FractionalEven}) {
        render::TerrainSettings s;
        s.key = {render::Shading::Phong, spacing, terrain::LodPolicy::ErrorBounded, render::kEffectCulling};
        s.knob = 2.0f;
        s.viewportHeight = 120;
        render::TerrainRenderer r;
        const Frame f = drawOnce(map, s, &r);
        const terrain::ErrorBounds* b = r.builtErrorBounds();
        ASSERT_TRUE(b && b->hasTables());
        using render::FrameBuffer;
        const auto bytes = [](const std::vector<float>& v) { return std::int64_t(v.size() * sizeof(float)); };
        EXPECT_EQ(f.plan.bytes(FrameBuffer::PatchBounds), bytes(b->patchBounds));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::EdgeErrors), bytes(b->edgeError));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::EdgeRanges), bytes(b->edgeMinMax));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::InteriorErrors), bytes(b->interiorError));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::RingWindowErrors), bytes(b->ringWindowError));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::Quarters), bytes(b->quarterError) + bytes(b->quarterMinMax));
        EXPECT_EQ(f.plan.bytes(FrameBuffer::RingErrors), spacing == terrain::Spacing::Equal ? bytes(b->ringError) : 4);
    }
}
