// LOD policies on the GPU: levels read back equal the CPU twin's; culled patches generate nothing;
// error-bounded LOD keeps the measured screen-space error within its target.
#include <algorithm>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "engine/bench/FlightPath.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/math/Perspective.h"
#include "engine/render/Accuracy.h"
#include "engine/render/RingCapture.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;
using terrain::LodPolicy;
using terrain::Spacing;

namespace {

constexpr int kWidth = 160, kHeight = 120;

std::vector<math::Camera> cameras(const terrain::Heightmap& map) {
    const glm::dvec3 e = terrain::worldExtent(map);
    const double top = map.maxHeight();
    std::vector<math::CameraDesc> d(3, terrain::overviewCamera(map, double(kWidth) / kHeight, 50.0));
    d[1].eye = {e.x * 0.2, top + e.x * 0.08, e.z * 0.9};  // low over the terrain, looking across it
    d[1].target = {e.x * 0.7, map.minHeight(), e.z * 0.4};
    d[2].eye = {e.x * 0.5, top + e.x * 0.02, e.z * 0.5};  // close above the highest ground, looking down
    d[2].target = {e.x * 0.55, map.minHeight(), e.z * 0.6};
    std::vector<math::Camera> c;
    for (auto& desc : d) {
        desc.far = e.x * 20.0;
        c.push_back(math::Camera::create(desc).value());
    }
    return c;
}

class PolicyGLTest : public test::GlTest {
protected:
    void SetUp() override {
        test::GlTest::SetUp();
        mTerrain.emplace(test::realOrShipped());
        auto r = test::terrainRig(mTerrain->map, 64);
        ASSERT_TRUE(r) << r.error().message;
        mRig = std::move(r).value();
        auto t = gl::OffscreenTarget::create(kWidth, kHeight, 0, true);
        ASSERT_TRUE(t) << t.error().message;
        mTarget.emplace(std::move(t).value());
        mTarget->bind();
    }

    render::FrameStats draw(const math::Camera& camera, const render::TerrainSettings& s) {
        mTarget->clear(0.6f, 0.7f, 0.8f);
        auto stats = mRig->renderer.draw(camera, s);
        EXPECT_TRUE(stats) << stats.error().message;
        return stats ? stats.value() : render::FrameStats{};
    }

    render::TerrainSettings settings(LodPolicy policy, float knob, std::uint32_t effects) const {
        render::TerrainSettings s;
        s.key = {render::Shading::Phong, Spacing::FractionalOdd, policy, effects};
        s.knob = knob;
        s.viewportHeight = kHeight;
        return s;
    }

    /// Every frame of `poses` within target + the full-resolution floor under the guarded
    /// measure, at each patch tree (base size, levels) and every spacing, with no holes.
    void expectWithinTarget(const terrain::Heightmap& map, const std::string& name, const std::vector<math::Camera>& poses,
                            std::initializer_list<std::pair<int, int>> trees, std::initializer_list<float> targets,
                            terrain::ErrorReference reference);

    std::optional<test::TestTerrain> mTerrain;
    std::unique_ptr<test::TerrainRig> mRig;
    std::optional<gl::OffscreenTarget> mTarget;
};

}  // namespace

