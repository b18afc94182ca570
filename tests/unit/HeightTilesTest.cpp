// Height tiles: how many, how large, and the limits they report.
#include <gtest/gtest.h>

#include "engine/render/HeightTiles.h"

using namespace tessera::render;

namespace {

// Tiles along an axis cover count (side - 1) + 1 texels, and one fewer would not.
void expectCovers(int texels, int side, int count, int limit) {
    EXPECT_LE(side, limit);
    EXPECT_GE(count * (side - 1) + 1, texels);
    EXPECT_LT((count - 1) * (side - 1) + 1, texels);
}

}  // namespace

TEST(HeightTilesTest, AMapWithinTheLimitIsOneTexture) {
    const auto t = planHeightTiles(16384, 16384, 16384, 2048);
    ASSERT_TRUE(t);
    EXPECT_FALSE(t.value().tiled());
    EXPECT_EQ(t.value().bytes(16384, 16384), 16384ll * 16384 * 4);
}

TEST(HeightTilesTest, PastTheLimitTheFewestTilesEachAsSmallAsTheyMayBe) {
    // 16,800 square: two tiles a side of 8,401 (2 x 8,400 + 1), a quarter of what 16,384 would take.
    auto t = planHeightTiles(16800, 16800, 16384, 2048);
    ASSERT_TRUE(t);
    EXPECT_EQ(t.value().side, glm::ivec2(8401, 8401));
    EXPECT_EQ(t.value().count, glm::ivec2(2, 2));
    EXPECT_EQ(t.value().bytes(16800, 16800), 8401ll * 8401 * 4 * 4);
    // The tests' lowered limit on the shipped 257 map: 5 tiles of 53 a side (5 x 52 + 1 = 261).
    t = planHeightTiles(257, 257, 64, 2048);
    ASSERT_TRUE(t);
    EXPECT_EQ(t.value().side, glm::ivec2(53, 53));
    EXPECT_EQ(t.value().count, glm::ivec2(5, 5));
    // A strip one texel past the limit: two tiles along it, one across of its own 2 texels.
    t = planHeightTiles(16385, 2, 16384, 2048);
    ASSERT_TRUE(t);
    EXPECT_EQ(t.value().side, glm::ivec2(8193, 2));  // 2 x 8,192 + 1
    EXPECT_EQ(t.value().count, glm::ivec2(2, 1));
    for (const auto& [w, h, limit] : {std::array{97, 33, 24}, {65, 65, 24}, {1000, 3, 7}, {4097, 4096, 4096}, {30000, 17, 16384}}) {
        const auto p = planHeightTiles(w, h, limit, 1 << 20);
        ASSERT_TRUE(p);
        ASSERT_TRUE(p.value().tiled());
        expectCovers(w, p.value().side.x, p.value().count.x, limit);
        if (h > limit) expectCovers(h, p.value().side.y, p.value().count.y, limit);
        else EXPECT_EQ(p.value().side.y, h);
    }
}

TEST(HeightTilesTest, TooManyTilesNameTheLayerLimit) {
    const auto t = planHeightTiles(1000, 1000, 10, 64);
    ASSERT_FALSE(t);
    EXPECT_EQ(t.error().code, tessera::core::ErrorCode::ImageTooLarge);
    EXPECT_NE(t.error().message.find("GL_MAX_ARRAY_TEXTURE_LAYERS 64"), std::string::npos) << t.error().message;
    EXPECT_NE(t.error().message.find("1000x1000"), std::string::npos) << t.error().message;
}

TEST(HeightTilesTest, TheLoadableSideIsWhatTheTilesHoldUpToTheMemoryCap) {
    tessera::gl::ContextInfo info;
    info.maxTextureSize = 16384;
    info.maxArrayTextureLayers = 2048;
    EXPECT_EQ(loadableSide(info), kMaxMapSide);
    info.maxTextureSize = 100;
    info.maxArrayTextureLayers = 10;  // 3 x 3 tiles of 100: 3 x 99 + 1
    EXPECT_EQ(loadableSide(info), 298);
    const auto fits = planHeightTiles(298, 298, 100, 10);
    ASSERT_TRUE(fits);
    EXPECT_FALSE(planHeightTiles(299, 299, 100, 10));
}
