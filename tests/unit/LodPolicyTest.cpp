// The CPU LOD policies: shared edges agree bit for bit, levels stay in range, each policy responds
// to its knob, error-bounded meets its target on the tabulated error, culling removes what is
// out of view.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/math/Camera.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/PatchSelection.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tests/unit/LodFixtures.h"

using namespace tessera::terrain;
using tessera::test::viewFrom;

namespace {

Heightmap bumpy(int w, int h) {
    return tessera::test::syntheticMap(
        w, h, [](int x, int z) { return 40.0f * std::sin(x * 0.3f) * std::cos(z * 0.17f) + float(x * 3 + z * 7 % 11); }, "bumpy");
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

constexpr LodPolicy kAll[] = {LodPolicy::Uniform, LodPolicy::Distance, LodPolicy::EdgePixels, LodPolicy::ErrorBounded};

class LodPolicyTest : public ::testing::Test {
protected:
    Heightmap mMap = bumpy(65, 65);
    PatchTree mTree = PatchTree::build(65, 65, 16, 1);
    const PatchGrid& mGrid = mTree.levels.front();
    ErrorBounds mBounds = ErrorBounds::build(mTree, mMap, 64, 2);
    ErrorBounds mSurfaceBounds = ErrorBounds::build(mTree, mMap, 64, 2, nullptr, {}, true, ErrorReference::Surface);
};

}  // namespace

TEST_F(LodPolicyTest, SharedEdgesGetBitIdenticalLevelsUnderEveryPolicy) {
    for (LodPolicy policy : kAll) {
        for (const glm::vec3 camera : {glm::vec3(-50, 140, 300), glm::vec3(321.5f, 62, 17.25f), glm::vec3(640, 900, 640)}) {
            LodParams p{policy, policy == LodPolicy::ErrorBounded ? 1.0f : 8.0f, 64.0f, 500.0f, Spacing::FractionalOdd, false};
            const auto levels = computeLevels(mTree, basePatches(mTree), mMap, p, viewFrom(camera, {320, 0, 320}), &mBounds);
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
                for (const QuadLevels& l : computeLevels(mTree, basePatches(mTree), mMap, p, viewFrom(camera, {321, 0, 300}), &mBounds)) {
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
    const auto levels = computeLevels(mTree, basePatches(mTree), mMap, p, viewFrom({-2000, 20, 8}, {0, 20, 8}), &mBounds);
    // Edge length 160 m, distance ~2080 m, focal 500: 160 * 500 / 2080 / 4 = ~9.6 segments.
    EXPECT_NEAR(levels[0].outer[1], 160.0f * 500.0f / 2080.0f / 4.0f, 0.6f);
}

namespace {

// The smallest candidate level of `errors` (a table row) whose error, projected from `distance`,
// meets the target: checked from its definition, so a policy that picked a finer (or the top)
// level fails. 1e-5 relative: within that of the target the test's double and the policy's float
// may round a product to opposite sides.
void expectCheapestMeetingTarget(const float* errors, double distance, const LodParams& p, float chosen,
                                 const std::string& what) {
    const LevelRange r = levelRange(p.spacing, static_cast<int>(p.maxLevel));
    const double scale = p.focalPx / std::max(distance, double(kMinLodDistance));
    const auto projected = [&](int s) { return double(errors[s - 1]) * scale; };
    const int s = static_cast<int>(chosen);
    ASSERT_EQ(float(s), chosen) << what << ": not an integer level";
    ASSERT_EQ((s - r.first) % r.step, 0) << what << ": level " << s << " lacks the spacing's parity";
    ASSERT_TRUE(s >= r.first && s <= r.last) << what << ": level " << s;
    // Where no level meets it: the last, or on a base patch the finest with a finite error.
    if (s < r.last && !(projected(s) <= p.knob * (1.0 + 1e-5))) {
        EXPECT_TRUE(std::isfinite(errors[s - 1])) << what << ": level " << s << " misses the target";
        for (int finer = s + r.step; finer <= r.last; finer += r.step)
            EXPECT_FALSE(std::isfinite(errors[finer - 1])) << what << ": level " << s << " misses the target, " << finer << " is a candidate";
    }
    for (int cheaper = r.first; cheaper < s; cheaper += r.step)
        EXPECT_GT(projected(cheaper), p.knob * (1.0 - 1e-5))
            << what << ": level " << cheaper << " already meets the target, " << s << " was chosen";
}

double boxDistance(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 p) {
    return glm::length(glm::max(glm::max(lo - p, glm::dvec3(0.0)), p - hi));
}

}  // namespace

TEST_F(LodPolicyTest, ErrorBoundedPicksTheSmallestLevelMeetingTheTarget) {
    const glm::vec3 eye(320, 200, -100);
    const LodView v = viewFrom(eye, {320, 0, 320});
    const glm::dvec2 texel(mMap.spacing());
    int belowTop = 0;  // levels that were not simply the top one: the cases must exercise the choice
    for (Spacing spacing : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd}) {
        const LodParams p{LodPolicy::ErrorBounded, 1.0f, 64.0f, 500.0f, spacing, false};
        const auto levels = computeLevels(mTree, basePatches(mTree), mMap, p, v, &mBounds);
        const int top = levelRange(spacing, 64).last;
        // Each interior level from the patch's box (texel corners, tabulated height range) ...
        std::vector<float> interior(levels.size());
        for (int patch = 0; patch < mGrid.patchCount(); ++patch) {
            const glm::vec2 lo = mGrid.corners[static_cast<std::size_t>(patch) * 4];
            const glm::vec2 hi = mGrid.corners[static_cast<std::size_t>(patch) * 4 + 2];
            const float* b = &mBounds.patchBounds[static_cast<std::size_t>(patch) * 8];
            const double d = boxDistance({lo.x * texel.x, b[0], lo.y * texel.y}, {hi.x * texel.x, b[1], hi.y * texel.y}, eye);
            interior[static_cast<std::size_t>(patch)] = levels[static_cast<std::size_t>(patch)].inner[0];
            expectCheapestMeetingTarget(&mBounds.interiorError[static_cast<std::size_t>(patch) * 64], d, p,
                                        levels[static_cast<std::size_t>(patch)].inner[0],
                                        std::string(spacingName(spacing)) + " interior of patch " + std::to_string(patch));
            EXPECT_EQ(levels[static_cast<std::size_t>(patch)].inner[1], levels[static_cast<std::size_t>(patch)].inner[0]);
            belowTop += levels[static_cast<std::size_t>(patch)].inner[0] < top;
        }
        // ... and each outer level the larger of its edge's own level and the interiors beside it.
        for (int pz = 0; pz < mGrid.patchesZ; ++pz)
            for (int px = 0; px < mGrid.patchesX; ++px) {
                const int patch = pz * mGrid.patchesX + px;
                const auto ids = mBounds.edges[0].ofPatch(px, pz);
                const int corner[4][2] = {{0, 3}, {0, 1}, {1, 2}, {3, 2}};
                const int beside[4][2] = {{px - 1, pz}, {px, pz - 1}, {px + 1, pz}, {px, pz + 1}};
                for (int e = 0; e < 4; ++e) {
                    const glm::vec2 ta = mGrid.corners[static_cast<std::size_t>(patch) * 4 + corner[e][0]];
                    const glm::vec2 tb = mGrid.corners[static_cast<std::size_t>(patch) * 4 + corner[e][1]];
                    const float* range = &mBounds.edgeMinMax[static_cast<std::size_t>(ids[e]) * 2];
                    const glm::dvec3 lo(std::min(ta.x, tb.x) * texel.x, range[0], std::min(ta.y, tb.y) * texel.y);
                    const glm::dvec3 hi(std::max(ta.x, tb.x) * texel.x, range[1], std::max(ta.y, tb.y) * texel.y);
                    const float* row = &mBounds.edgeError[static_cast<std::size_t>(ids[e]) * 64];
                    const double d = boxDistance(lo, hi, eye);
                    const auto [qx, qz] = beside[e];
                    const bool inside = qx >= 0 && qz >= 0 && qx < mGrid.patchesX && qz < mGrid.patchesZ;
                    const float neighbour = inside ? interior[static_cast<std::size_t>(qz * mGrid.patchesX + qx)] : 1.0f;
                    const float floorLevel = std::max(interior[static_cast<std::size_t>(patch)], neighbour);
                    const float outer = levels[static_cast<std::size_t>(patch)].outer[e];
                    const std::string what = std::string(spacingName(spacing)) + " patch " + std::to_string(px) + "," +
                                             std::to_string(pz) + " edge " + std::to_string(e);
                    EXPECT_GE(outer, floorLevel) << what << ": coarser than the interiors beside it";
                    if (outer > floorLevel) {
                        expectCheapestMeetingTarget(row, d, p, outer, what);  // the edge's own level decided
                    } else {
                        // The interiors decided: the edge's own cheapest level is no finer.
                        const LevelRange r = levelRange(spacing, 64);
                        const double scale = p.focalPx / std::max(d, double(kMinLodDistance));
                        bool met = outer >= float(r.last), noneMeets = true, noneFinerMeasured = true;
                        for (int l = r.first; l <= r.last; l += r.step) {
                            const bool meets = double(row[l - 1]) * scale <= p.knob;
                            if (l <= int(outer)) met = met || meets;
                            else noneFinerMeasured = noneFinerMeasured && !std::isfinite(row[l - 1]);
                            noneMeets = noneMeets && !meets;
                        }
                        // Or no level meets it and the edge's finest measured one is no finer (a base edge's fall-back).
                        met = met || (noneMeets && noneFinerMeasured);
                        EXPECT_TRUE(met) << what << ": the edge needs more than the interiors' level " << outer;
                    }
                }
            }
    }
    EXPECT_GT(belowTop, 10);
}

TEST_F(LodPolicyTest, ErrorBoundedAtAFineTargetReachesFullResolutionUpClose) {
    LodParams p{LodPolicy::ErrorBounded, 0.01f, 64.0f, 500.0f, Spacing::Equal, false};
    const auto surface = computeLevels(mTree, basePatches(mTree), mMap, p, viewFrom({8, 40, 8}, {100, 0, 100}), &mSurfaceBounds);
    // The patch is 16 texels; against the surface at 16 segments the twist between texels is
    // left, and a target of 0.01 px asks for the finest level to shrink it.
    EXPECT_EQ(surface[0].outer[1], 64.0f);
    EXPECT_EQ(surface[0].inner[0], 64.0f);
    // Against the data 16 segments are the data: no level goes finer.
    const auto data = computeLevels(mTree, basePatches(mTree), mMap, p, viewFrom({8, 40, 8}, {100, 0, 100}), &mBounds);
    EXPECT_EQ(data[0].outer[1], 16.0f);
    EXPECT_EQ(data[0].inner[0], 16.0f);
}

// Where the frustum decides a box's depth (a box below the frame's bottom edge, or beside it), no
// drawn point of the box, nor the error's segment from it to the truth in the box, lies nearer,
// for the largest error a level meeting the target can have there.
TEST_F(LodPolicyTest, ErrorBoundedJudgesABoxFromWhereTheFrustumFirstShowsIt) {
    const LodParams p{LodPolicy::ErrorBounded, 2.0f, 64.0f, 200.0f, Spacing::Equal, false,
                      std::sqrt(offAxisFactor(50.0, 4.0 / 3.0))};
    struct Pose {
        glm::vec3 eye, target;
    };
    // Low over the map to the horizon, pitched down, and looking up a slope.
    const Pose poses[] = {{{320, 60, 100}, {320, 60, 640}}, {{100, 120, 100}, {500, 0, 400}}, {{320, 20, 320}, {0, 200, 0}}};
    int decided = 0;
    std::uint32_t seed = 12345;
    const auto next = [&seed](float lo, float hi) {
        seed = seed * 1664525u + 1013904223u;
        return lo + (hi - lo) * float(seed >> 8) / float(1u << 24);
    };
    for (const Pose& pose : poses) {
        tessera::math::CameraDesc d;
        d.eye = pose.eye;
        d.target = pose.target;
        d.aspect = 4.0 / 3.0;
        d.near = 1.0;
        d.far = 1e6;
        const auto c = tessera::math::Camera::create(d).value();
        LodView v{glm::mat4(1.0f), pose.eye, pose.eye, c.worldToCamera(), c.cameraToClassicClip() * c.worldToCamera()};
        v.forwardModel = glm::normalize(pose.target - pose.eye);
        LodView blind = v;
        v.modelToClip = v.worldToClip;
        for (int box = 0; box < 400; ++box) {
            const glm::vec3 lo(next(-100, 740), next(-40, 100), next(-100, 740));
            const glm::vec3 hi = lo + glm::vec3(next(1, 200), next(0, 80), next(1, 200));
            const float depth = boxDepth(lo, hi, v, p);
            ASSERT_GE(depth, boxDepth(lo, hi, blind, p));
            if (depth <= boxDepth(lo, hi, blind, p)) continue;  // the corners or the distance decided
            // The largest error meeting the target at this depth.
            const float e = p.knob * depth / (p.focalPx * p.cornerSecant);
            bool seen = false;
            for (int i = 0; i <= 8; ++i)
                for (int j = 0; j <= 8; ++j)
                    for (int k = 0; k <= 8; ++k) {
                        const glm::vec3 truth = lo + (hi - lo) * glm::vec3(i, j, k) / 8.0f;
                        for (float offset : {-e, 0.0f, e}) {
                            const glm::vec3 drawn = truth + glm::vec3(0, offset, 0);
                            const glm::vec4 clip = v.modelToClip * glm::vec4(drawn, 1.0f);
                            if (clip.w <= 0.0f || std::fabs(clip.x) > clip.w || std::fabs(clip.y) > clip.w) continue;
                            seen = true;
                            // Float rounding of the clip coordinates: 1e-5 of the depth.
                            const float nearest = std::min(glm::dot(drawn - pose.eye, v.forwardModel), glm::dot(truth - pose.eye, v.forwardModel));
                            EXPECT_GE(nearest, depth * (1.0f - 1e-5f)) << "box " << box << " point " << i << j << k;
                        }
                    }
            decided += seen;
        }
    }
    EXPECT_GT(decided, 20);  // boxes in view whose depth the frustum raised: 52 of these 1,200
}

TEST_F(LodPolicyTest, CullingRemovesPatchesBehindTheCameraAndKeepsThoseInView) {
    LodParams p{LodPolicy::Distance, 64.0f, 64.0f, 500.0f, Spacing::Equal, true};
    // Standing at the west edge looking west: the whole map is behind.
    const auto behind = computeLevels(mTree, basePatches(mTree), mMap, p, viewFrom({-10, 50, 320}, {-100, 50, 320}), &mBounds);
    for (const QuadLevels& l : behind) EXPECT_EQ(predictQuadTriangles(l, Spacing::Equal, 64), 0);
    // Looking at the centre from above: nothing is culled.
    const auto seen = computeLevels(mTree, basePatches(mTree), mMap, p, viewFrom({320, 3000, 330}, {320, 0, 320}), &mBounds);
    for (const QuadLevels& l : seen) EXPECT_GT(l.outer[0], 0.0f);
}
