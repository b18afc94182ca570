// Query objects around one draw.
#include "engine/gl/PipelineQueries.h"

namespace tessera::gl {
namespace {

std::int64_t result(const Query& q) {
    GLint64 value = 0;
    glGetQueryObjecti64v(q.id(), GL_QUERY_RESULT, &value);
    return value;
}

}  // namespace

PipelineQueries PipelineQueries::create(bool pipelineStatistics) {
    PipelineQueries q;
    q.mPrimitives = Query::create("primitives generated", GL_PRIMITIVES_GENERATED);
    q.mTime = Query::create("GPU time", GL_TIME_ELAPSED);
    if (pipelineStatistics) {
        q.mTesInvocations = Query::create("TES invocations", GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB);
        q.mTcsPatches = Query::create("TCS patches", GL_TESS_CONTROL_SHADER_PATCHES_ARB);
    }
    return q;
}

void PipelineQueries::begin() const {
    glBeginQuery(GL_PRIMITIVES_GENERATED, mPrimitives.id());
    glBeginQuery(GL_TIME_ELAPSED, mTime.id());
    if (mTesInvocations) {
        glBeginQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB, mTesInvocations.id());
        glBeginQuery(GL_TESS_CONTROL_SHADER_PATCHES_ARB, mTcsPatches.id());
    }
}

void PipelineQueries::end() const {
    glEndQuery(GL_PRIMITIVES_GENERATED);
    glEndQuery(GL_TIME_ELAPSED);
    if (mTesInvocations) {
        glEndQuery(GL_TESS_EVALUATION_SHADER_INVOCATIONS_ARB);
        glEndQuery(GL_TESS_CONTROL_SHADER_PATCHES_ARB);
    }
}

PipelineCounts PipelineQueries::read() const {
    PipelineCounts c;
    c.primitivesGenerated = result(mPrimitives);
    c.gpuMs = static_cast<double>(result(mTime)) * 1e-6;
    if (mTesInvocations) {
        c.tesInvocations = result(mTesInvocations);
        c.tcsPatches = result(mTcsPatches);
    }
    return c;
}

}  // namespace tessera::gl
