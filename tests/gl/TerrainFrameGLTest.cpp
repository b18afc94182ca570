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
    auto map = terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", terrain::squareTexels(0.02, 0.0, 30.0, 16384));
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
        auto renderer = test::terrainRig(*mMap, 32);
        ASSERT_TRUE(renderer) << renderer.error().message;
        mRig = std::move(renderer).value();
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
        auto stats = mRig->renderer.draw(c, mSettings);
        EXPECT_TRUE(stats) << stats.error().message;
        return stats ? stats.value() : render::FrameStats{};
    }

    std::optional<terrain::Heightmap> mMap;
    std::unique_ptr<test::TerrainRig> mRig;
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
            const auto gpu = mRig->renderer.capturedLevels();
            const auto cpu = mRig->terrain.levels(mRig->renderer.drawnPatches(), render::lodParams(c, mSettings, mRig->renderer.maxLevel()),
                                                  render::lodView(c, mSettings));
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
            const auto cpuTotal = terrain::predictTriangles(cpu, GetParam(), mRig->renderer.maxLevel());
            const double measured = static_cast<double>(s.counts.primitivesGenerated);
            EXPECT_LE(std::fabs(static_cast<double>(cpuTotal) - measured), 0.01 * measured) << v.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllSpacings, TerrainFrameGLTest,
                         ::testing::Values(Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd),
                         [](const auto& info) { return std::string(terrain::spacingName(info.param)); });

// The evaluation shader's normals equal Heightmap::normalAt() at every texel, the border included:
// one segment per texel puts a vertex on each, and a surface that slopes and curves at every
// border makes a halved border gradient (clamped samples) show. 1e-5: the GPU's bilinear
// lookups at texel centres are exact, so only normalize() rounds.
class TerrainNormalGLTest : public test::GlTest {};

TEST_F(TerrainNormalGLTest, VertexNormalsEqualTheCpuNormalsAtEveryTexelBorderIncluded) {
    constexpr int kSize = 17;
    std::vector<float> heights;
    for (int z = 0; z < kSize; ++z)
        for (int x = 0; x < kSize; ++x) heights.push_back(0.5f * float(x * x) + 3.0f * float(z) - 0.2f * float(z * z));
    const auto map = terrain::Heightmap::fromSamples(kSize, kSize, heights, terrain::squareTexels(1.0, 0.0, 10.0, 16384), "bowl").value();
    auto renderer = test::terrainRig(map, 8);
    ASSERT_TRUE(renderer) << renderer.error().message;
    auto target = gl::OffscreenTarget::create(32, 32, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    render::TerrainSettings s;
    s.key = {render::Shading::Phong, Spacing::Equal, terrain::LodPolicy::Uniform,
             render::kEffectVertexCapture | render::kEffectLevelCapture};
    s.knob = 8.0f;
    s.viewportHeight = 32;
    s.cameraRelative = false;  // captured positions in model space: texel = position / texel size
    const auto camera = math::Camera::create(terrain::overviewCamera(map, 1.0, 50.0)).value();
    const auto stats = renderer.value()->renderer.draw(camera, s);
    ASSERT_TRUE(stats) << stats.error().message;
    const auto vertices = renderer.value()->renderer.capturedVertices(stats.value().counts.primitivesGenerated);
    ASSERT_EQ(vertices.size(), std::size_t(2 * 2 * 8 * 8 * 2 * 3));
    int border = 0;
    for (const render::CapturedVertex& v : vertices) {
        const float fx = v.world.x / 10.0f, fz = v.world.z / 10.0f;
        const int x = static_cast<int>(std::lround(fx)), z = static_cast<int>(std::lround(fz));
        ASSERT_EQ(float(x), fx) << "a vertex off the texel grid";
        ASSERT_EQ(float(z), fz);
        const glm::vec3 cpu = map.normalAt(x, z);
        EXPECT_NEAR(v.normal.x, cpu.x, 1e-5f) << x << "," << z;
        EXPECT_NEAR(v.normal.y, cpu.y, 1e-5f) << x << "," << z;
        EXPECT_NEAR(v.normal.z, cpu.z, 1e-5f) << x << "," << z;
        border += x == 0 || z == 0 || x == kSize - 1 || z == kSize - 1;
    }
    EXPECT_GT(border, 0);
}