TEST_F(PolicyGLTest, GpuLevelsEqualTheCpuTwinForEveryPolicy) {
    const std::pair<LodPolicy, float> policies[] = {
        {LodPolicy::Uniform, 7.5f}, {LodPolicy::Distance, 300.0f}, {LodPolicy::EdgePixels, 6.0f}, {LodPolicy::ErrorBounded, 1.0f}};
    int totalCulled = 0, totalJoins = 0, subTexelJoins = 0;
    // The fixture's fixed grid, then a tree of sizes from 16 texels up with its 2:1 joins, against
    // the data and against the surface (whose tables reach finer than a segment per texel, where
    // the sub-texel joins are).
    using terrain::ErrorReference;
    for (const auto& [levels, reference] : {std::pair{1, ErrorReference::Data}, {0, ErrorReference::Data}, {0, ErrorReference::Surface}}) {
    if (levels == 0) {
        auto r = test::terrainRig(mTerrain->map, 16, 0, nullptr, 0, 0, reference);
        ASSERT_TRUE(r) << r.error().message;
        mRig = std::move(r).value();
    }
    // Equal spacing takes error-bounded LOD's exact-ring rule, the fractional ones its window rule.
    for (Spacing spacing : {Spacing::Equal, Spacing::FractionalOdd})
    for (const auto& [policy, knob] : policies) {
        for (const math::Camera& c : cameras(mTerrain->map)) {
            auto s = settings(policy, knob, render::kEffectLevelCapture | render::kEffectCulling);
            s.key.spacing = spacing;
            const render::FrameStats stats = draw(c, s);
            EXPECT_EQ(stats.counts.primitivesGenerated, stats.predictedFromLevels.value_or(-1)) << terrain::lodPolicyName(policy);
            const auto gpu = mRig->renderer.capturedLevels();
            const auto cpu = mRig->terrain.levels(mRig->renderer.drawnPatches(), render::lodParams(c, s, mRig->renderer.maxLevel()),
                                                  render::lodView(c, s));
            // The core issue's tolerance: 1e-5 relative for the continuous policies. Error-bounded
            // picks integers by comparing a product with the target, so a product within rounding
            // of the target may flip one level: at most 1% of them may differ, by one step.
            int differing = 0, culled = 0;
            for (std::size_t p = 0; p < gpu.size(); ++p) {
                // The same patches culled, patch by patch, under every policy.
                EXPECT_EQ(gpu[p].outer[0] == 0.0f, cpu[p].outer[0] == 0.0f) << terrain::lodPolicyName(policy) << " patch " << p;
                culled += cpu[p].outer[0] == 0.0f;
                for (int i = 0; i < 6; ++i) {
                    const float g = i < 4 ? gpu[p].outer[i] : gpu[p].inner[i - 4];
                    const float k = i < 4 ? cpu[p].outer[i] : cpu[p].inner[i - 4];
                    if (policy == LodPolicy::ErrorBounded) {
                        differing += g != k;
                        EXPECT_LE(std::fabs(g - k), 2.0f);
                    } else {
                        EXPECT_LE(std::fabs(g - k), 1e-5f * std::max(1.0f, g)) << terrain::lodPolicyName(policy) << " patch " << p;
                    }
                }
            }
            EXPECT_LE(differing, static_cast<int>(gpu.size() * 6 / 100)) << terrain::lodPolicyName(policy);
            // Patches finer than a segment per texel beside an edge of another level: the
            // sub-texel bound's branch of both twins.
            for (std::size_t p = 0; p < gpu.size(); ++p) {
                const int texels = mRig->terrain.tree().levels[std::size_t(mRig->renderer.drawnPatches()[p].level)].patchTexels;
                const auto& l = cpu[p];
                subTexelJoins += policy == LodPolicy::ErrorBounded && spacing == Spacing::Equal && l.inner[0] > float(texels) &&
                                 (l.outer[0] != l.inner[0] || l.outer[1] != l.inner[0] || l.outer[2] != l.inner[0] || l.outer[3] != l.inner[0]);
            }
            totalCulled += culled;
            for (const terrain::PatchNode& n : mRig->renderer.drawnPatches())
                for (int j : n.join) totalJoins += levels == 0 && j != 0;
        }
    }
    }
    EXPECT_GT(totalCulled, 0) << "no pose culls anything: the per-patch comparison compares nothing";
    EXPECT_GT(totalJoins, 0) << "no frame of the tree joins two sizes";
    EXPECT_GT(subTexelJoins, 0) << "no sub-texel patch joins an edge of another level";
}

TEST_F(PolicyGLTest, CulledPatchesGenerateNothing) {
    const auto c = cameras(mTerrain->map);
    const auto s = settings(LodPolicy::Uniform, 4.0f, render::kEffectLevelCapture | render::kEffectCulling);
    // The low camera sees only part of the map: some patches are culled, and the count still
    // equals the prediction, in which culled patches count zero.
    const render::FrameStats partial = draw(c[1], s);
    EXPECT_GT(partial.patchesCulled.value_or(0), 0);
    EXPECT_LT(partial.patchesCulled.value_or(0), partial.patches);
    EXPECT_EQ(partial.counts.primitivesGenerated, partial.predictedFromLevels.value_or(-1));
    const std::int64_t perPatch = terrain::predictQuadTriangles({{4, 4, 4, 4}, {4, 4}}, Spacing::FractionalOdd, 64);
    EXPECT_LT(partial.counts.primitivesGenerated, perPatch * partial.patches);

    // Looking away from the terrain: everything is culled, nothing is generated.
    math::CameraDesc away = c[0].desc();
    away.target = away.eye + (away.eye - away.target);
    const render::FrameStats none = draw(math::Camera::create(away).value(), s);
    EXPECT_EQ(none.patchesCulled.value_or(-1), none.patches);
    EXPECT_EQ(none.counts.primitivesGenerated, 0);
}

