// Synthetic maps and LOD views shared by the LOD unit tests.
#pragma once

#include <utility>
#include <vector>

#include "engine/math/Camera.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/LodPolicy.h"

namespace tessera::test {

/// A width x height map of height(x, z) metres, 10 m texels.
template <class Height>
terrain::Heightmap syntheticMap(int width, int height, Height&& heightAt, const char* name) {
    std::vector<float> s(static_cast<std::size_t>(width) * height);
    for (int z = 0; z < height; ++z)
        for (int x = 0; x < width; ++x) s[static_cast<std::size_t>(z) * width + x] = heightAt(x, z);
    return terrain::Heightmap::fromSamples(width, height, std::move(s), terrain::squareTexels(1.0, 0.0, 10.0, 4096), name).value();
}

/// Model = world, the camera at eye looking at target, 4:3; the view direction left out (zero:
/// error-bounded LOD then judges by distance alone).
inline terrain::LodView viewFrom(const glm::vec3& eye, const glm::vec3& target) {
    math::CameraDesc d;
    d.eye = eye;
    d.target = target;
    d.aspect = 4.0 / 3.0;
    d.near = 1.0;
    d.far = 1e6;
    const auto c = math::Camera::create(d).value();
    return {glm::mat4(1.0f), eye, eye, c.worldToCamera(), c.cameraToScreen() * c.worldToCamera()};
}

}  // namespace tessera::test
