// Scene files: the shipped example reads back every key; values of the wrong kind are refused.
#include <gtest/gtest.h>

#include "engine/scene/Scene.h"

using tessera::scene::loadScene;
using tessera::scene::parseScene;

TEST(Scene, TheShippedExampleReadsBackEveryKey) {
    const auto s = loadScene(TESSERA_HEIGHTMAPS "/hills_257.toml");
    ASSERT_TRUE(s) << s.error().message;
    const auto& v = s.value();
    EXPECT_EQ(v.heightmap, std::filesystem::path(TESSERA_HEIGHTMAPS) / "hills_257.png");
    EXPECT_EQ(v.heightmapOptions.heightScale, 0.02);
    EXPECT_EQ(v.heightmapOptions.texelSize, glm::dvec2(30.0));
    EXPECT_EQ(v.patchTexels, 64);
    ASSERT_TRUE(v.eye && v.target);
    EXPECT_EQ(*v.eye, glm::dvec3(1500, 2600, 8600));
    EXPECT_EQ(v.camera.fovYDegrees, 50.0);
    EXPECT_TRUE(v.nearFarSet);
    EXPECT_EQ(v.camera.far, 60000.0);
    EXPECT_EQ(v.camera.depth, tessera::math::DepthMode::ReversedZ);
    EXPECT_EQ(v.width, 640);
    EXPECT_EQ(v.height, 400);
    EXPECT_EQ(v.key.policy, tessera::terrain::LodPolicy::ErrorBounded);
    EXPECT_EQ(v.key.effects, tessera::render::kEffectCulling);
    EXPECT_EQ(v.knob, 1.0f);
}

TEST(Scene, RefusesValuesOfTheWrongKindNamingTheKey) {
    const char* base = "tessera_scene = 1\n[terrain]\nheightmap = 'a.png'\n";
    const struct {
        const char* text;
        const char* mentions;
    } cases[] = {
        {"tessera_scene = 1e300\n[terrain]\nheightmap = 'a.png'\n", "tessera_scene = 1"},
        {"[render]\nwidth = 2.5\n", "width must be an integer"},
        {"[render]\nwidth = 100000\n", "is outside 1..16384"},
        {"[render]\neffects = ['fog']\n", "effect 'fog'"},
        {"[camera]\nnear = 1\n", "near and far go together"},
        {"[camera]\neye = [1, 'x', 3]\n", "eye must be an array of 3 numbers"},
        {"tessera_scene = 1\n[terrain]\nheightmap = 'a.png'\npatch_texels = 0\n", "patch_texels 0 is outside 1..4096"},
    };
    for (const auto& c : cases) {
        const std::string text = std::string(c.text).rfind("tessera_scene", 0) == 0 ? c.text : base + std::string(c.text);
        const auto s = parseScene(text, "t.toml", "/");
        ASSERT_FALSE(s) << text;
        EXPECT_NE(s.error().message.find(c.mentions), std::string::npos) << s.error().message;
        EXPECT_EQ(s.error().message.rfind("scene 't.toml': ", 0), 0u) << s.error().message;
    }
}

// The command line culls; so does a scene that does not say otherwise (the cli test renders the
// same frame both ways and compares the files). An `effects` list replaces the default.
TEST(Scene, CullsByDefaultAsTheCommandLineDoesAndAnEffectsListReplacesIt) {
    const std::string base = "tessera_scene = 1\n[terrain]\nheightmap = 'a.png'\n";
    const auto plain = parseScene(base, "t.toml", "/");
    ASSERT_TRUE(plain) << plain.error().message;
    EXPECT_EQ(plain.value().key.effects, tessera::render::kEffectCulling);
    const auto none = parseScene(base + "[render]\neffects = []\n", "t.toml", "/");
    ASSERT_TRUE(none) << none.error().message;
    EXPECT_EQ(none.value().key.effects, 0u);
    const auto colour = parseScene(base + "[render]\neffects = ['lod-colour']\n", "t.toml", "/");
    ASSERT_TRUE(colour) << colour.error().message;
    EXPECT_EQ(colour.value().key.effects, tessera::render::kEffectLodColour);
}
