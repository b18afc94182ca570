// Every render key compiles; a broken shader reports its file and line.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gl/Program.h"
#include "engine/render/ProgramCache.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/support/Scratch.h"

using namespace tessera;

class ProgramGLTest : public test::GlTest {};

TEST_F(ProgramGLTest, EveryRenderKeyCompilesAndLinks) {
    render::ProgramCache cache;
    for (const render::RenderKey& key : render::RenderKey::all()) {
        const auto program = cache.get(key);
        ASSERT_TRUE(program) << key.name() << ": " << program.error().message;
        EXPECT_NE(program.value()->uniform("u_modelToWorld"), -1) << key.name();
        // Given levels take the place of the policy's (and its knob) in the control stage.
        EXPECT_EQ(program.value()->uniform("u_lodKnob") != -1, !(key.effects & render::kEffectGivenLevels)) << key.name();
    }
    EXPECT_EQ(cache.size(), render::RenderKey::all().size());
    // A second request is served from the cache.
    const auto again = cache.get(render::RenderKey::all().front());
    ASSERT_TRUE(again);
    EXPECT_EQ(cache.size(), render::RenderKey::all().size());
}

// A stage is compiled once per distinct preamble: a variant compiles only the stages its
// defines reach (RenderKeyTest checks the preambles themselves).
TEST_F(ProgramGLTest, AVariantCompilesOnlyTheStagesItChanges) {
    render::ProgramCache cache;
    render::RenderKey key{render::Shading::Phong, terrain::Spacing::Equal, terrain::LodPolicy::Distance, 0};
    ASSERT_TRUE(cache.get(key));
    EXPECT_EQ(cache.compiledStages(), 4u);
    const auto add = [&](render::RenderKey k, std::size_t more) {
        const std::size_t before = cache.compiledStages();
        const auto p = cache.get(k);
        ASSERT_TRUE(p) << p.error().message;
        EXPECT_EQ(cache.compiledStages() - before, more) << k.name();
    };
    key.effects = render::kEffectCulling;
    add(key, 1);  // the control stage
    key.shading = render::Shading::Gooch;
    add(key, 1);  // the fragment stage
    key.effects |= render::kEffectWorldPosition;
    add(key, 3);  // evaluation, fragment and the geometry stage it adds
    key.spacing = terrain::Spacing::FractionalOdd;
    add(key, 1);  // evaluation
    EXPECT_EQ(cache.size(), 5u);
}

// A renamed uniform must not fail silently: for every key, the names the renderer sets for a frame
// are exactly the program's active uniforms (none set that the program lacks, none left unset).
// setUniforms() is where draw() sets them; calling it without drawing spares llvmpipe compiling
// 636 variants to machine code (0.1 s each at the first draw).
TEST_F(ProgramGLTest, TheRendererSetsExactlyEachProgramsActiveUniforms) {
    std::vector<float> heights(17 * 17);
    for (std::size_t i = 0; i < heights.size(); ++i) heights[i] = float((i * 37) % 11);
    const auto map = terrain::Heightmap::fromSamples(17, 17, heights, terrain::squareTexels(1.0, 0.0, 10.0, 16384), "small").value();
    auto renderer = test::terrainRig(map, 8);
    auto tiled = test::terrainRig(map, 8, 1, nullptr, 8);  // heights in 3 x 3 tiles of 7
    ASSERT_TRUE(renderer) << renderer.error().message;
    ASSERT_TRUE(tiled) << tiled.error().message;
    const auto camera = math::Camera::create(terrain::overviewCamera(map, 1.0, 50.0)).value();
    for (const render::RenderKey& key : render::RenderKey::all()) {
        // Height tiles come with the map: the renderer of a tiled map draws those keys.
        auto& rig = key.effects & render::kEffectHeightTiles ? tiled : renderer;
        render::TerrainSettings s;
        s.key = key;
        s.knob = 4.0f;
        s.viewportHeight = 16;
        const auto program = test::programs().get(key);
        ASSERT_TRUE(program) << program.error().message;
        rig.value()->renderer.setUniforms(*program.value(), key, camera, s, render::lodParams(camera, s, rig.value()->renderer.maxLevel()),
                                          render::lodView(camera, s));
        const auto set = program.value()->requestedUniforms(), active = program.value()->activeUniforms();
        std::vector<std::string> unused, unset;
        std::set_difference(set.begin(), set.end(), active.begin(), active.end(), std::back_inserter(unused));
        std::set_difference(active.begin(), active.end(), set.begin(), set.end(), std::back_inserter(unset));
        EXPECT_TRUE(unused.empty() && unset.empty())
            << key.name() << ": set but not active: " << testing::PrintToString(unused)
            << "; active but not set: " << testing::PrintToString(unset);
    }
}

TEST_F(ProgramGLTest, ACompileErrorNamesTheFileAndLine) {
    namespace fs = std::filesystem;
    const fs::path& dir = test::scratchDir();
    std::ofstream(dir / "bad.glsl") << "#include \"inc.glsl\"\nvoid main() {\n  gl_Position = vec4(undefinedThing);\n}\n";
    std::ofstream(dir / "inc.glsl") << "// nothing here\n";
    setenv("TESSERA_SHADER_DIR", dir.c_str(), 1);
    const auto p = gl::Program::build({"broken test", "bad.glsl", {"MY_DEFINE 1"}, {gl::Stage::Vertex}, {}});
    unsetenv("TESSERA_SHADER_DIR");
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().code, core::ErrorCode::ShaderFailed);
    const std::string& m = p.error().message;
    EXPECT_NE(m.find("program 'broken test': STAGE_VERTEX failed to compile"), std::string::npos) << m;
    EXPECT_NE(m.find("defines: STAGE_VERTEX, MY_DEFINE 1"), std::string::npos) << m;
    EXPECT_NE(m.find("bad.glsl:3"), std::string::npos) << m;
    EXPECT_NE(m.find("undefinedThing"), std::string::npos) << m;
}
