// The CPU distance LOD: shared edges agree bit for bit, levels stay in range and fall off.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "engine/terrain/DistanceLod.h"

using namespace tessera::terrain;

namespace {

Heightmap ramp(int w, int h) {
    std::vector<float> s(static_cast<std::size_t>(w) * h);
    for (int z = 0; z < h; ++z)
        for (int x = 0; x < w; ++x) s[static_cast<std::size_t>(z) * w + x] = float(x * 3 + z * 7 % 11);
    return Heightmap::fromSamples(w, h, std::move(s), {1.0, 0.0, 10.0, 4096}, "ramp").value();
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(DistanceLodTest, SharedEdgesGetBitIdenticalLevels) {
    const Heightmap map = ramp(65, 65);
    const PatchGrid grid = PatchGrid::build(65, 65, 16);
    for (const glm::vec3 camera : {glm::vec3(-50, 40, 300), glm::vec3(321.5f, 12, 17.25f), glm::vec3(640, 900, 640)}) {
        const auto levels = distanceLevels(grid, map, glm::mat4(1.0f), camera, {64.0f, 64.0f});
        for (int pz = 0; pz < grid.patchesZ; ++pz)
            for (int px = 0; px + 1 < grid.patchesX; ++px) {
                const auto& a = levels[static_cast<std::size_t>(pz * grid.patchesX + px)];
                const auto& b = levels[static_cast<std::size_t>(pz * grid.patchesX + px + 1)];
                EXPECT_TRUE(sameBits(a.outer[2], b.outer[0])) << px << "," << pz;
            }
        for (int pz = 0; pz + 1 < grid.patchesZ; ++pz)
            for (int px = 0; px < grid.patchesX; ++px) {
                const auto& a = levels[static_cast<std::size_t>(pz * grid.patchesX + px)];
                const auto& b = levels[static_cast<std::size_t>((pz + 1) * grid.patchesX + px)];
                EXPECT_TRUE(sameBits(a.outer[3], b.outer[1])) << px << "," << pz;
            }
    }
}

TEST(DistanceLodTest, LevelsStayWithinOneAndMax) {
    const DistanceLodParams p{64.0f, 64.0f};
    const glm::vec3 a(0, 0, 0), b(100, 0, 0);
    EXPECT_EQ(distanceEdgeLevel(a, b, {50, 0, 0}, p), 64.0f);  // camera on the edge
    EXPECT_EQ(distanceEdgeLevel(a, b, {50, 1e9f, 0}, p), 1.0f);
    EXPECT_EQ(distanceEdgeLevel(a, a, {0, 0, 0}, p), 1.0f);  // zero-length edge at the camera: no NaN
    const float mid = distanceEdgeLevel(a, b, {50, 400, 0}, p);
    EXPECT_FLOAT_EQ(mid, 64.0f * 100.0f / 400.0f);
}

TEST(DistanceLodTest, FallsOffWithDistance) {
    const DistanceLodParams p{20.0f, 64.0f};
    float previous = 65.0f;
    for (float d : {100.0f, 300.0f, 900.0f, 2700.0f}) {
        const float level = distanceEdgeLevel({0, 0, 0}, {100, 0, 0}, {50, d, 0}, p);
        EXPECT_LT(level, previous);
        previous = level;
    }
}

TEST(DistanceLodTest, EndPointOrderDoesNotMatter) {
    const DistanceLodParams p{64.0f, 64.0f};
    const glm::vec3 a(10.5f, 3.25f, 7.0f), b(-4.0f, 1.0f, 99.0f), cam(1.0f, 50.0f, -20.0f);
    EXPECT_TRUE(sameBits(distanceEdgeLevel(a, b, cam, p), distanceEdgeLevel(b, a, cam, p)));
}
