// The height pyramid: which level each tree level samples, its surface, and its tiles.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "engine/render/HeightTiles.h"
#include "engine/terrain/HeightPyramid.h"
#include "tests/unit/LodFixtures.h"

using namespace tessera;
using namespace tessera::terrain;

TEST(HeightPyramidTest, PatchesOf64TimesTwoToTheKSampleLevelK) {
    EXPECT_EQ(pyramidLevels(PatchTree::build(16801, 16801, 64, 0), 64), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    // 16 texels: 128 is the first with 64 cells of two texels and a lattice point at its sides' middles.
    EXPECT_EQ(pyramidLevels(PatchTree::build(257, 257, 16, 0), 64), (std::vector<int>{0, 0, 0, 1, 2}));
    // An odd side has no lattice middle coarser than the map: a 2:1 join's middle vertex needs one.
    EXPECT_EQ(pyramidLevels(PatchTree::build(1201, 1201, 75, 0), 32), (std::vector<int>{0, 0, 1, 2, 3}));
    EXPECT_EQ(pyramidLevels(PatchTree::build(257, 257, 16, 1), 64), (std::vector<int>{0}));
}

TEST(HeightPyramidTest, LatticePointsHoldTheMapsHeightsAndTheRestInterpolateThem) {
    const Heightmap map = test::syntheticMap(
        97, 65, [](int x, int z) { return 150.0f * std::sin(float(x) * 0.11f) * std::cos(float(z) * 0.07f) + float((x * 7919 + z * 104729) % 17); },
        "bumps");
    for (int level = 0; level <= 3; ++level) {
        const int step = 1 << level;
        for (int z = 0; z + step < map.height(); z += step)
            for (int x = 0; x + step < map.width(); x += step) {
                ASSERT_EQ(pyramidHeight(map, level, float(x), float(z)), map.at(x, z)) << level << " " << x << " " << z;
                // Halfway along a lattice cell's side: the mean of its ends. Within 1e-4 m: heights
                // reach 170 m (float spacing 1.5e-5), and a lerp and a mean round apart by a few of those.
                const float mid = pyramidHeight(map, level, float(x) + 0.5f * float(step), float(z));
                ASSERT_NEAR(mid, 0.5f * (map.at(x, z) + map.at(x + step, z)), 1e-4f) << level << " " << x << " " << z;
            }
    }
    // Along a row, level 1 moves where odd texels are not the mean of their even neighbours.
    float worst = 0.0f;
    for (int x = 1; x < 48; x += 2) worst = std::max(worst, std::fabs(map.at(x, 0) - 0.5f * (map.at(x - 1, 0) + map.at(x + 1, 0))));
    EXPECT_EQ(pyramidLineShift(map, 0, 1, 0, 0, 48, 0), worst);
    EXPECT_EQ(pyramidLineShift(map, 1, 1, 0, 0, 48, 0), 0.0f);
}

// The window bounds read whole lines of a level's surface at once (ErrorBounds' VertexLines).
TEST(HeightPyramidTest, LinesAreTheSurfaceAtEachTexel) {
    const Heightmap map = test::syntheticMap(
        97, 65, [](int x, int z) { return 150.0f * std::sin(float(x) * 0.11f) * std::cos(float(z) * 0.07f) + float((x * 7919 + z * 104729) % 17); },
        "bumps");
    std::vector<float> line(97);
    for (int level = 0; level <= 3; ++level)
        for (bool alongX : {true, false})
            for (int at : {0, 5, 17, 32, 63, 64}) {
                const int from = 3, to = alongX ? 96 : 64;
                pyramidLine(map, level, alongX, at, from, to, line.data());
                for (int a = from; a <= to; ++a) {
                    const float expected = alongX ? pyramidHeight(map, level, float(a), float(at)) : pyramidHeight(map, level, float(at), float(a));
                    // Within 1e-4 m: the line lerps across first, pyramidHeight() along first; heights
                    // reach 170 m (float spacing 1.5e-5).
                    ASSERT_NEAR(line[std::size_t(a - from)], expected, 1e-4f) << level << " " << alongX << " " << at << " " << a;
                }
            }
}

TEST(HeightPyramidTest, TilesCoverEveryLevelInTheFewestBytesWithinTheLimits) {
    const std::vector<int> levels = pyramidLevels(PatchTree::build(16801, 16801, 64, 0), 64);
    const auto p = render::planPyramid(16801, 16801, levels, 16384, 2048);
    ASSERT_TRUE(p) << p.error().message;
    // 257 a side: 1,498 tiles, 396 MB for the 376 MB of lattice points in levels 1 to 7.
    EXPECT_EQ(p.value().side, 257);
    EXPECT_EQ(p.value().layers, 1498);
    std::int64_t lattice = 0;
    for (int l = 1; l <= 7; ++l) lattice += std::int64_t(latticeTexels(16801, l)) * latticeTexels(16801, l) * 4;
    EXPECT_LT(p.value().bytes(), lattice * 11 / 10);
    for (int l = 1; l <= 7; ++l) {
        const int n = render::tilesOfSideAlong(latticeTexels(16801, l), p.value().side);
        EXPECT_GE(n * (p.value().side - 1) + 1, latticeTexels(16801, l)) << l;
    }
    // Fewer layers allowed: larger tiles; none that fit: an error naming the limit.
    const auto fewer = render::planPyramid(16801, 16801, levels, 16384, 256);
    ASSERT_TRUE(fewer);
    EXPECT_GT(fewer.value().side, 257);
    EXPECT_LE(fewer.value().layers, 256);
    const auto none = render::planPyramid(16801, 16801, levels, 64, 256);
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().message.find("GL_MAX_ARRAY_TEXTURE_LAYERS 256"), std::string::npos) << none.error().message;
    EXPECT_FALSE(render::planPyramid(257, 257, {0}, 16384, 2048).value().present());
}
