// Render keys: every valid key is distinct and asks for exactly its own defines.
#include <set>

#include <gtest/gtest.h>

#include "engine/render/RenderKey.h"

using namespace tessera::render;
using tessera::terrain::LodPolicy;
using tessera::terrain::Spacing;

TEST(RenderKeyTest, AllKeysHaveDistinctBitsAndNames) {
    const auto keys = RenderKey::all();
    // 3 spacings x 4 policies x (3 shadings x 16 effect sets + 2 wireframe overlays + vertex capture).
    EXPECT_EQ(keys.size(), 3u * 4u * (3u * 16u + 5u));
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
    const RenderKey plain{Shading::Gooch, Spacing::FractionalEven, LodPolicy::Distance, 0};
    EXPECT_EQ(plain.defines(),
              (std::vector<std::string>{"SHADING_GOOCH", "SPACING fractional_even_spacing", "LOD_DISTANCE"}));
    const RenderKey capture{Shading::Gouraud, Spacing::Equal, LodPolicy::ErrorBounded,
                            kEffectLevelCapture | kEffectCulling};
    EXPECT_EQ(capture.defines(), (std::vector<std::string>{"SHADING_GOURAUD", "SPACING equal_spacing",
                                                           "LOD_ERROR_BOUNDED", "EFFECT_LEVEL_CAPTURE", "EFFECT_CULLING"}));
    EXPECT_EQ(capture.name(), "gouraud/equal/error-bounded+levels+cull");
}

TEST(RenderKeyTest, WireframeOverlayKeepsTessellationAndDropsShading) {
    const RenderKey k{Shading::Gooch, Spacing::FractionalOdd, LodPolicy::EdgePixels,
                      kEffectCulling | kEffectLevelCapture | kEffectLodColour};
    const RenderKey o = k.wireframeOverlay();
    EXPECT_EQ(o.spacing, k.spacing);
    EXPECT_EQ(o.policy, k.policy);
    EXPECT_EQ(o.effects, kEffectWireframe | kEffectCulling);
    EXPECT_EQ(o.defines(), (std::vector<std::string>{"SPACING fractional_odd_spacing", "LOD_EDGE_PIXELS",
                                                     "EFFECT_CULLING", "EFFECT_WIREFRAME"}));
}

TEST(RenderKeyTest, NamesRoundTrip) {
    for (Shading s : {Shading::Phong, Shading::Gouraud, Shading::Gooch}) EXPECT_EQ(parseShading(shadingName(s)), s);
    for (LodPolicy p : {LodPolicy::Uniform, LodPolicy::Distance, LodPolicy::EdgePixels, LodPolicy::ErrorBounded})
        EXPECT_EQ(tessera::terrain::parseLodPolicy(tessera::terrain::lodPolicyName(p)), p);
    EXPECT_FALSE(parseShading("flat"));
    EXPECT_FALSE(tessera::terrain::parseSpacing("pow2"));
    EXPECT_FALSE(tessera::terrain::parseLodPolicy("screen"));
}
