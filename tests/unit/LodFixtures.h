// Synthetic maps and LOD views shared by the LOD unit tests.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "engine/math/Camera.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/RingPatterns.h"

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

/// Ring patterns made up on the CPU (the tables measure whatever triangles they are given), inner
/// levels up to maxInner. Side 1 (v = 0): a fan from the edge's ends up to the first ring, shaped
/// by the pair; the other sides are the same pattern turned about the patch's centre.
inline terrain::RingPatterns madeUpRings(int maxInner, int maxLevel) {
    terrain::RingPatterns rings;
    rings.maxInner = maxInner;
    rings.maxLevel = maxLevel;
    const auto turn = [](glm::vec2 p, int side) {
        for (int i = 1; i < side; ++i) p = {1.0f - p.y, p.x};
        return side == 0 ? glm::vec2(p.y, 1.0f - p.x) : p;
    };
    for (int side = 0; side < 4; ++side) {
        rings.strips[std::size_t(side)].resize(std::size_t(rings.pairCount()));
        for (int inner = 1; inner <= rings.maxInner; ++inner)
            for (int outer = 1; outer <= rings.maxLevel; ++outer) {
                const int pair = rings.pairIndex(outer, inner);
                if (pair < 0) continue;
                const float d = 1.0f / float(inner), m = float(outer % 5 + 1) / 6.0f;
                for (const auto& t : {std::array<glm::vec2, 3>{{{0, 0}, {m, 0}, {m, d}}}, std::array<glm::vec2, 3>{{{m, 0}, {1, 0}, {m, d}}},
                                      std::array<glm::vec2, 3>{{{0, 0}, {m, d}, {0, d}}}})
                    rings.strips[std::size_t(side)][std::size_t(pair)].push_back({{turn(t[0], side), turn(t[1], side), turn(t[2], side)}});
            }
    }
    return rings;
}

}  // namespace tessera::test
