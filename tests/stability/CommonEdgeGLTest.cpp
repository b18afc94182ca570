// Watertight to the last bit, seen on screen (after the conformance suites' common_edge tests):
// with kEffectEdgeNudge every vertex moves by the parity of its coordinates' bits, so a shared edge
// whose two patches disagree in one bit opens a gap. From poses whose frame the terrain fills, no
// background pixel may show: for every spacing, every policy, with and without patch culling, on
// real terrain. A deliberate one-bit break shows that the test sees such a gap.
#include <cmath>
#include <cstdint>
#include <random>

#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/render/ImageFile.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"
#include "tests/support/Scratch.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

constexpr int kWidth = 128, kHeight = 96, kPoses = 24;

// Poses over the middle of the map, 65 to 90 degrees down, high enough to see a few patches and
// low enough to see no horizon and no map border (checked: the frame without the nudge must be
// fully covered).
std::vector<math::Camera> poses(const terrain::Heightmap& map) {
    std::mt19937 random(20261214);
    const auto unit = [&] { return double(random()) / 4294967296.0; };
    const glm::dvec3 e = terrain::worldExtent(map);
    std::vector<math::Camera> c;
    for (int i = 0; i < kPoses; ++i) {
        math::CameraDesc d;
        d.eye = {e.x * (0.4 + 0.2 * unit()), 0.0, e.z * (0.4 + 0.2 * unit())};
        d.eye.y = map.maxHeight() + e.x * (0.1 + 0.1 * unit());
        const double pitch = glm::radians(65.0 + 25.0 * unit()), yaw = 6.283185307 * unit();
        d.target = d.eye + glm::dvec3(std::cos(pitch) * std::cos(yaw), -std::sin(pitch), std::cos(pitch) * std::sin(yaw));
        d.fovYDegrees = 50.0;
        d.aspect = double(kWidth) / kHeight;
        d.near = 1.0;
        d.far = e.x * 4.0;
        c.push_back(math::Camera::create(d).value());
    }
    return c;
}

class CommonEdgeGLTest : public test::GlTest, public ::testing::WithParamInterface<Spacing> {
protected:
    void SetUp() override {
        GlTest::SetUp();
        mTerrain.emplace(test::realOrShipped());
        auto r = test::terrainRig(mTerrain->map, 32);
        ASSERT_TRUE(r) << r.error().message;
        mRig = std::move(r).value();
        auto t = gl::OffscreenTarget::create(kWidth, kHeight, 0);
        ASSERT_TRUE(t);
        mTarget.emplace(std::move(t.value()));
        mTarget->bind();
    }

    // Pixels left at the background colour, which no shading produces. A frame that shows any
    // where it should not is kept in the test's scratch directory, and the first such pixel is named.
    int backgroundPixels(const math::Camera& camera, const render::TerrainSettings& s, bool expectNone = true) {
        mTarget->clear(1.0f, 0.0f, 1.0f);
        const auto stats = mRig->renderer.draw(camera, s);
        EXPECT_TRUE(stats) << stats.error().message;
        const auto rgba = mTarget->readRgba8();
        int n = 0, first = -1;
        for (std::size_t i = 0; i < rgba.size(); i += 4)
            if (rgba[i] == 255 && rgba[i + 1] == 0 && rgba[i + 2] == 255 && n++ == 0) first = static_cast<int>(i / 4);
        if (n > 0 && expectNone) {
            const auto path = test::artefact("frame" + std::to_string(mFailures++) + ".png");
            ADD_FAILURE() << s.key.name() << ": " << n << " background pixels, the first at (" << first % kWidth << ", "
                          << first / kWidth << "); frame written to " << path.string();
            (void)render::writeRgba8(path, {kWidth, kHeight, rgba});
        }
        return n;
    }

    render::TerrainSettings settings(LodPolicy policy, float knob, std::uint32_t effects) const {
        render::TerrainSettings s;
        s.key = {render::Shading::Phong, GetParam(), policy, effects};
        s.knob = knob;
        s.viewportHeight = kHeight;
        // Half a texel each way: a gap of 1 texel between disagreeing patches, 2 to 4 pixels at
        // these distances, so no gap falls between pixel centres.
        s.edgeNudge.texels = 0.5f;
        s.shading.lightPosition = terrain::northWestLight(mTerrain->map);
        return s;
    }

    int mFailures = 0;
    std::optional<test::TestTerrain> mTerrain;
    std::unique_ptr<test::TerrainRig> mRig;
    std::optional<gl::OffscreenTarget> mTarget;
};

