// Whole-terrain frames: the driver's primitive count equals the prediction from the levels the
// control shader wrote, exactly; the CPU twin of the LOD reproduces those levels.
#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;
using terrain::Spacing;

namespace {

terrain::Heightmap hills() {
    auto map = terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", {0.02, 0.0, 30.0, 16384});
    EXPECT_TRUE(map) << map.error().message;
    return std::move(map).value();
}

struct View {
    const char* name;
    glm::dvec3 eye, target;
};

// Overview, low grazing view, close to the ground (levels reach the maximum), far away (levels 1).
std::vector<View> views(const terrain::Heightmap& map) {
    const auto o = terrain::overviewCamera(map, 4.0 / 3.0, 50.0);
    return {{"overview", o.eye, o.target},
            {"grazing", {-300.0, 700.0, 3900.0}, {7680.0, 300.0, 3800.0}},
            {"close", {3000.0, 1300.0, 2500.0}, {3600.0, 900.0, 3000.0}},
            {"far", {-200000.0, 90000.0, 200000.0}, {3840.0, 0.0, 3840.0}}};
}

const glm::mat4 kModels[] = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), {250.0f, -40.0f, -125.0f})};

class TerrainFrameGLTest : public test::GlTest, public ::testing::WithParamInterface<Spacing> {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        mMap.emplace(hills());
        auto renderer = render::TerrainRenderer::create(*mMap, test::contextInfo(), 32);
        ASSERT_TRUE(renderer) << renderer.error().message;
        mRenderer.emplace(std::move(renderer).value());
        auto target = gl::OffscreenTarget::create(128, 96, 0);
        ASSERT_TRUE(target) << target.error().message;
        mTarget.emplace(std::move(target).value());
        mTarget->bind();
        mSettings.key = {render::Shading::Phong, GetParam(), terrain::LodPolicy::Distance, render::kEffectLevelCapture};
        mSettings.viewportHeight = 96;
        mSettings.knob = 128.0f;
    }

    math::Camera camera(const View& v) const {
        math::CameraDesc d = terrain::overviewCamera(*mMap, 4.0 / 3.0, 50.0);
        d.eye = v.eye;
        d.target = v.target;
        d.far = 1e6;
        return math::Camera::create(d).value();
    }

    render::FrameStats draw(const math::Camera& c) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        auto stats = mRenderer->draw(c, mSettings);
        EXPECT_TRUE(stats) << stats.error().message;
        return stats ? stats.value() : render::FrameStats{};
    }

    std::optional<terrain::Heightmap> mMap;
    std::optional<render::TerrainRenderer> mRenderer;
    std::optional<gl::OffscreenTarget> mTarget;
    render::TerrainSettings mSettings;
};

}  // namespace

TEST_P(TerrainFrameGLTest, MeasuredCountEqualsPredictionFromReadBackLevels) {
    for (const View& v : views(*mMap)) {
        for (const glm::mat4& model : kModels) {
            mSettings.modelToWorld = model;
            const render::FrameStats s = draw(camera(v));
            ASSERT_TRUE(s.predictedFromLevels) << v.name;
            EXPECT_EQ(s.counts.primitivesGenerated, *s.predictedFromLevels) << v.name;
            EXPECT_GT(s.counts.primitivesGenerated, 0) << v.name;
            if (s.counts.tcsPatches) {
                EXPECT_EQ(*s.counts.tcsPatches, s.patches) << v.name;
            }
        }
    }
}

TEST_P(TerrainFrameGLTest, CpuTwinLevelsMatchTheGpuAndPredictTheTotal) {
    for (const View& v : views(*mMap)) {
        for (const glm::mat4& model : kModels) {
            mSettings.modelToWorld = model;
            const math::Camera c = camera(v);
            const render::FrameStats s = draw(c);
            const auto gpu = mRenderer->capturedLevels();
            const auto cpu = terrain::computeLevels(mRenderer->grid(), *mMap, mRenderer->lodParams(c, mSettings),
                                                    render::TerrainRenderer::lodView(c, mSettings),
                                                    mRenderer->builtErrorBounds());
            ASSERT_EQ(gpu.size(), cpu.size());
            // Same float expressions on both sides; llvmpipe may fuse a multiply-add or round a
            // square root or division differently: a few ulps over a dozen operations, so 1e-5
            // relative is ample while any difference in the formula would be far larger.
            float worst = 0.0f;
            for (std::size_t p = 0; p < gpu.size(); ++p) {
                for (int i = 0; i < 4; ++i)
                    worst = std::max(worst, std::fabs(gpu[p].outer[i] - cpu[p].outer[i]) / gpu[p].outer[i]);
                for (int i = 0; i < 2; ++i)
                    worst = std::max(worst, std::fabs(gpu[p].inner[i] - cpu[p].inner[i]) / gpu[p].inner[i]);
            }
            EXPECT_LE(worst, 1e-5f) << v.name;
            // A level within that tolerance of a rounding step can change one edge's segment
            // count, moving the total by a few triangles: the totals agree within 1%.
            const auto cpuTotal = terrain::predictTriangles(cpu, GetParam(), mRenderer->maxLevel());
            const double measured = static_cast<double>(s.counts.primitivesGenerated);
            EXPECT_LE(std::fabs(static_cast<double>(cpuTotal) - measured), 0.01 * measured) << v.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllSpacings, TerrainFrameGLTest,
                         ::testing::Values(Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd),
                         [](const auto& info) { return std::string(terrain::spacingName(info.param)); });
