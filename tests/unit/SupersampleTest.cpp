// Supersampling's resolve: each output pixel is the exact mean of its block, and the 8-bit image
// rounds to nearest.
#include <gtest/gtest.h>

#include "engine/render/Supersample.h"
#include "engine/scene/Scene.h"

using namespace tessera;

TEST(SupersampleTest, EachOutputPixelIsTheMeanOfItsBlock) {
    // A 4x2 frame of 2x2 blocks: output 2x1. Values chosen to be exact in float.
    std::vector<float> hi(4 * 2 * 4, 0.0f);
    const auto at = [&](int x, int y, int c) -> float& { return hi[(std::size_t(y) * 4 + x) * 4 + c]; };
    at(0, 0, 0) = 1.0f;  // left block red: 1, 0, 0.5, 0.5 -> 0.5
    at(0, 1, 0) = 0.5f;
    at(1, 1, 0) = 0.5f;
    for (int y = 0; y < 2; ++y)
        for (int x = 2; x < 4; ++x) at(x, y, 1) = 0.25f * float(x + y);  // right block green: 0.5, 0.75, 0.75, 1 -> 0.75
    const auto lo = render::boxDownsample(hi, 2, 1, 2);
    ASSERT_EQ(lo.size(), 8u);
    EXPECT_EQ(lo[0], 0.5f);
    EXPECT_EQ(lo[1], 0.0f);
    EXPECT_EQ(lo[4], 0.0f);
    EXPECT_EQ(lo[5], 0.75f);
    const auto image = render::toRgba8({0.5f, 1.2f, -0.1f, 0.0019f}, 1, 1);
    EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{128, 255, 0, 0}));
}

TEST(SupersampleTest, TheSceneKeyIsCheckedAgainstItsRangeAndTheTargetLimit) {
    const auto parse = [](const std::string& render) {
        return scene::parseScene("tessera_scene = 1\n[terrain]\nheightmap = \"h.png\"\n[render]\n" + render, "s.toml", ".");
    };
    const auto two = parse("supersample = 2\n");
    ASSERT_TRUE(two) << two.error().message;
    EXPECT_EQ(two.value().supersample, 2);
    const auto zero = parse("supersample = 0\n");
    ASSERT_FALSE(zero);
    EXPECT_NE(zero.error().message.find("[render] supersample 0 is outside 1..8"), std::string::npos) << zero.error().message;
    const auto huge = parse("width = 4096\nsupersample = 8\n");
    ASSERT_FALSE(huge);
    EXPECT_NE(huge.error().message.find("exceed 16384"), std::string::npos) << huge.error().message;
}
