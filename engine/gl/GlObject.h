// Move-only RAII over GL 4.5 direct-state-access objects, written once; every object is labelled.
#pragma once

#include <atomic>
#include <string_view>
#include <utility>

#include <epoxy/gl.h>

namespace tessera::gl {

/// Objects created through GlObject and not yet destroyed, for leak checks.
int liveObjectCount();
void countObject(int delta);

template <class Traits>
class GlObject {
public:
    /// An empty handle (no GL object), like Magnum's NoCreate.
    GlObject() = default;
    /// Creates the object (glCreate*) and labels it for debuggers.
    template <class... Args>
    static GlObject create(std::string_view label, Args... args) {
        GlObject object(Traits::create(args...));
        if (!label.empty())
            glObjectLabel(Traits::kLabelType, object.mId, static_cast<GLsizei>(label.size()), label.data());
        return object;
    }
    /// Takes ownership of an existing object.
    static GlObject wrap(GLuint id) { return GlObject(id); }

    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    GlObject(GlObject&& other) noexcept : mId(std::exchange(other.mId, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            mId = std::exchange(other.mId, 0);
        }
        return *this;
    }
    ~GlObject() { reset(); }

    GLuint id() const { return mId; }
    explicit operator bool() const { return mId != 0; }
    /// Gives up ownership without destroying.
    GLuint release() {
        if (mId) countObject(-1);
        return std::exchange(mId, 0);
    }

private:
    explicit GlObject(GLuint id) : mId(id) {
        if (mId) countObject(1);
    }
    void reset() {
        if (mId) {
            Traits::destroy(mId);
            countObject(-1);
            mId = 0;
        }
    }
    GLuint mId = 0;
};

struct BufferTraits {
    static constexpr GLenum kLabelType = GL_BUFFER;
    static GLuint create() { GLuint id = 0; glCreateBuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static constexpr GLenum kLabelType = GL_VERTEX_ARRAY;
    static GLuint create() { GLuint id = 0; glCreateVertexArrays(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct TextureTraits {
    static constexpr GLenum kLabelType = GL_TEXTURE;
    static GLuint create(GLenum target) { GLuint id = 0; glCreateTextures(target, 1, &id); return id; }
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct FramebufferTraits {
    static constexpr GLenum kLabelType = GL_FRAMEBUFFER;
    static GLuint create() { GLuint id = 0; glCreateFramebuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferTraits {
    static constexpr GLenum kLabelType = GL_RENDERBUFFER;
    static GLuint create() { GLuint id = 0; glCreateRenderbuffers(1, &id); return id; }
    static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct QueryTraits {
    static constexpr GLenum kLabelType = GL_QUERY;
    static GLuint create(GLenum target) {
        GLuint id = 0;
        if (target == GL_TESS_CONTROL_SHADER_PATCHES_ARB || target == GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB) {
            // Mesa 22 refuses these ARB_pipeline_statistics_query targets in glCreateQueries;
            // an empty begin/end on a generated name creates the object with its target.
            glGenQueries(1, &id);
            glBeginQuery(target, id);
            glEndQuery(target);
        } else {
            glCreateQueries(target, 1, &id);
        }
        return id;
    }
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};
struct ShaderTraits {
    static constexpr GLenum kLabelType = GL_SHADER;
    static GLuint create(GLenum stage) { return glCreateShader(stage); }
    static void destroy(GLuint id) { glDeleteShader(id); }
};
struct ProgramTraits {
    static constexpr GLenum kLabelType = GL_PROGRAM;
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};

using Buffer = GlObject<BufferTraits>;
using VertexArray = GlObject<VertexArrayTraits>;
using Texture = GlObject<TextureTraits>;
using Framebuffer = GlObject<FramebufferTraits>;
using Renderbuffer = GlObject<RenderbufferTraits>;
using Query = GlObject<QueryTraits>;
using Shader = GlObject<ShaderTraits>;
using ProgramObject = GlObject<ProgramTraits>;

}  // namespace tessera::gl
