// What the current GL context offers, read once after it is made current.
#pragma once

#include <cstdint>
#include <string>

namespace tessera::gl {

struct ContextInfo {
    std::string renderer;
    std::string version;
    int maxTessLevel = 0;    // GL_MAX_TESS_GEN_LEVEL
    int maxTextureSize = 0;  // GL_MAX_TEXTURE_SIZE
    int maxArrayTextureLayers = 0;  // GL_MAX_ARRAY_TEXTURE_LAYERS
    std::int64_t maxTextureBufferTexels = 0;  // GL_MAX_TEXTURE_BUFFER_SIZE
    bool pipelineStatistics = false;  // ARB_pipeline_statistics_query
    bool debugOutput = false;         // KHR_debug callback installed
    /// Most tessellated vertices one draw should make, 0 for no limit. llvmpipe (Mesa 22) indexes
    /// them with 16 bits (past 65,536 a draw shows sheets of wrong triangles), and a draw costs it
    /// time quadratic in its vertices once any of its triangles needs clipping: the profile's hot
    /// loop (40% of a flight's frames) marks every vertex of the draw unused again at each small
    /// batch it rasterises. Its draws hold four patches at the maximum level: a benchmark of
    /// Everest's low flight 55 -> 30 s, the same triangles and errors (one patch a draw was
    /// slower still: the per-draw overhead of an overview's thousands of small patches).
    int tessVerticesPerDraw = 0;

    /// Reads the limits of the current context.
    static ContextInfo query();
    /// These limits with GL_MAX_TEXTURE_SIZE lowered to `limit` (0: as it is), so that the tiled
    /// heights run on small maps (`--texture-limit`, the tests).
    ContextInfo withTextureLimit(int limit) const;
};

}  // namespace tessera::gl
