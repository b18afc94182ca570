// Render keys: every valid key is distinct and asks for exactly its own defines.
#include <set>

#include <gtest/gtest.h>

#include "engine/render/RenderKey.h"
#include "engine/scene/Scene.h"

using namespace tessera::render;
using tessera::terrain::LodPolicy;
using tessera::terrain::Spacing;

TEST(RenderKeyTest, AllKeysHaveDistinctBitsAndNames) {
    const auto keys = RenderKey::all();
    // 3 spacings x 4 policies x (3 shadings x 16 effect sets + 2 wireframe overlays + 2 with height
    // tiles + vertex capture + 3 with given levels + 2 edge nudges), and for one spacing 4 policies
    // x 3 shadings x 7 surface-effect sets (5, and 2 with imagery).
    EXPECT_EQ(keys.size(), 3u * 4u * (3u * 16u + 10u) + 4u * 3u * 7u);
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
    EXPECT_EQ(capture.name(), "gouraud/equal/error-bounded+level-capture+culling");
}

// Under a triangle budget the control stage reads the CPU's levels: neither the policy nor the
// culling reaches it (the CPU twin applied both), and the overlay pass reads the same levels.
TEST(RenderKeyTest, GivenLevelsTakeThePlaceOfThePolicyAndTheCulling) {
    const RenderKey k{Shading::Phong, Spacing::Equal, LodPolicy::ErrorBounded, kEffectGivenLevels | kEffectCulling | kEffectLodColour};
    EXPECT_EQ(k.defines(tessera::gl::Stage::TessControl), (std::vector<std::string>{"EFFECT_LOD_COLOUR", "EFFECT_GIVEN_LEVELS"}));
    EXPECT_EQ(k.defines(tessera::gl::Stage::TessEvaluation), (std::vector<std::string>{"SPACING equal_spacing", "EFFECT_LOD_COLOUR"}));
    EXPECT_EQ(k.wireframeOverlay().defines(tessera::gl::Stage::TessControl), (std::vector<std::string>{"EFFECT_GIVEN_LEVELS"}));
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

// Each define goes only to the stages it reaches (the registry's stage column), so a variant that
// only changes the fragment stage leaves the tessellation stages' preambles, and their compiled
// shaders, as they were.
TEST(RenderKeyTest, EachDefineReachesOnlyItsStages) {
    using tessera::gl::Stage;
    const RenderKey k{Shading::Gouraud, Spacing::Equal, LodPolicy::ErrorBounded,
                      kEffectLevelCapture | kEffectCulling | kEffectLodColour | kEffectWorldPosition};
    using V = std::vector<std::string>;
    EXPECT_EQ(k.defines(Stage::Vertex), V{});
    EXPECT_EQ(k.defines(Stage::TessControl),
              (V{"LOD_ERROR_BOUNDED", "EFFECT_LEVEL_CAPTURE", "EFFECT_CULLING", "EFFECT_LOD_COLOUR"}));
    EXPECT_EQ(k.defines(Stage::TessEvaluation),
              (V{"SHADING_GOURAUD", "SPACING equal_spacing", "EFFECT_WORLD_POSITION", "EFFECT_LOD_COLOUR"}));
    EXPECT_EQ(k.defines(Stage::Fragment), (V{"SHADING_GOURAUD", "EFFECT_WORLD_POSITION", "EFFECT_LOD_COLOUR"}));

    const RenderKey phong{Shading::Phong, Spacing::FractionalOdd, LodPolicy::Distance, 0};
    RenderKey gooch = phong, culled = phong;
    gooch.shading = Shading::Gooch;
    culled.effects = kEffectCulling;
    for (Stage s : {Stage::Vertex, Stage::TessControl, Stage::TessEvaluation})
        EXPECT_EQ(gooch.defines(s), phong.defines(s)) << int(s);
    EXPECT_NE(gooch.defines(Stage::Fragment), phong.defines(Stage::Fragment));
    for (Stage s : {Stage::Vertex, Stage::TessEvaluation, Stage::Fragment}) EXPECT_EQ(culled.defines(s), phong.defines(s)) << int(s);
    EXPECT_NE(culled.defines(Stage::TessControl), phong.defines(Stage::TessControl));
}

// Names, choice lists and counts come from the registries; instruments are not scene effects.
TEST(RenderKeyTest, RegistriesGiveNamesChoicesAndCounts) {
    EXPECT_EQ(shadingNames(), "phong, gouraud or gooch");
    EXPECT_EQ(tessera::terrain::spacingNames(), "equal, fractional_even or fractional_odd");
    EXPECT_EQ(tessera::terrain::lodPolicyNames(), "uniform, distance, edge-pixels or error-bounded");
    EXPECT_EQ(publicEffectNames(), "culling, lod-colour, wireframe, materials, contours, fog, edges or particles");
    EXPECT_EQ(parsePublicEffect("lod-colour"), kEffectLodColour);
    EXPECT_FALSE(parsePublicEffect("level-capture"));
    EXPECT_FALSE(parsePublicEffect("edge-nudge"));
    EXPECT_EQ(kShadingCount, 3);
    EXPECT_EQ(tessera::terrain::kSpacingCount, 3);
    EXPECT_EQ(tessera::terrain::kLodPolicyCount, 4);
    for (int i = 0; i < kEffectCount; ++i) EXPECT_EQ(kEffects[i].bit, 1u << i) << kEffects[i].name;
    // A scene's unknown effect names the file, the key and the valid names.
    const auto bad = tessera::scene::parseScene(
        "tessera_scene = 1\n[terrain]\nheightmap = \"h.png\"\n[render]\neffects = [\"level-capture\"]\n", "s.toml", ".");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("scene 's.toml': [render] effect 'level-capture' is not culling, lod-colour, wireframe, materials, contours, fog, edges or particles"),
              std::string::npos)
        << bad.error().message;
    const auto wire = tessera::scene::parseScene(
        "tessera_scene = 1\n[terrain]\nheightmap = \"h.png\"\n[render]\neffects = [\"wireframe\"]\n", "s.toml", ".");
    ASSERT_TRUE(wire) << wire.error().message;
    EXPECT_TRUE(wire.value().wireframe);
    EXPECT_EQ(wire.value().key.effects, 0u);
}
