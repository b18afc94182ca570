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
        {"[render]\neffects = ['blur']\n", "effect 'blur' is not culling, lod-colour, wireframe, materials, contours, fog, edges or particles"},
        {"[fog]\ndensity = 0.1\n", "[fog] is given but [render] effects does not name 'fog'"},
        {"[render]\neffects = ['fog']\n[fog]\ndensity = -1\n", "[fog] density -1.000000 must be at least 0"},
        {"[render]\neffects = ['fog']\n[fog]\ncolour = [1, 2, 0]\n", "[fog] colour components must lie in [0, 1]"},
        {"[render]\neffects = ['fog']\n[fog]\nthickness = 1\n", "unknown key 'thickness' in [fog]"},
        {"[render]\neffects = ['contours']\n[contours]\ninterval = 0\n", "[contours] interval 0.000000 must be positive"},
        {"[render]\neffects = ['contours']\n[contours]\nwidth = 100\n", "[contours] width 100.000000 is outside (0, 64]"},
        {"[render]\neffects = ['edges']\nmsaa = 0\n[edges]\ncrease_angle = 200\n", "[edges] crease_angle 200.000000 is outside (0, 180)"},
        {"[render]\neffects = ['edges']\nmsaa = 0\n[edges]\nwidth = 0\n", "[edges] width 0 is outside 1..8"},
        {"[particles]\ncount = 10\n", "[particles] is given but [render] effects does not name 'particles'"},
        {"[render]\neffects = ['particles']\n[particles]\nkind = 'hail'\n", "[particles] kind 'hail' is not snow or rain"},
        {"[render]\neffects = ['particles']\n[particles]\ncount = 0\n", "[particles] count 0 is outside 1..4194304"},
        {"[render]\neffects = ['particles']\n[particles]\nseed = -1\n", "[particles] seed -1.000000 is not an integer in 0..4294967295"},
        {"[render]\neffects = ['particles']\n[particles]\nwind = [0, 0, 1000]\n", "[particles] wind components must lie in [-100, 100]"},
        {"[render]\neffects = ['particles']\n[particles]\nsteps = 200000\n", "[particles] steps 200000 is outside 0..100000"},
        {"[render]\neffects = ['particles']\n[particles]\nvolume = 1\n", "[particles] volume 1.000000 is outside 10..2000"},
        {"[render]\neffects = ['particles']\n[particles]\nrate = 1\n",
         "unknown key 'rate' in [particles] (it takes count, kind, seed, steps, volume, wind)"},
        {"[camera]\nnear = 1\n", "near and far go together"},
        {"[camera]\neye = [1, 'x', 3]\n", "eye must be an array of 3 numbers"},
        {"tessera_scene = 1\n[terrain]\nheightmap = 'a.png'\npatch_texels = -1\n", "patch_texels -1 is outside 0..4096 (0: fitted to the map)"},
        {"[render]\ntriangle_budget = -5\n", "[render] triangle_budget -5 must be at least 0 (0: none)"},
        {"[render]\nframe_budget_ms = -1\n", "[render] frame_budget_ms -1.000000 is outside 0..100000 (0: none)"},
        {"[render]\npolicy = 'uniform'\nknob = 100\n", "[render] knob 100 is outside uniform's level range 1..64"},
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

// A knob the file leaves out is the policy's own default (terrain::knobRange()), not another
// policy's; a triangle budget is read as given; a file that says nothing takes every command's defaults.
TEST(Scene, TheKnobDefaultsByPolicyAndTheTriangleBudgetIsRead) {
    const std::string base = "tessera_scene = 1\n[terrain]\nheightmap = 'a.png'\n";
    const auto distance = parseScene(base + "[render]\npolicy = 'distance'\ntriangle_budget = 500000\n", "t.toml", "/");
    ASSERT_TRUE(distance) << distance.error().message;
    EXPECT_EQ(distance.value().knob, 256.0f);
    EXPECT_EQ(distance.value().triangleBudget, 500000);
    // Every command's defaults: error-bounded at 1 px under equal spacing over the tree fitted to the map.
    const auto plain = parseScene(base, "t.toml", "/");
    ASSERT_TRUE(plain) << plain.error().message;
    EXPECT_EQ(plain.value().key.policy, tessera::terrain::LodPolicy::ErrorBounded);
    EXPECT_EQ(plain.value().key.spacing, tessera::terrain::Spacing::Equal);
    EXPECT_EQ(plain.value().knob, 1.0f);
    EXPECT_EQ(plain.value().patchTexels, 0);
    EXPECT_EQ(plain.value().patchLevels, 0);
    EXPECT_EQ(plain.value().triangleBudget, 0);
}

TEST(Scene, ParticlesReadEveryKey) {
    const auto s = parseScene("tessera_scene = 1\n[terrain]\nheightmap = 'a.png'\n[render]\neffects = ['particles']\n"
                              "[particles]\nkind = 'rain'\ncount = 5000\nseed = 4000000000\nwind = [1, 0, -2]\nsteps = 12\n"
                              "volume = 50\n",
                              "t.toml", "/");
    ASSERT_TRUE(s) << s.error().message;
    const tessera::render::ParticleParams& p = s.value().params.particles;
    EXPECT_EQ(p.kind, tessera::render::ParticleKind::Rain);
    EXPECT_EQ(p.count, 5000);
    EXPECT_EQ(p.seed, 4000000000u);
    EXPECT_EQ(p.wind, glm::vec3(1.0f, 0.0f, -2.0f));
    EXPECT_EQ(p.steps, 12);
    EXPECT_EQ(p.volume, 50.0f);
}
