// Default camera and light for a heightmap.
#include "engine/terrain/OverviewCamera.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace tessera::terrain {

glm::dvec3 worldExtent(const Heightmap& map) {
    return {double(map.width() - 1) * map.spacing().x, double(map.maxHeight()) - map.minHeight(),
            double(map.height() - 1) * map.spacing().y};
}

math::CameraDesc overviewCamera(const Heightmap& map, double aspect, double fovYDegrees) {
    const glm::dvec3 e = worldExtent(map);
    const double size = std::max({e.x, e.z, 1e-3});
    math::CameraDesc d;
    d.target = {e.x * 0.5, map.minHeight() + e.y * 0.3, e.z * 0.5};
    d.eye = {-0.25 * e.x, map.maxHeight() + 0.55 * size, 1.25 * e.z};
    d.up = {0.0, 1.0, 0.0};
    d.fovYDegrees = fovYDegrees;
    d.aspect = aspect;
    d.near = size * 1e-3;
    d.far = size * 10.0 + e.y * 4.0;
    return d;
}

void reachWholeTerrain(math::CameraDesc& d, const Heightmap& map) {
    const glm::dvec3 e = worldExtent(map);
    double farthest = 0.0;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner((i & 1) ? e.x : 0.0, (i & 2) ? double(map.maxHeight()) : double(map.minHeight()),
                                (i & 4) ? e.z : 0.0);
        farthest = std::max(farthest, glm::length(corner - d.eye));
    }
    d.far = std::max(d.far, farthest * 1.5);
}

glm::vec3 northWestLight(const Heightmap& map) {
    const glm::dvec3 e = worldExtent(map);
    const double size = std::max(e.x, e.z);
    return glm::vec3(-1.0 * size, map.maxHeight() + 1.2 * size, -1.0 * size);
}

}  // namespace tessera::terrain
