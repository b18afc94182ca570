// Default views of a heightmap: a camera that frames the whole terrain from above one corner, and a
// light from the north-west (the cartographic hillshade convention).
#pragma once

#include <glm/vec3.hpp>

#include "engine/math/Camera.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::terrain {

/// World extent of the map: x east = column * texel, z south = row * texel, y up in metres.
glm::dvec3 worldExtent(const Heightmap& map);

/// Eye above the south-west corner, looking at the centre; near/far from the extent.
math::CameraDesc overviewCamera(const Heightmap& map, double aspect, double fovYDegrees);

/// Moves the far plane out, where needed, to half again the farthest corner of the terrain's box
/// from the eye (model space): a camera placed far away still sees the terrain.
void reachWholeTerrain(math::CameraDesc& desc, const Heightmap& map);

glm::vec3 northWestLight(const Heightmap& map);

}  // namespace tessera::terrain
