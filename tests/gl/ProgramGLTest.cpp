// Every render key compiles; a broken shader reports its file and line.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/gl/Program.h"
#include "engine/render/ProgramCache.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;

class ProgramGLTest : public test::GlTest {};

TEST_F(ProgramGLTest, EveryRenderKeyCompilesAndLinks) {
    render::ProgramCache cache;
    for (const render::RenderKey& key : render::RenderKey::all()) {
        const auto program = cache.get(key);
        ASSERT_TRUE(program) << key.name() << ": " << program.error().message;
        EXPECT_NE(program.value()->uniform("u_modelToWorld"), -1) << key.name();
        EXPECT_NE(program.value()->uniform("u_lodKnob"), -1) << key.name();
    }
    EXPECT_EQ(cache.size(), render::RenderKey::all().size());
    // A second request is served from the cache.
    const auto again = cache.get(render::RenderKey::all().front());
    ASSERT_TRUE(again);
    EXPECT_EQ(cache.size(), render::RenderKey::all().size());
}

TEST_F(ProgramGLTest, ACompileErrorNamesTheFileAndLine) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "tessera_program_gl_test";
    fs::create_directories(dir);
    std::ofstream(dir / "bad.glsl") << "#include \"inc.glsl\"\nvoid main() {\n  gl_Position = vec4(undefinedThing);\n}\n";
    std::ofstream(dir / "inc.glsl") << "// nothing here\n";
    setenv("TESSERA_SHADER_DIR", dir.c_str(), 1);
    const auto p = gl::Program::build({"broken test", "bad.glsl", {"MY_DEFINE 1"}, {gl::Stage::Vertex}, {}});
    unsetenv("TESSERA_SHADER_DIR");
    fs::remove_all(dir);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().code, core::ErrorCode::ShaderFailed);
    const std::string& m = p.error().message;
    EXPECT_NE(m.find("program 'broken test': STAGE_VERTEX failed to compile"), std::string::npos) << m;
    EXPECT_NE(m.find("defines: STAGE_VERTEX, MY_DEFINE 1"), std::string::npos) << m;
    EXPECT_NE(m.find("bad.glsl:3"), std::string::npos) << m;
    EXPECT_NE(m.find("undefinedThing"), std::string::npos) << m;
}
