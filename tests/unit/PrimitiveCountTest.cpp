// Hand-worked triangle counts for the quad tessellator's rules (GL 4.6 section 11.2.2 and the
// D3D11 reference tessellator's fixed-point rounding).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/terrain/PrimitiveCount.h"

using namespace tessera::terrain;

namespace {

constexpr int kMax = 64;

QuadLevels uniform(float level) { return {{level, level, level, level}, {level, level}}; }

std::int64_t count(const QuadLevels& l, Spacing s) { return predictQuadTriangles(l, s, kMax); }

}  // namespace

TEST(PrimitiveCountTest, AllOnesIsTwoTrianglesExceptFractionalEven) {
    EXPECT_EQ(count(uniform(1.0f), Spacing::Equal), 2);
    EXPECT_EQ(count(uniform(1.0f), Spacing::FractionalOdd), 2);
    // Fractional even clamps every level to 2: four fan triangles from each side's two segments.
    EXPECT_EQ(count(uniform(1.0f), Spacing::FractionalEven), 8);
}

TEST(PrimitiveCountTest, RegularGridsCountTwicePerCell) {
    EXPECT_EQ(count(uniform(4.0f), Spacing::Equal), 32);
    EXPECT_EQ(count(uniform(64.0f), Spacing::Equal), 64 * 64 * 2);
    EXPECT_EQ(count(uniform(63.0f), Spacing::FractionalOdd), 63 * 63 * 2);
    EXPECT_EQ(count(uniform(10.0f), Spacing::FractionalEven), 10 * 10 * 2);
}

TEST(PrimitiveCountTest, DiscardsOnNonPositiveOrNaNOuterLevel) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (Spacing s : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd}) {
        EXPECT_EQ(count({{0.0f, 4, 4, 4}, {4, 4}}, s), 0);
        EXPECT_EQ(count({{4, -1.0f, 4, 4}, {4, 4}}, s), 0);
        EXPECT_EQ(count({{4, 4, nan, 4}, {4, 4}}, s), 0);
        EXPECT_EQ(count({{4, 4, 4, -0.0f}, {4, 4}}, s), 0);
        EXPECT_TRUE(quadSegments({{4, 4, 4, nan}, {4, 4}}, s, kMax).discarded);
    }
}

TEST(PrimitiveCountTest, InnerNaNClampsToTheLowerBound) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    // Equal: inner NaN -> 1, behaving as 1 + epsilon -> 2 segments: 16 + 2*1*1 - 2.
    EXPECT_EQ(count({{4, 4, 4, 4}, {nan, nan}}, Spacing::Equal), 16);
}

TEST(PrimitiveCountTest, InnerOneWithOuterAboveOneBehavesAsOnePlusEpsilon) {
    // Equal: inner 1 -> 2 segments each, sum(outer) = 2+1+1+1.
    EXPECT_EQ(count({{2, 1, 1, 1}, {1, 1}}, Spacing::Equal), 5 + 0);
    // Fractional odd: inner forced to 1 + 2^-16 -> 3 segments: 5 + 2*2*2 - 2.
    EXPECT_EQ(count({{2, 1, 1, 1}, {1, 1}}, Spacing::FractionalOdd), 3 + 1 + 1 + 1 + 6);
}

TEST(PrimitiveCountTest, FractionalLevelsRoundThroughSixteenDotSixteen) {
    const float halfUlp = 1.0f / 131072.0f;  // 2^-17: rounds back to the integer
    const float fullUlp = 1.0f / 65536.0f;   // 2^-16: one fixed-point step above it
    auto outer = [](Spacing s, float level) { return quadSegments(uniform(level), s, kMax).outer[0]; };
    EXPECT_EQ(outer(Spacing::FractionalEven, 2.0f + halfUlp), 2);
    EXPECT_EQ(outer(Spacing::FractionalEven, 2.0f + fullUlp), 4);
    EXPECT_EQ(outer(Spacing::FractionalOdd, 3.0f + halfUlp), 3);
    EXPECT_EQ(outer(Spacing::FractionalOdd, 3.0f + fullUlp), 5);
    EXPECT_EQ(outer(Spacing::FractionalOdd, 3.5f), 5);
    EXPECT_EQ(outer(Spacing::FractionalEven, 5.1f), 6);
    // Equal spacing takes the ceiling in float, before any fixed point: a hair above counts.
    EXPECT_EQ(outer(Spacing::Equal, 2.0f + fullUlp), 3);
    EXPECT_EQ(outer(Spacing::Equal, std::nextafter(2.0f, 3.0f)), 3);
}

TEST(PrimitiveCountTest, LevelsClampPerSpacing) {
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(quadSegments(uniform(1000.0f), Spacing::Equal, kMax).outer[0], 64);
    EXPECT_EQ(quadSegments(uniform(inf), Spacing::FractionalEven, kMax).outer[0], 64);
    EXPECT_EQ(quadSegments(uniform(64.0f), Spacing::FractionalOdd, kMax).outer[0], 63);
    EXPECT_EQ(quadSegments(uniform(0.25f), Spacing::FractionalEven, kMax).outer[0], 2);
    EXPECT_EQ(quadSegments(uniform(0.25f), Spacing::Equal, kMax).outer[0], 1);
}

TEST(PrimitiveCountTest, NonUniformOuterLevelsAddUp) {
    // Equal: outer 1,2,3,4 and inner 5,6: 10 + 2*4*5 - 2.
    EXPECT_EQ(count({{1, 2, 3, 4}, {5, 6}}, Spacing::Equal), 48);
    // Mixed-parity inner in equal spacing: inner 2 x 3 -> 2*1*2 - 2 = 2 extra.
    EXPECT_EQ(count({{3, 3, 3, 3}, {2, 3}}, Spacing::Equal), 14);
}

TEST(PrimitiveCountTest, SumsOverPatches) {
    const QuadLevels levels[] = {uniform(1.0f), uniform(4.0f), {{0, 1, 1, 1}, {1, 1}}};
    EXPECT_EQ(predictTriangles(levels, Spacing::Equal, kMax), 2 + 32 + 0);
}
