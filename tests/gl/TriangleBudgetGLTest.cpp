// The triangle budget on the GPU: under a budget every policy's frame generates exactly the
// triangles predicted for the levels handed to the control shader, at most the budget; the knob
// binds where its own frame fits; and error-bounded LOD's reported bound holds, measured.
#include <gtest/gtest.h>

#include "engine/bench/FlightPath.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/render/Accuracy.h"
#include "engine/render/RingCapture.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

constexpr int kWidth = 160, kHeight = 120;

// The overview, and low over the ground along the benchmark's low flight, looking across.
std::vector<math::Camera> poses(const terrain::Heightmap& map) {
    std::vector<math::Camera> c{math::Camera::create(terrain::overviewCamera(map, double(kWidth) / kHeight, 50.0)).value()};
    const bench::FlightPath low = bench::FlightPath::low(map);
    for (double t : {0.0, low.duration() * 0.5}) {
        math::CameraDesc d = c.front().desc();
        d.eye = low.at(t).eye;
        d.target = low.at(t).target;
        d.near = 1.0;
        c.push_back(math::Camera::create(d).value());
    }
    return c;
}

class TriangleBudgetGLTest : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        mTerrain.emplace(test::realOrShipped());
        auto t = gl::OffscreenTarget::create(kWidth, kHeight, 0, true);
        ASSERT_TRUE(t) << t.error().message;
        mTarget.emplace(std::move(t).value());
        mTarget->bind();
    }

    render::FrameStats draw(test::TerrainRig& rig, const math::Camera& camera, const render::TerrainSettings& s) {
        mTarget->clear(0.6f, 0.7f, 0.8f);
        auto stats = rig.renderer.draw(camera, s);
        EXPECT_TRUE(stats) << stats.error().message;
        return stats ? stats.value() : render::FrameStats{};
    }

    std::optional<test::TestTerrain> mTerrain;
    std::optional<gl::OffscreenTarget> mTarget;
};

}  // namespace

TEST_F(TriangleBudgetGLTest, EveryPolicyGeneratesExactlyThePredictedTrianglesWithinTheBudget) {
    auto rig = test::terrainRig(mTerrain->map, 16, 0);
    ASSERT_TRUE(rig) << rig.error().message;
    for (LodPolicy policy : terrain::kLodPolicies)
        for (Spacing spacing : terrain::kSpacings)
            for (const math::Camera& camera : poses(mTerrain->map)) {
                const std::string what = std::string(terrain::lodPolicyName(policy)) + " " + std::string(terrain::spacingName(spacing)) +
                                         ", eye " + std::to_string(camera.desc().eye.y);
                render::TerrainSettings s;
                s.key = {render::Shading::Phong, spacing, policy, render::kEffectCulling | render::kEffectLevelCapture};
                s.knob = terrain::knobRange(policy).byDefault;
                s.viewportHeight = kHeight;
                const render::FrameStats own = draw(*rig.value(), camera, s);
                ASSERT_GT(own.counts.primitivesGenerated, 300) << what;
                // A third of the policy's own frame: the knob must give way.
                s.triangleBudget = own.counts.primitivesGenerated / 3;
                const render::FrameStats held = draw(*rig.value(), camera, s);
                EXPECT_EQ(held.binding, terrain::Binding::Budget) << what;
                ASSERT_TRUE(held.predictedGiven && held.predictedFromLevels) << what;
                EXPECT_EQ(held.counts.primitivesGenerated, *held.predictedGiven) << what;
                EXPECT_EQ(held.counts.primitivesGenerated, *held.predictedFromLevels) << what;
                EXPECT_LE(held.counts.primitivesGenerated, s.triangleBudget) << what;
                EXPECT_EQ(terrain::knobRange(policy).finer(held.knob, s.knob), s.knob) << what << ": knob " << held.knob;
                EXPECT_GE(held.budgetProbes, 2) << what;
                // A budget the knob's own frame fits: the knob binds, and the frame is still the predicted one.
                s.triangleBudget = own.counts.primitivesGenerated * 2;
                const render::FrameStats loose = draw(*rig.value(), camera, s);
                EXPECT_EQ(loose.binding, terrain::Binding::Knob) << what;
                EXPECT_EQ(loose.knob, s.knob) << what;
                EXPECT_EQ(loose.counts.primitivesGenerated, loose.predictedGiven.value_or(-1)) << what;
                EXPECT_LE(loose.counts.primitivesGenerated, s.triangleBudget) << what;
            }
}

// The bound a budgeted error-bounded frame reports is the knob it was drawn at: measured against
// the data it holds, as the unbudgeted policy's does (PolicyGLTest), with no floor under equal
// spacing at a segment per texel.
TEST_F(TriangleBudgetGLTest, ErrorBoundedReportsABoundThatTheMeasuredErrorKeeps) {
    const terrain::Heightmap& map = mTerrain->map;
    auto rig = test::terrainRig(map, 16, 0);
    ASSERT_TRUE(rig) << rig.error().message;
    auto mesh = render::captureDataMesh(test::contextInfo(), map, 16);
    ASSERT_TRUE(mesh) << mesh.error().message;
    const terrain::ReferenceHeights data(mesh.value());
    for (const math::Camera& camera : poses(map)) {
        render::TerrainSettings s;
        s.key = {render::Shading::Phong, Spacing::Equal, LodPolicy::ErrorBounded, render::kEffectCulling | render::kEffectWorldPosition};
        s.knob = 0.5f;
        s.viewportHeight = kHeight;
        const render::FrameStats own = draw(*rig.value(), camera, s);
        for (const std::int64_t budget : {own.counts.primitivesGenerated / 2, own.counts.primitivesGenerated / 8}) {
            s.triangleBudget = budget;
            const render::FrameStats held = draw(*rig.value(), camera, s);
            const std::string what = "eye " + std::to_string(camera.desc().eye.y) + ", budget " + std::to_string(budget);
            EXPECT_EQ(held.binding, terrain::Binding::Budget) << what;
            EXPECT_LE(held.counts.primitivesGenerated, budget) << what;
            const auto e = render::measureScreenError(mTarget->readWorldPosition(), mTarget->readDepth(), kWidth, kHeight,
                                                      render::lodView(camera, s), data);
            EXPECT_GT(e.measuredPixels, kWidth * kHeight / 10) << what;
            // 0.05 px for float rounding of world positions, as PolicyGLTest allows.
            EXPECT_LE(e.maxPx, held.knob + 0.05) << what << ": bound " << held.knob;
            EXPECT_GT(held.knob, s.knob) << what;
        }
    }
}
