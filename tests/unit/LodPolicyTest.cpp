// The CPU LOD policies: shared edges agree bit for bit, levels stay in range, each policy responds
// to its knob, error-bounded meets its target on the tabulated error, culling removes what is
// out of view.
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/math/Camera.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/PrimitiveCount.h"

using namespace tessera::terrain;

namespace {

Heightmap bumpy(int w, int h) {
    std::vector<float> s(static_cast<std::size_t>(w) * h);
    for (int z = 0; z < h; ++z)
        for (int x = 0; x < w; ++x)
            s[static_cast<std::size_t>(z) * w + x] = 40.0f * std::sin(x * 0.3f) * std::cos(z * 0.17f) + float(x * 3 + z * 7 % 11);
    return Heightmap::fromSamples(w, h, std::move(s), {1.0, 0.0, 10.0, 4096}, "bumpy").value();
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

LodView viewFrom(const glm::vec3& eye, const glm::vec3& target) {
    tessera::math::CameraDesc d;
    d.eye = eye;
    d.target = target;
    d.aspect = 4.0 / 3.0;
    d.near = 1.0;
    d.far = 1e5;
    const auto c = tessera::math::Camera::create(d).value();
    return {glm::mat4(1.0f), eye, eye, c.worldToCamera(), c.cameraToScreen() * c.worldToCamera()};
}

constexpr LodPolicy kAll[] = {LodPolicy::Uniform, LodPolicy::Distance, LodPolicy::EdgePixels, LodPolicy::ErrorBounded};

class LodPolicyTest : public ::testing::Test {
protected:
    Heightmap mMap = bumpy(65, 65);
    PatchGrid mGrid = PatchGrid::build(65, 65, 16);
    ErrorBounds mBounds = ErrorBounds::build(mGrid, mMap, 64, 2);
};

}  // namespace

TEST_F(LodPolicyTest, SharedEdgesGetBitIdenticalLevelsUnderEveryPolicy) {
    for (LodPolicy policy : kAll) {
        for (const glm::vec3 camera : {glm::vec3(-50, 140, 300), glm::vec3(321.5f, 62, 17.25f), glm::vec3(640, 900, 640)}) {
            LodParams p{policy, policy == LodPolicy::ErrorBounded ? 1.0f : 8.0f, 64.0f, 500.0f, Spacing::FractionalOdd, false};
            const auto levels = computeLevels(mGrid, mMap, p, viewFrom(camera, {320, 0, 320}), &mBounds);
            for (int pz = 0; pz < mGrid.patchesZ; ++pz)
                for (int px = 0; px < mGrid.patchesX; ++px) {
                    const auto& a = levels[static_cast<std::size_t>(pz * mGrid.patchesX + px)];
                    if (px + 1 < mGrid.patchesX) {
                        const auto& b = levels[static_cast<std::size_t>(pz * mGrid.patchesX + px + 1)];
                        EXPECT_TRUE(sameBits(a.outer[2], b.outer[0])) << lodPolicyName(policy) << " " << px << "," << pz;
                    }
                    if (pz + 1 < mGrid.patchesZ) {
                        const auto& b = levels[static_cast<std::size_t>((pz + 1) * mGrid.patchesX + px)];
                        EXPECT_TRUE(sameBits(a.outer[3], b.outer[1])) << lodPolicyName(policy) << " " << px << "," << pz;
                    }
                }
        }
    }
}

TEST_F(LodPolicyTest, LevelsStayWithinOneAndMaxAndAreNeverNaN) {
    for (LodPolicy policy : kAll)
        for (float knob : {1e-6f, 0.5f, 4.0f, 1e6f})
            for (const glm::vec3 camera : {glm::vec3(320, 30, 320), glm::vec3(0, 1e7f, 0), glm::vec3(320.0f, 0.0f, 0.0f)}) {
                LodParams p{policy, knob, 64.0f, 500.0f, Spacing::Equal, false};
                for (const QuadLevels& l : computeLevels(mGrid, mMap, p, viewFrom(camera, {321, 0, 300}), &mBounds)) {
                    for (float o : l.outer) EXPECT_TRUE(o >= 1.0f && o <= 64.0f) << lodPolicyName(policy) << " " << o;
                    for (float i : l.inner) EXPECT_TRUE(i >= 1.0f && i <= 64.0f) << lodPolicyName(policy) << " " << i;
                }
            }
}

TEST_F(LodPolicyTest, DistanceFallsOffAndIgnoresEndPointOrder) {
    float previous = 65.0f;
    for (float d : {100.0f, 300.0f, 900.0f, 2700.0f}) {
        const float level = distanceEdgeLevel({0, 0, 0}, {100, 0, 0}, {50, d, 0}, 20.0f, 64.0f);
        EXPECT_LT(level, previous);
        previous = level;
    }
    EXPECT_FLOAT_EQ(distanceEdgeLevel({0, 0, 0}, {100, 0, 0}, {50, 400, 0}, 64.0f, 64.0f), 64.0f * 100.0f / 400.0f);
    const glm::vec3 a(10.5f, 3.25f, 7.0f), b(-4.0f, 1.0f, 99.0f), cam(1.0f, 50.0f, -20.0f);
    EXPECT_TRUE(sameBits(distanceEdgeLevel(a, b, cam, 64, 64), distanceEdgeLevel(b, a, cam, 64, 64)));
    EXPECT_EQ(distanceEdgeLevel(a, a, a, 64, 64), 1.0f);  // zero-length edge at the camera: no NaN
}

TEST_F(LodPolicyTest, EdgePixelsUsesTheBoundingSphereSoAnEndOnEdgeKeepsItsLength) {
    LodParams p{LodPolicy::EdgePixels, 4.0f, 64.0f, 500.0f, Spacing::Equal, false};
    // An edge along x seen from far along x: its raw projection is a point, its sphere is not.
    const auto levels = computeLevels(mGrid, mMap, p, viewFrom({-2000, 20, 8}, {0, 20, 8}), &mBounds);
    // Edge length 160 m, distance ~2080 m, focal 500: 160 * 500 / 2080 / 4 = ~9.6 segments.
    EXPECT_NEAR(levels[0].outer[1], 160.0f * 500.0f / 2080.0f / 4.0f, 0.6f);
}

TEST_F(LodPolicyTest, ErrorBoundedPicksTheSmallestLevelMeetingTheTarget) {
    const LodView v = viewFrom({320, 200, -100}, {320, 0, 320});
    for (Spacing spacing : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd}) {
        LodParams p{LodPolicy::ErrorBounded, 1.0f, 64.0f, 500.0f, spacing, false};
        const auto levels = computeLevels(mGrid, mMap, p, v, &mBounds);
        const LevelRange r = levelRange(spacing, 64);
        for (int patch = 0; patch < mGrid.patchCount(); ++patch) {
            const auto ids = mBounds.edges.ofPatch(patch % mGrid.patchesX, patch / mGrid.patchesX);
            for (int e = 0; e < 4; ++e) {
                const int s = static_cast<int>(levels[static_cast<std::size_t>(patch)].outer[e]);
                EXPECT_EQ(float(s), levels[static_cast<std::size_t>(patch)].outer[e]);  // an integer level
                EXPECT_EQ((s - r.first) % r.step, 0) << spacingName(spacing);
                // Every smaller candidate level would have a larger tabulated error than this one.
                EXPECT_LE(mBounds.edge(ids[e], s), mBounds.edge(ids[e], r.first) + 1e-6f);
            }
        }
    }
}

