// The eye's clearance and the near plane that follows it: a lower bound on the distance to the
// terrain over flat ground, beside a cliff and off the map; the near plane never past it.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/OverviewCamera.h"

using namespace tessera;

namespace {

// 65 x 65 texels of 10 m at 100 m, with a 50 m column of 3 x 3 texels around texel (40, 32).
terrain::Heightmap ground() {
    std::vector<float> h(65 * 65, 100.0f);
    for (int z = 31; z <= 33; ++z)
        for (int x = 39; x <= 41; ++x) h[std::size_t(z * 65 + x)] = 150.0f;
    return terrain::Heightmap::fromSamples(65, 65, h, terrain::squareTexels(1.0, 0.0, 10.0), "cliff").value();
}

}  // namespace

TEST(ClearanceTest, OverFlatGroundItIsTheHeightAbove) {
    const auto map = ground();
    EXPECT_DOUBLE_EQ(terrain::terrainClearance(map, {100.0, 101.0, 100.0}), 1.0);
    EXPECT_DOUBLE_EQ(terrain::terrainClearance(map, {100.0, 130.0, 100.0}), 30.0);
    EXPECT_EQ(terrain::terrainClearance(map, {100.0, 99.0, 100.0}), 0.0);  // under the ground
}

TEST(ClearanceTest, ACliffWithinReachBoundsItAndTheBoundHolds) {
    const auto map = ground();
    // 30 m above the ground and 45 m west of the column's west face (x 390 m): the column lies
    // farther off than the ground beneath.
    EXPECT_DOUBLE_EQ(terrain::terrainClearance(map, {345.0, 130.0, 320.0}), 30.0);
    // 25 m west of it: within reach, and its top (150 m) above the eye: no clearance is claimed.
    const glm::dvec3 eye(365.0, 130.0, 320.0);
    EXPECT_DOUBLE_EQ(terrain::terrainClearance(map, eye), 0.0);
    const glm::dvec3 high(345.0, 170.0, 320.0);  // 70 m up: the column's top 20 m below, within reach
    EXPECT_DOUBLE_EQ(terrain::terrainClearance(map, high), 20.0);
    // A bound, not more: no texel of the map lies nearer than it.
    for (const glm::dvec3& e : {eye, high}) {
        double nearest = 1e30;
        for (int z = 0; z < 65; ++z)
            for (int x = 0; x < 65; ++x) nearest = std::min(nearest, glm::length(glm::dvec3(x * 10.0, map.at(x, z), z * 10.0) - e));
        EXPECT_LE(terrain::terrainClearance(map, e), nearest);
    }
}

TEST(ClearanceTest, OffTheMapItIsAtLeastTheDistanceToIt) {
    const auto map = ground();
    EXPECT_DOUBLE_EQ(terrain::terrainClearance(map, {-300.0, 120.0, 100.0}), 300.0);  // 20 m above the map's top
    EXPECT_DOUBLE_EQ(terrain::terrainClearance(map, {-30.0, 500.0, 100.0}), 350.0);  // 350 m above its top
}

TEST(ClearanceTest, TheNearPlaneLiesInsideTheClearanceAtTheFramesCorners) {
    const auto map = ground();
    math::CameraDesc d = terrain::overviewCamera(map, 16.0 / 9.0, 50.0);
    d.eye = {100.0, 101.0, 100.0};
    const double secant = std::sqrt(double(terrain::offAxisFactor(50.0, 16.0 / 9.0)));
    EXPECT_DOUBLE_EQ(terrain::clearanceNear(map, d, 1e9), 0.9 / secant);
    EXPECT_DOUBLE_EQ(terrain::clearanceNear(map, d, 0.3), 0.3);           // at most `most`
    d.eye.y = 100.0;
    EXPECT_DOUBLE_EQ(terrain::clearanceNear(map, d, 1e9), terrain::kLeastNear);  // on the ground
}
