// Terrain upload and drawing.
#include "engine/render/TerrainRenderer.h"

#include <string>

#include "engine/math/Perspective.h"
#include "engine/terrain/PrimitiveCount.h"

namespace tessera::render {

core::Result<TerrainRenderer> TerrainRenderer::create(const terrain::Heightmap& map, const gl::ContextInfo& info,
                                                      int patchTexels) {
    if (map.width() > info.maxTextureSize || map.height() > info.maxTextureSize)
        return core::makeError(core::ErrorCode::ImageTooLarge,
                               "heightmap '" + map.name() + "': " + std::to_string(map.width()) + "x" +
                                   std::to_string(map.height()) + " exceeds GL_MAX_TEXTURE_SIZE " +
                                   std::to_string(info.maxTextureSize));
    if (patchTexels < 1)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "patch size " + std::to_string(patchTexels) + " texels must be at least 1");
    TerrainRenderer r;
    r.mMap = &map;
    r.mInfo = info;
    r.mGrid = terrain::PatchGrid::build(map.width(), map.height(), patchTexels);

    r.mHeight = gl::Texture::create("heightmap " + map.name(), GL_TEXTURE_2D);
    glTextureStorage2D(r.mHeight.id(), 1, GL_R32F, map.width(), map.height());
    glTextureSubImage2D(r.mHeight.id(), 0, 0, 0, map.width(), map.height(), GL_RED, GL_FLOAT, map.metres().data());
    glTextureParameteri(r.mHeight.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(r.mHeight.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(r.mHeight.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(r.mHeight.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    r.mCorners = gl::Buffer::create("patch corners");
    glNamedBufferStorage(r.mCorners.id(), static_cast<GLsizeiptr>(r.mGrid.corners.size() * sizeof(glm::vec2)),
                         r.mGrid.corners.data(), 0);
    r.mVao = gl::VertexArray::create("patch grid");
    glVertexArrayVertexBuffer(r.mVao.id(), 0, r.mCorners.id(), 0, sizeof(glm::vec2));
    glEnableVertexArrayAttrib(r.mVao.id(), 0);
    glVertexArrayAttribFormat(r.mVao.id(), 0, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(r.mVao.id(), 0, 0);
    r.mQueries = gl::PipelineQueries::create(info.pipelineStatistics);
    return r;
}

core::Result<FrameStats> TerrainRenderer::draw(const math::Camera& camera, const TerrainSettings& settings) {
    auto program = mPrograms.get(settings.key);
    if (!program) return program.error();
    const gl::Program& p = *program.value();
    const bool capture = settings.key.effects & kEffectLevelCapture;

    p.set("u_height", 0);
    p.set("u_mapSize", glm::vec2(mMap->width(), mMap->height()));
    p.set("u_texelSize", mMap->texelSize());
    p.set("u_modelToWorld", settings.modelToWorld);
    p.set("u_worldToCamera", camera.worldToCamera());
    p.set("u_cameraToScreen", camera.cameraToScreen());
    p.set("u_normalMatrix", math::normalMatrix(settings.modelToWorld));
    p.set("u_cameraPosition", camera.position());
    p.set("u_lodScale", settings.lodScale);
    p.set("u_maxLevel", static_cast<float>(mInfo.maxTessLevel));
    p.set("u_heightRange", glm::vec2(mMap->minHeight(), mMap->maxHeight()));
    const ShadingParams& s = settings.shading;
    p.set("u_lightPosition", s.lightPosition);
    p.set("u_ambient", s.ambient);
    p.set("u_specular", s.specular);
    p.set("u_shininess", s.shininess);
    p.set("u_goochCool", s.goochCool);
    p.set("u_goochWarm", s.goochWarm);
    p.set("u_goochAlpha", s.goochAlpha);
    p.set("u_goochBeta", s.goochBeta);

    if (capture) {
        if (!mLevelCapture) {
            mLevelCapture = gl::Buffer::create("tessellation level capture");
            glNamedBufferStorage(mLevelCapture.id(),
                                 static_cast<GLsizeiptr>(sizeof(float) * 6 * mGrid.patchCount()), nullptr,
                                 GL_DYNAMIC_STORAGE_BIT);
        }
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mLevelCapture.id());
    }

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glUseProgram(p.id());
    glBindTextureUnit(0, mHeight.id());
    glBindVertexArray(mVao.id());
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    mQueries.begin();
    glDrawArrays(GL_PATCHES, 0, static_cast<GLsizei>(mGrid.corners.size()));
    mQueries.end();
    glBindVertexArray(0);
    glUseProgram(0);

    FrameStats stats;
    stats.patches = mGrid.patchCount();
    stats.counts = mQueries.read();
    if (capture) {
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        stats.predictedFromLevels = terrain::predictTriangles(capturedLevels(), settings.key.spacing, maxLevel());
    }
    return stats;
}

std::vector<terrain::QuadLevels> TerrainRenderer::capturedLevels() const {
    std::vector<terrain::QuadLevels> levels(static_cast<std::size_t>(mGrid.patchCount()));
    if (!mLevelCapture) return levels;
    std::vector<float> raw(levels.size() * 6);
    glGetNamedBufferSubData(mLevelCapture.id(), 0, static_cast<GLsizeiptr>(raw.size() * sizeof(float)), raw.data());
    for (std::size_t i = 0; i < levels.size(); ++i) {
        for (int k = 0; k < 4; ++k) levels[i].outer[k] = raw[i * 6 + k];
        levels[i].inner = {raw[i * 6 + 4], raw[i * 6 + 5]};
    }
    return levels;
}

}  // namespace tessera::render
