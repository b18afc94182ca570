// Distance LOD on the CPU, mirroring shaders/terrain/lod.glsl.
#include "engine/terrain/DistanceLod.h"

#include <algorithm>
#include <utility>

#include <glm/geometric.hpp>

namespace tessera::terrain {
namespace {

float levelFor(float length, float distance, const DistanceLodParams& params) {
    return std::clamp(params.lodScale * length / std::max(distance, kMinLodDistance), 1.0f, params.maxLevel);
}

}  // namespace

float distanceEdgeLevel(glm::vec3 a, glm::vec3 b, const glm::vec3& camera, const DistanceLodParams& params) {
    if (b.x < a.x || (b.x == a.x && b.z < a.z)) std::swap(a, b);
    const glm::vec3 mid = (a + b) * 0.5f;
    const float length = glm::length(glm::vec2(b.x - a.x, b.z - a.z));
    return levelFor(length, glm::length(camera - mid), params);
}

std::vector<QuadLevels> distanceLevels(const PatchGrid& grid, const Heightmap& map, const glm::mat4& modelToWorld,
                                       const glm::vec3& camera, const DistanceLodParams& params) {
    std::vector<QuadLevels> levels(static_cast<std::size_t>(grid.patchCount()));
    const float texel = map.texelSize();
    for (std::size_t p = 0; p < levels.size(); ++p) {
        glm::vec3 c[4];
        for (int i = 0; i < 4; ++i) {
            const glm::vec2 t = grid.corners[p * 4 + i];
            const glm::vec4 local(t.x * texel, map.at(static_cast<int>(t.x), static_cast<int>(t.y)), t.y * texel, 1.0f);
            c[i] = glm::vec3(modelToWorld * local);
        }
        QuadLevels& l = levels[p];
        l.outer[0] = distanceEdgeLevel(c[0], c[3], camera, params);
        l.outer[1] = distanceEdgeLevel(c[0], c[1], camera, params);
        l.outer[2] = distanceEdgeLevel(c[1], c[2], camera, params);
        l.outer[3] = distanceEdgeLevel(c[3], c[2], camera, params);
        const glm::vec3 centre = (c[0] + c[1] + c[2] + c[3]) * 0.25f;
        const float centreDistance = glm::length(camera - centre);
        l.inner[0] = levelFor(glm::length(glm::vec2(c[1].x - c[0].x, c[1].z - c[0].z)), centreDistance, params);
        l.inner[1] = levelFor(glm::length(glm::vec2(c[3].x - c[0].x, c[3].z - c[0].z)), centreDistance, params);
    }
    return levels;
}

}  // namespace tessera::terrain