void PolicyGLTest::expectWithinTarget(const terrain::Heightmap& map, const std::string& name,
                                      const std::vector<math::Camera>& poses, std::initializer_list<std::pair<int, int>> trees,
                                      std::initializer_list<float> targets, terrain::ErrorReference reference) {
    const bool data = reference == terrain::ErrorReference::Data;
    for (const auto& [patchTexels, levels] : trees) {
        auto r = test::terrainRig(map, patchTexels, levels, nullptr, 0, 0, reference);
        ASSERT_TRUE(r);
        auto mesh = render::captureDataMesh(test::contextInfo(), map, patchTexels);
        ASSERT_TRUE(mesh) << mesh.error().message;
        const terrain::ReferenceHeights truth = data ? terrain::ReferenceHeights(mesh.value()) : terrain::ReferenceHeights(map);
        for (Spacing spacing : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd})
            for (const math::Camera& c : poses) {
                const std::string what = std::string(terrain::errorReferenceName(reference)) + ": " + name + " " + std::to_string(patchTexels) + " texels, " + std::to_string(levels) + " levels, " +
                                         std::string(terrain::spacingName(spacing)) + ", eye " + std::to_string(c.desc().eye.y);
                // Against the surface, the floor: the full-resolution triangulation's own departure
                // from the bilinear surface; the tables are exact at texels, the floor covers
                // between them. Against the data there is none: the bound holds as it is. Equal
                // spacing at one segment per texel: every texel a vertex. A spacing that cannot
                // reach that (fractional odd: 63 segments on 64 texels) has its floor at its finest.
                const int finest = terrain::levelRange(spacing, test::contextInfo().maxTessLevel).last;
                auto full = settings(LodPolicy::Uniform, float(std::min(patchTexels, finest)), render::kEffectWorldPosition);
                full.key.spacing = finest < patchTexels ? spacing : Spacing::Equal;
                mTarget->clear(0.6f, 0.7f, 0.8f);
                ASSERT_TRUE(r.value()->renderer.draw(c, full));
                const auto reference = mTarget->readWorldPosition();
                const auto floor = render::measureScreenError(reference, mTarget->readDepth(), kWidth, kHeight,
                                                              render::lodView(c, full), truth);
                ASSERT_GT(floor.coveredPixels, kWidth * kHeight / 10) << what;
                // A spacing whose levels cannot be the patch's texels (fractional odd on even
                // patches) stops short of a segment per texel where the target asks for more: a
                // base patch takes the finest level its table measures (finer counts put no vertex
                // on every texel), so its floor is that level's error, which it then draws.
                const int reach = patchTexels - ((spacing == Spacing::FractionalOdd) == (patchTexels % 2 == 0) && spacing != Spacing::Equal);
                double allowance = floor.maxPx;
                if (data && reach == patchTexels) {
                    // The data's own mesh against itself: no error but float rounding of world
                    // positions, once a point the rasterizer slid along its ray off its triangle
                    // is an artefact (shaders/terrain/terrain.glsl).
                    EXPECT_LE(floor.maxPx, 0.05) << what << ": " << floor.artefactPixels << " artefacts, the largest at "
                                                 << floor.artefactMaxPx << " px";
                    allowance = 0.0;
                }
                if (reach < patchTexels) {
                    auto finestBelow = settings(LodPolicy::Uniform, float(reach), render::kEffectWorldPosition);
                    finestBelow.key.spacing = spacing;
                    mTarget->clear(0.6f, 0.7f, 0.8f);
                    ASSERT_TRUE(r.value()->renderer.draw(c, finestBelow));
                    const double below = render::measureScreenError(mTarget->readWorldPosition(), mTarget->readDepth(), kWidth,
                                                                    kHeight, render::lodView(c, finestBelow), truth).maxPx;
                    allowance = data ? below : std::max(allowance, below);
                }
                for (float target : targets) {
                    auto bounded = settings(LodPolicy::ErrorBounded, target, render::kEffectWorldPosition | render::kEffectCulling);
                    bounded.key.spacing = spacing;
                    mTarget->clear(0.6f, 0.7f, 0.8f);
                    ASSERT_TRUE(r.value()->renderer.draw(c, bounded));
                    const auto world = mTarget->readWorldPosition();
                    const auto e = render::measureScreenError(world, mTarget->readDepth(), kWidth, kHeight,
                                                              render::lodView(c, bounded), truth);
                    // The guarded maximum (artefacts apart); 0.05 px for float rounding of world
                    // positions (~1e-3 m at 100 km).
                    EXPECT_LE(e.maxPx, target + allowance + 0.05)
                        << what << ": target " << target << " floor " << floor.maxPx << " p99.9 " << e.p999Px;
                    EXPECT_GT(e.measuredPixels, kWidth * kHeight / 10) << what;
                    // Artefacts are the rasterizer's, a few pixels a frame: not a way around the bound.
                    EXPECT_LE(e.artefactPixels, e.coveredPixels / 100) << what;
                    EXPECT_EQ(render::compareCoverage(world, reference, kWidth, kHeight).holes, 0) << what;
                }
            }
    }
}

