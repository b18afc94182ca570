// Per-draw GPU counters: primitives generated, GPU time, and the pipeline statistics where the
// driver has ARB_pipeline_statistics_query (optional, as some drivers lack it).
#pragma once

#include <cstdint>
#include <optional>

#include "engine/gl/GlObject.h"

namespace tessera::gl {

struct PipelineCounts {
    std::int64_t primitivesGenerated = 0;
    std::optional<std::int64_t> tesInvocations;  // GL_TESS_EVALUATION_SHADER_INVOCATIONS
    std::optional<std::int64_t> tcsPatches;      // GL_TESS_CONTROL_SHADER_PATCHES
    double gpuMs = 0.0;                          // GL_TIME_ELAPSED
};

class PipelineQueries {
public:
    static PipelineQueries create(bool pipelineStatistics);
    void begin() const;
    void end() const;
    /// Waits for the results of the last begin/end pair.
    PipelineCounts read() const;

private:
    Query mPrimitives, mTime, mTesInvocations, mTcsPatches;
};

}  // namespace tessera::gl
