// Ring capture: the levels go in as buffers, gl_TessCoord comes out, patch after patch.
#include "engine/render/RingCapture.h"

#include <algorithm>
#include <map>
#include <string>

#include "engine/gl/GlObject.h"
#include "engine/gl/Program.h"
#include "engine/terrain/PrimitiveCount.h"

namespace tessera::render {

namespace {

// The triangles (gl_TessCoord of each vertex) the driver draws for each of `patches` under equal spacing.
core::Result<std::vector<std::vector<terrain::RingTriangle>>> captureTriangles(const gl::ContextInfo& info,
                                                                             const std::vector<terrain::QuadLevels>& patches) {
    std::vector<float> levels;  // six a patch, as terrain/levels.glsl reads them
    std::vector<std::int64_t> first, count;
    std::int64_t total = 0;
    for (const terrain::QuadLevels& l : patches) {
        const std::int64_t n = terrain::predictQuadTriangles(l, terrain::Spacing::Equal, info.maxTessLevel);
        first.push_back(total);
        count.push_back(n);
        levels.insert(levels.end(), {l.outer[0], l.outer[1], l.outer[2], l.outer[3], l.inner[0], l.inner[1]});
        total += n;
    }
    auto program = gl::Program::build({"ring capture", "terrain/levels.glsl", {"SPACING equal_spacing"},
                                       {gl::Stage::Vertex, gl::Stage::TessControl, gl::Stage::TessEvaluation},
                                       {"o_uv"}});
    if (!program) return program.error();
    const auto storage = [](const char* label, GLsizeiptr bytes, const void* data) {
        gl::Buffer b = gl::Buffer::create(label);
        glNamedBufferStorage(b.id(), bytes, data, 0);
        return b;
    };
    const gl::Buffer levelBuffer = storage("ring capture levels", GLsizeiptr(levels.size() * sizeof(float)), levels.data());
    const gl::Buffer captured = storage("ring capture triangles", GLsizeiptr(std::max<std::int64_t>(1, total) * 3 * sizeof(glm::vec2)), nullptr);
    const gl::VertexArray vao = gl::VertexArray::create("ring capture");
    // A draw needs a complete framebuffer even with rasterization off: one without attachments.
    const gl::Framebuffer empty = gl::Framebuffer::create("ring capture (no attachments)");
    glNamedFramebufferParameteri(empty.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, 1);
    glNamedFramebufferParameteri(empty.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, 1);
    GLint previousFramebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, empty.id());

    glUseProgram(program.value().id());
    glBindVertexArray(vao.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, levelBuffer.id());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured.id());
    glPatchParameteri(GL_PATCH_VERTICES, 1);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_TRIANGLES);
    // Within the driver's limit on tessellated vertices per draw, as TerrainRenderer::drawPatches().
    const int side = info.maxTessLevel + 1;
    const int jobs = static_cast<int>(patches.size());
    const int perDraw = info.tessVerticesPerDraw > 0 ? std::max(1, info.tessVerticesPerDraw / (side * side)) : jobs;
    for (int from = 0; from < jobs; from += perDraw) {
        program.value().set("u_firstPatch", from);
        glDrawArrays(GL_PATCHES, 0, std::min(perDraw, jobs - from));
    }
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
    glBindVertexArray(0);
    glUseProgram(0);

    std::vector<glm::vec2> uv(static_cast<std::size_t>(total) * 3);
    if (total > 0) glGetNamedBufferSubData(captured.id(), 0, GLsizeiptr(uv.size() * sizeof(glm::vec2)), uv.data());
    std::vector<std::vector<terrain::RingTriangle>> out(patches.size());
    for (std::size_t j = 0; j < patches.size(); ++j) {
        out[j].resize(static_cast<std::size_t>(count[j]));
        for (std::int64_t t = 0; t < count[j]; ++t)
            for (int k = 0; k < 3; ++k) out[j][std::size_t(t)].uv[std::size_t(k)] = uv[std::size_t((first[j] + t) * 3 + k)];
    }
    return out;
}

}  // namespace

core::Result<terrain::RingPatterns> captureRingPatterns(const gl::ContextInfo& info, int maxInner,
                                                        const std::vector<std::array<int, 2>>& wide) {
    terrain::RingPatterns rings;
    rings.maxInner = std::max(1, maxInner);
    rings.maxLevel = info.maxTessLevel;
    for (const auto& [outer, inner] : wide)
        if (rings.pairIndex(outer, inner) < 0 && outer >= 1 && inner >= 1 && outer <= info.maxTessLevel && inner <= info.maxTessLevel)
            rings.widePairs.push_back({outer, inner});
    struct Job {
        int side;
        std::vector<terrain::RingTriangle>* strip;
    };
    std::vector<Job> jobs;
    std::vector<terrain::QuadLevels> patches;
    const auto add = [&](int side, int outer, int inner, std::vector<terrain::RingTriangle>* strip) {
        terrain::QuadLevels l{{float(inner), float(inner), float(inner), float(inner)}, {float(inner), float(inner)}};
        l.outer[static_cast<std::size_t>(side)] = float(outer);
        jobs.push_back({side, strip});
        patches.push_back(l);
    };
    for (int side = 0; side < 4; ++side) {
        rings.strips[side].assign(static_cast<std::size_t>(rings.pairCount()), {});
        rings.wideStrips[side].assign(rings.widePairs.size(), {});
        for (int inner = 1; inner <= rings.maxInner; ++inner)
            for (int outer = inner - terrain::kRingBand; outer <= inner + terrain::kRingBand; ++outer)
                if (const int pair = rings.pairIndex(outer, inner); pair >= 0) add(side, outer, inner, &rings.strips[side][std::size_t(pair)]);
        for (std::size_t i = 0; i < rings.widePairs.size(); ++i)
            add(side, rings.widePairs[i][0], rings.widePairs[i][1], &rings.wideStrips[side][i]);
    }
    auto captured = captureTriangles(info, patches);
    if (!captured) return captured.error();
    for (std::size_t j = 0; j < jobs.size(); ++j) *jobs[j].strip = terrain::RingPatterns::stripOf(captured.value()[j], jobs[j].side);
    return rings;
}

core::Result<terrain::DataMesh> captureDataMesh(const gl::ContextInfo& info, const terrain::Heightmap& map, int patchTexels) {
    const auto sizes = terrain::DataMesh::patchSizes(map, patchTexels);
    std::vector<terrain::QuadLevels> patches;
    for (const auto& [w, d] : sizes) {
        if (std::max(w, d) > info.maxTessLevel)
            return core::makeError(core::ErrorCode::InvalidValue, "the data's mesh needs a segment per texel: base patches of " +
                                                                      std::to_string(std::max(w, d)) + " texels pass GL_MAX_TESS_GEN_LEVEL " +
                                                                      std::to_string(info.maxTessLevel));
        // u along x (w segments), v along z (d): outer [0] u=0 and [2] u=1 run along z.
        patches.push_back({{float(d), float(w), float(d), float(w)}, {float(w), float(d)}});
    }
    auto captured = captureTriangles(info, patches);
    if (!captured) return captured.error();
    std::map<std::pair<int, int>, std::vector<terrain::RingTriangle>> triangles;
    for (std::size_t i = 0; i < sizes.size(); ++i) triangles[sizes[i]] = std::move(captured.value()[i]);
    return terrain::DataMesh::create(map, patchTexels, triangles);
}

}  // namespace tessera::render
