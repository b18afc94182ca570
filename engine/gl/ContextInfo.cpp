// Context limits and extensions.
#include "engine/gl/ContextInfo.h"

#include <algorithm>

#include <epoxy/gl.h>

namespace tessera::gl {

ContextInfo ContextInfo::query() {
    ContextInfo info;
    const auto str = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "");
    };
    info.renderer = str(GL_RENDERER);
    info.version = str(GL_VERSION);
    glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &info.maxTessLevel);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &info.maxArrayTextureLayers);
    GLint64 textureBuffer = 0;
    glGetInteger64v(GL_MAX_TEXTURE_BUFFER_SIZE, &textureBuffer);
    info.maxTextureBufferTexels = textureBuffer;
    info.pipelineStatistics = epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query") || epoxy_gl_version() >= 46;
    if (info.renderer.find("llvmpipe") != std::string::npos || info.renderer.find("softpipe") != std::string::npos)
        info.tessVerticesPerDraw = std::min(65536, 4 * (info.maxTessLevel + 1) * (info.maxTessLevel + 1));
    return info;
}

ContextInfo ContextInfo::withTextureLimit(int limit) const {
    ContextInfo info = *this;
    if (limit > 0) info.maxTextureSize = std::min(info.maxTextureSize, limit);
    return info;
}

}  // namespace tessera::gl