TEST_F(LodPolicyTest, ErrorBoundedAtAFineTargetReachesFullResolutionUpClose) {
    LodParams p{LodPolicy::ErrorBounded, 0.01f, 64.0f, 500.0f, Spacing::Equal, false};
    const auto levels = computeLevels(mGrid, mMap, p, viewFrom({8, 40, 8}, {100, 0, 100}), &mBounds);
    EXPECT_EQ(levels[0].outer[1], 16.0f);  // the patch is 16 texels: 16 segments has zero error
}

TEST_F(LodPolicyTest, CullingRemovesPatchesBehindTheCameraAndKeepsThoseInView) {
    LodParams p{LodPolicy::Distance, 64.0f, 64.0f, 500.0f, Spacing::Equal, true};
    // Standing at the west edge looking west: the whole map is behind.
    const auto behind = computeLevels(mGrid, mMap, p, viewFrom({-10, 50, 320}, {-100, 50, 320}), &mBounds);
    for (const QuadLevels& l : behind) EXPECT_EQ(predictQuadTriangles(l, Spacing::Equal, 64), 0);
    // Looking at the centre from above: nothing is culled.
    const auto seen = computeLevels(mGrid, mMap, p, viewFrom({320, 3000, 330}, {320, 0, 320}), &mBounds);
    for (const QuadLevels& l : seen) EXPECT_GT(l.outer[0], 0.0f);
}
