// Watertightness to the last bit: transform feedback captures every tessellated vertex, and the
// vertices on each shared edge must be the same bits in both patches, for every spacing mode,
// every LOD policy and several cameras.
#include <vector>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"
#include "tests/stability/Watertight.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

struct Case {
    LodPolicy policy;
    float knob;
};

class SharedEdgeGLTest : public test::GlTest, public ::testing::WithParamInterface<Spacing> {};

}  // namespace

namespace {

void expectWatertightEverywhere(const terrain::Heightmap& map, Spacing spacing, const std::vector<Case>& cases) {
    auto renderer = render::TerrainRenderer::create(map, test::contextInfo(), 32);
    ASSERT_TRUE(renderer) << renderer.error().message;
    auto target = gl::OffscreenTarget::create(96, 72, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    const glm::dvec3 e = terrain::worldExtent(map);

    const glm::dvec3 eyes[] = {{-0.25 * e.x, 2500.0, 1.25 * e.z}, {0.3 * e.x, 900.0, 0.7 * e.z}, {0.55 * e.x, 1400.0, 0.45 * e.z}};
    for (const Case& c : cases) {
        for (const glm::dvec3& eye : eyes) {
            math::CameraDesc d = terrain::overviewCamera(map, 4.0 / 3.0, 50.0);
            d.eye = eye;
            render::TerrainSettings s;
            s.key = {render::Shading::Phong, spacing, c.policy, 0};
            s.knob = c.knob;
            s.viewportHeight = 72;
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            test::expectWatertight(renderer.value(), math::Camera::create(d).value(), s,
                                   std::string(terrain::lodPolicyName(c.policy)) + " eye " + std::to_string(eye.x));
        }
    }
}

}  // namespace

TEST_P(SharedEdgeGLTest, SharedEdgeVerticesAreBitIdenticalInBothPatches) {
    expectWatertightEverywhere(test::shippedHills(), GetParam(),
                               {{LodPolicy::Uniform, 11.3f}, {LodPolicy::Distance, 160.0f}, {LodPolicy::EdgePixels, 3.0f},
                                {LodPolicy::ErrorBounded, 2.0f}});
}

// Texels 30 m east by 45 m south: the x and z spacings take different paths through the
// evaluation shader and the policies, and every shared edge must still match bit for bit.
TEST_P(SharedEdgeGLTest, NonSquareTexelsShareEdgesBitForBit) {
    expectWatertightEverywhere(test::shippedHillsNonSquare(), GetParam(),
                               {{LodPolicy::EdgePixels, 3.0f}, {LodPolicy::ErrorBounded, 2.0f}});
}

INSTANTIATE_TEST_SUITE_P(AllSpacings, SharedEdgeGLTest,
                         ::testing::Values(Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd),
                         [](const auto& info) { return std::string(terrain::spacingName(info.param)); });
