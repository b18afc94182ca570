// KHR_debug callback.
#include "engine/gl/DebugOutput.h"

#include <atomic>
#include <cstdio>

#include <epoxy/gl.h>

namespace tessera::gl {
namespace {

std::atomic<int> gErrors{0};

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei,
                               const GLchar* message, const void*) {
    // Compile errors come back as a Result with the annotated log; they are not API misuse.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
    if (type == GL_DEBUG_TYPE_ERROR) {
        gErrors.fetch_add(1);
        std::fprintf(stderr, "GL error %u: %s\n", id, message);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        std::fprintf(stderr, "GL warning %u: %s\n", id, message);
    }
}

}  // namespace

void enableDebugOutput() {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

int debugErrorCount() { return gErrors.load(); }
void resetDebugErrorCount() { gErrors.store(0); }

}  // namespace tessera::gl
