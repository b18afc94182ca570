// Render keys: every valid key is distinct and asks for exactly its own defines.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "engine/render/RenderKey.h"

using namespace tessera::render;

TEST(RenderKeyTest, AllKeysHaveDistinctBitsAndNames) {
    const auto keys = RenderKey::all();
    EXPECT_EQ(keys.size(), 3u * 3u * 2u);
    std::set<std::uint32_t> bits;
    std::set<std::string> names;
    for (const auto& k : keys) {
        bits.insert(k.bits());
        names.insert(k.name());
    }
    EXPECT_EQ(bits.size(), keys.size());
    EXPECT_EQ(names.size(), keys.size());
}

TEST(RenderKeyTest, DefinesNameOnlyWhatTheKeyAsksFor) {
    const RenderKey plain{Shading::Gooch, tessera::terrain::Spacing::FractionalEven, 0};
    EXPECT_EQ(plain.defines(), (std::vector<std::string>{"SHADING_GOOCH", "SPACING fractional_even_spacing"}));
    const RenderKey capture{Shading::Gouraud, tessera::terrain::Spacing::Equal, kEffectLevelCapture};
    EXPECT_EQ(capture.defines(),
              (std::vector<std::string>{"SHADING_GOURAUD", "SPACING equal_spacing", "EFFECT_LEVEL_CAPTURE"}));
    EXPECT_EQ(capture.name(), "gouraud/equal+levels");
}

TEST(RenderKeyTest, ShadingNamesRoundTrip) {
    for (Shading s : {Shading::Phong, Shading::Gouraud, Shading::Gooch}) EXPECT_EQ(parseShading(shadingName(s)), s);
    EXPECT_FALSE(parseShading("flat"));
    EXPECT_FALSE(tessera::terrain::parseSpacing("pow2"));
}
