// The headless context and the RAII objects over it.
#include <gtest/gtest.h>

#include "engine/gl/GlObject.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;

class ContextGLTest : public test::GlTest {};

TEST_F(ContextGLTest, OffersTessellationAndDebugOutput) {
    const auto& info = test::contextInfo();
    EXPECT_GE(info.maxTessLevel, 64);  // the GL 4.0 minimum
    EXPECT_TRUE(info.debugOutput);
    EXPECT_GE(epoxy_gl_version(), 45);
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &flags);
    EXPECT_TRUE(flags & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST_F(ContextGLTest, ObjectsAreCreatedLabelledMovedAndDestroyed) {
    const int before = gl::liveObjectCount();
    {
        gl::Buffer a = gl::Buffer::create("test buffer");
        EXPECT_TRUE(glIsBuffer(a.id()));
        char label[32] = {};
        glGetObjectLabel(GL_BUFFER, a.id(), sizeof label, nullptr, label);
        EXPECT_STREQ(label, "test buffer");
        const GLuint id = a.id();
        gl::Buffer b = std::move(a);
        EXPECT_EQ(a.id(), 0u);
        EXPECT_EQ(b.id(), id);
        gl::Texture t = gl::Texture::create("test texture", GL_TEXTURE_2D);
        gl::Query q = gl::Query::create("test query", GL_PRIMITIVES_GENERATED);
        EXPECT_EQ(gl::liveObjectCount(), before + 3);
        b = gl::Buffer::create("replacement");
        EXPECT_FALSE(glIsBuffer(id));
    }
    EXPECT_EQ(gl::liveObjectCount(), before);
}

TEST_F(ContextGLTest, EmptyHandleOwnsNothing) {
    gl::Framebuffer f;
    EXPECT_FALSE(f);
    EXPECT_EQ(f.release(), 0u);
}
