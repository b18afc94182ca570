// Shader assembly: preamble, #include, #line and log annotation.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/gl/ShaderSource.h"
#include "tests/support/Scratch.h"

namespace fs = std::filesystem;
using tessera::gl::loadShaderSource;

class ShaderSourceTest : public ::testing::Test {
protected:
    void SetUp() override {
        mDir = tessera::test::scratchDir();
        fs::create_directories(mDir / "lib");
        std::ofstream(mDir / "main.glsl") << "// main\n#include \"lib/a.glsl\"\nvoid main() {}\n";
        std::ofstream(mDir / "lib/a.glsl") << "float a() { return 1.0; }\n";
        std::ofstream(mDir / "broken.glsl") << "#include \"lib/missing.glsl\"\n";
        std::ofstream(mDir / "loop.glsl") << "// loop\n#include \"lib/loop2.glsl\"\n";
        std::ofstream(mDir / "lib/loop2.glsl") << "#include \"loop.glsl\"\n";
        setenv("TESSERA_SHADER_DIR", mDir.c_str(), 1);
    }
    void TearDown() override { unsetenv("TESSERA_SHADER_DIR"); }
    fs::path mDir;
};

TEST_F(ShaderSourceTest, AssemblesPreambleIncludesAndLineDirectives) {
    const auto s = loadShaderSource("main.glsl", {"STAGE_VERTEX", "SPACING equal_spacing"});
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(s.value().text,
              "#version 450 core\n#define STAGE_VERTEX\n#define SPACING equal_spacing\n"
              "#line 1 0\n// main\n#line 1 1\nfloat a() { return 1.0; }\n#line 3 0\nvoid main() {}\n");
    ASSERT_EQ(s.value().files.size(), 2u);
    EXPECT_EQ(s.value().files[1], "lib/a.glsl");
}

TEST_F(ShaderSourceTest, AnnotatesDriverLogsWithFileNames) {
    const auto s = loadShaderSource("main.glsl", {});
    ASSERT_TRUE(s);
    EXPECT_EQ(s.value().annotateLog("1:1(12): error: syntax error\n0(3) : error C0000"),
              "lib/a.glsl:1(12): error: syntax error\nmain.glsl:3 : error C0000");
}

TEST_F(ShaderSourceTest, MissingIncludeNamesTheFileAndTheLine) {
    const auto s = loadShaderSource("broken.glsl", {});
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("lib/missing.glsl' not found (included from broken.glsl:1)"), std::string::npos)
        << s.error().message;
}

TEST_F(ShaderSourceTest, AnIncludeCycleIsRefused) {
    const auto s = loadShaderSource("loop.glsl", {});
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("'loop.glsl' includes itself (included from lib/loop2.glsl:1)"), std::string::npos)
        << s.error().message;
}
