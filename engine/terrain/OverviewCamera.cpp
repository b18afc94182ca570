// Default camera and light for a heightmap.
#include "engine/terrain/OverviewCamera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "engine/terrain/LodPolicy.h"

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

double terrainClearance(const Heightmap& map, const glm::dvec3& eye) {
    const glm::dvec2 texel(map.spacing());
    const glm::dvec3 e = worldExtent(map);
    const double dx = std::max({0.0, -eye.x, eye.x - e.x}), dz = std::max({0.0, -eye.z, eye.z - e.z});
    const double beside = std::hypot(dx, dz);
    // The ground beneath (the nearest texel's cell, by its highest corner), or the map's top outside it.
    const auto cellTop = [&](int x, int z) {
        const int x1 = std::min(x + 1, map.width() - 1), z1 = std::min(z + 1, map.height() - 1);
        return std::max({map.at(x, z), map.at(x1, z), map.at(x, z1), map.at(x1, z1)});
    };
    const auto column = [&](double m, double step, int n) { return std::clamp(int(std::floor(m / step)), 0, n - 1); };
    const double below = beside > 0.0 ? map.maxHeight() : cellTop(column(eye.x, texel.x, map.width()), column(eye.z, texel.y, map.height()));
    const double r = std::max(eye.y - below, 0.0);
    if (r <= 0.0) return beside;
    const int x0 = column(eye.x - r, texel.x, map.width()), x1 = std::min(column(eye.x + r, texel.x, map.width()) + 1, map.width() - 1);
    const int z0 = column(eye.z - r, texel.y, map.height()), z1 = std::min(column(eye.z + r, texel.y, map.height()) + 1, map.height() - 1);
    double top = map.maxHeight();
    if ((long long)(x1 - x0 + 1) * (z1 - z0 + 1) <= kClearanceScanTexels) {
        top = -std::numeric_limits<double>::infinity();
        for (int z = z0; z <= z1; ++z)
            for (int x = x0; x <= x1; ++x) top = std::max(top, double(map.at(x, z)));
    }
    return std::max(beside, std::min(r, std::max(eye.y - top, 0.0)));
}

double clearanceNear(const Heightmap& map, const math::CameraDesc& d, double most) {
    // A point at distance D is at view depth at least D cos(theta), theta at most the corner's angle.
    const double secant = std::sqrt(double(offAxisFactor(d.fovYDegrees, d.aspect)));
    return std::clamp(0.9 * terrainClearance(map, d.eye) / secant, kLeastNear, std::max(most, kLeastNear));
}

math::CameraDesc viewCamera(const Heightmap& map, double aspect, double fovYDegrees, const glm::dvec3& eye, const glm::dvec3& target,
                            double mostNear) {
    math::CameraDesc d = overviewCamera(map, aspect, fovYDegrees);
    d.eye = eye;
    d.target = target;
    d.near = clearanceNear(map, d, std::min(d.near, mostNear));
    reachWholeTerrain(d, map);
    return d;
}

glm::vec3 northWestLight(const Heightmap& map) {
    const glm::dvec3 e = worldExtent(map);
    const double size = std::max(e.x, e.z);
    return glm::vec3(-1.0 * size, map.maxHeight() + 1.2 * size, -1.0 * size);
}

}  // namespace tessera::terrain