TEST_P(CommonEdgeGLTest, NoBackgroundShowsThroughNudgedSharedEdges) {
    struct Case {
        LodPolicy policy;
        float knob;
    };
    // Fractional knobs, so the fractional spacings really produce unequal segments.
    const Case cases[] = {{LodPolicy::Uniform, 9.3f}, {LodPolicy::Distance, 230.0f}, {LodPolicy::EdgePixels, 3.7f},
                          {LodPolicy::ErrorBounded, 0.8f}};
    int pose = 0;
    for (const math::Camera& camera : poses(mTerrain->map)) {
        const std::string where = mTerrain->name + " pose " + std::to_string(pose);
        ASSERT_EQ(backgroundPixels(camera, settings(LodPolicy::Uniform, 4.0f, 0)), 0)
            << where << ": the pose sees past the terrain, so it cannot test for gaps";
        for (const Case& c : cases) {
            // Culling on in every other pose: a culled patch that should be seen leaves background too.
            const std::uint32_t effects = render::kEffectEdgeNudge | (pose % 2 ? render::kEffectCulling : 0u);
            EXPECT_EQ(backgroundPixels(camera, settings(c.policy, c.knob, effects)), 0)
                << where << " " << terrain::lodPolicyName(c.policy) << (pose % 2 ? " with culling" : "");
        }
        ++pose;
    }
}

// The same with a tree of patch sizes from 16 texels up: 2:1 joins must close as tightly.
TEST_P(CommonEdgeGLTest, NoBackgroundShowsThroughNudgedJoinsOfMixedPatchSizes) {
    auto r = test::terrainRig(mTerrain->map, 16, 0);
    ASSERT_TRUE(r) << r.error().message;
    mRig = std::move(r).value();
    const std::pair<LodPolicy, float> cases[] = {{LodPolicy::Distance, 90.0f}, {LodPolicy::EdgePixels, 3.7f}, {LodPolicy::ErrorBounded, 0.8f}};
    int pose = 0, joins = 0;
    for (const math::Camera& camera : poses(mTerrain->map)) {
        if (pose++ % 3) continue;  // every third pose: the tree's frames are the slow part
        for (const auto& [policy, knob] : cases) {
            EXPECT_EQ(backgroundPixels(camera, settings(policy, knob, render::kEffectEdgeNudge | render::kEffectCulling)), 0)
                << mTerrain->name << " pose " << pose - 1 << " " << terrain::lodPolicyName(policy);
            for (const terrain::PatchNode& n : mRig->renderer.drawnPatches())
                for (int j : n.join) joins += j > 0;
        }
    }
    EXPECT_GT(joins, 0) << "no frame joined two patch sizes";
}

// The same with the heights in tiles of at most 64 texels, so that shared edges, 2:1 joins and
// the nudged vertices beside them straddle the tiles' seams.
TEST_P(CommonEdgeGLTest, NoBackgroundShowsThroughNudgedEdgesOfTiledHeights) {
    auto r = test::terrainRig(mTerrain->map, 16, 0, nullptr, 64);
    ASSERT_TRUE(r) << r.error().message;
    mRig = std::move(r).value();
    ASSERT_GT(mRig->renderer.heightTiles().layers(), 1);
    const std::pair<LodPolicy, float> cases[] = {{LodPolicy::Uniform, 9.3f}, {LodPolicy::Distance, 90.0f}, {LodPolicy::ErrorBounded, 0.8f}};
    int pose = 0;
    for (const math::Camera& camera : poses(mTerrain->map)) {
        if (pose++ % 3) continue;  // every third pose, as for the tree above
        for (const auto& [policy, knob] : cases)
            EXPECT_EQ(backgroundPixels(camera, settings(policy, knob, render::kEffectEdgeNudge | render::kEffectCulling)), 0)
                << mTerrain->name << " tiled, pose " << pose - 1 << " " << terrain::lodPolicyName(policy);
    }
}

TEST_P(CommonEdgeGLTest, OneFlippedBitOnSharedEdgesOpensVisibleGaps) {
    auto s = settings(LodPolicy::Uniform, 9.3f, render::kEffectEdgeNudge);
    s.edgeNudge.breakLowestBit = true;
    const math::Camera camera = poses(mTerrain->map).front();
    // Gaps along the shared edges in view: about half of each edge's vertices move apart.
    EXPECT_GT(backgroundPixels(camera, s, false), 100);
}

INSTANTIATE_TEST_SUITE_P(AllSpacings, CommonEdgeGLTest,
                         ::testing::Values(Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd));

}  // namespace
