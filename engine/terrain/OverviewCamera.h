// Default views of a heightmap: a camera that frames the whole terrain from above one corner, and a
// light from the north-west (the cartographic hillshade convention).
#pragma once

#include <limits>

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

/// A lower bound on the distance from `eye` (model space) to any point of the terrain's surface:
/// the larger of its horizontal distance to the map and the lesser of r and its height above the
/// highest ground within r of it (ground farther off horizontally is farther than r), r being its
/// clearance above the ground beneath it. Past kClearanceScanTexels texels in that square, the
/// map's highest point stands in for the scan. 0 at or below the ground.
double terrainClearance(const Heightmap& map, const glm::dvec3& eye);
inline constexpr long long kClearanceScanTexels = 1 << 16;

/// The near plane that follows the eye's clearance: no visible point of the terrain lies nearer
/// along the view than 0.9 of terrainClearance() over the secant of the frame corner's angle
/// (math::CameraDesc's fov and aspect), so the ground in view is never clipped; at least
/// kLeastNear, and at most `most`.
double clearanceNear(const Heightmap& map, const math::CameraDesc& d, double most);
inline constexpr double kLeastNear = 0.05;

/// A camera at `eye` looking at `target` (model space) with the overview's up: far reaching the
/// whole terrain (reachWholeTerrain()), near following the eye's clearance (clearanceNear(), at
/// most the overview's near and `mostNear`). Classic depth.
math::CameraDesc viewCamera(const Heightmap& map, double aspect, double fovYDegrees, const glm::dvec3& eye, const glm::dvec3& target,
                            double mostNear = std::numeric_limits<double>::infinity());

glm::vec3 northWestLight(const Heightmap& map);

}  // namespace tessera::terrain
