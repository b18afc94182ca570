// What the current GL context offers, read once after it is made current.
#pragma once

#include <string>

namespace tessera::gl {

struct ContextInfo {
    std::string renderer;
    std::string version;
    int maxTessLevel = 0;    // GL_MAX_TESS_GEN_LEVEL
    int maxTextureSize = 0;  // GL_MAX_TEXTURE_SIZE
    bool pipelineStatistics = false;  // ARB_pipeline_statistics_query
    bool debugOutput = false;         // KHR_debug callback installed
    /// Most tessellated vertices one draw may make before the driver goes wrong, 0 for no limit.
    /// llvmpipe (Mesa 22) indexes them with 16 bits: past 65,536 a draw shows sheets of wrong
    /// triangles, so draws are split there.
    int tessVerticesPerDraw = 0;

    /// Reads the limits of the current context.
    static ContextInfo query();
};

}  // namespace tessera::gl