TEST_F(PolicyGLTest, ErrorBoundedKeepsMeasuredErrorWithinItsTarget) {
    // The fixture's 64-texel patches and the benchmark's 16 (exact rings, quarters, and levels
    // finer than a segment per texel), every spacing, the fixture's poses and a low one: 300 m
    // over the ground looking to the horizon, as `fly` is flown.
    auto poses = cameras(mTerrain->map);
    const bench::FlightPath low = bench::FlightPath::low(mTerrain->map);
    for (double t : {0.0, low.duration() * 0.4}) {
        math::CameraDesc d = poses.front().desc();
        d.eye = low.at(t).eye;
        d.target = low.at(t).target;
        d.near = 1.0;
        poses.push_back(math::Camera::create(d).value());
    }
    // And the tree of sizes from 16 up, with its 2:1 joins.
    for (terrain::ErrorReference reference : terrain::kErrorReferences)
        expectWithinTarget(mTerrain->map, mTerrain->name, poses, {{64, 1}, {16, 1}, {16, 0}}, {1.0f, 4.0f}, reference);
}

// Texels 30 m east by 45 m south: the error tables are in texels, the depths and the measure in
// metres, so a spacing taken for the wrong axis shows as error past the target.
TEST_F(PolicyGLTest, ErrorBoundedKeepsItsTargetOnNonSquareTexels) {
    const auto map = test::shippedHillsNonSquare();
    auto poses = cameras(map);
    const bench::FlightPath low = bench::FlightPath::low(map);
    math::CameraDesc d = poses.front().desc();
    d.eye = low.at(0.0).eye;
    d.target = low.at(0.0).target;
    d.near = 1.0;
    poses.push_back(math::Camera::create(d).value());
    expectWithinTarget(map, "hills at 30 x 45 m", poses, {{16, 1}, {16, 0}}, {1.0f}, terrain::ErrorReference::Data);
}

// A point the rasterizer slid along its pixel's ray, off its own triangle, is an artefact: the
// projection and depth checks cannot see it, the geometry stage's corner weights can
// (shaders/terrain/terrain.glsl). The shipped hills at a metre a texel and a metre a unit are
// cliffs of up to a few hundred metres a texel; from the benchmark's low flight (its sixth of
// eight frames at 640x480) llvmpipe draws one such point 80 px off in the map's own mesh. Without
// the weights that point is the frame's largest error against that same mesh; with them what is
// left is the cliffs' own ill-conditioning (a vertical measure on a near-vertical wall moves by
// the slope times the float rounding of the point's position: up to 6.2 px on these frames).
TEST_F(PolicyGLTest, APointSlidOffItsTriangleIsAnArtefact) {
    const auto map = terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", terrain::squareTexels(1.0, 0.0, 1.0, 16384)).value();
    auto r = test::terrainRig(map, 12, 1);
    ASSERT_TRUE(r) << r.error().message;
    auto mesh = render::captureDataMesh(test::contextInfo(), map, 12);
    ASSERT_TRUE(mesh) << mesh.error().message;
    constexpr int w = 640, h = 480;
    auto target = gl::OffscreenTarget::create(w, h, 0, true);
    ASSERT_TRUE(target) << target.error().message;
    const bench::FlightPath low = bench::FlightPath::low(map);
    const auto k = low.at(low.start() + low.duration() * 5 / 7);
    const auto camera = math::Camera::create(terrain::viewCamera(map, double(w) / h, 50.0, k.eye, k.target)).value();
    render::TerrainSettings s;
    s.key = {render::Shading::Phong, Spacing::Equal, LodPolicy::Uniform, render::kEffectWorldPosition | render::kEffectCulling};
    s.knob = 12.0f;
    s.viewportHeight = h;
    target.value().bind();
    target.value().clear(0.6f, 0.7f, 0.8f);
    ASSERT_TRUE(r.value()->renderer.draw(camera, s));
    const auto e = render::measureScreenError(target.value().readWorldPosition(), target.value().readDepth(), w, h,
                                              render::lodView(camera, s), terrain::ReferenceHeights(mesh.value()));
    ASSERT_GT(e.measuredPixels, w * h / 10);
    EXPECT_GE(e.artefactMaxPx, 50.0) << "the slid point is gone from this frame: find another to test the check on";
    EXPECT_LE(e.maxPx, 10.0) << e.artefactPixels << " artefacts";
}
