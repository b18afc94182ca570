// CPU twin of the control shader's distance LOD (shaders/terrain/lod.glsl): the same expressions
// in the same order, so the levels it predicts match the GPU's up to float rounding.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchGrid.h"
#include "engine/terrain/TessLevels.h"

namespace tessera::terrain {

struct DistanceLodParams {
    float lodScale = 64.0f;  // level of an edge seen at a distance equal to its length
    float maxLevel = 64.0f;  // GL_MAX_TESS_GEN_LEVEL
};

/// Below this distance (metres) an edge counts as this far: keeps the level finite at the camera.
inline constexpr float kMinLodDistance = 1e-3f;

/// Level of one edge from its two world-space end points alone, in canonical end-point order.
float distanceEdgeLevel(glm::vec3 a, glm::vec3 b, const glm::vec3& camera, const DistanceLodParams& params);

/// Outer and inner levels of every patch of the grid.
std::vector<QuadLevels> distanceLevels(const PatchGrid& grid, const Heightmap& map, const glm::mat4& modelToWorld,
                                       const glm::vec3& camera, const DistanceLodParams& params);

}  // namespace tessera::terrain
