// Shared-edge bit identity from transform feedback.
#include "tests/stability/Watertight.h"

#include <array>
#include <cmath>
#include <cstring>
#include <set>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/terrain/PrimitiveCount.h"

namespace tessera::test {
namespace {

using Bits = std::array<std::uint32_t, 3>;

Bits bits(const glm::vec3& v) {
    Bits b;
    std::memcpy(b.data(), &v, sizeof b);
    return b;
}

}  // namespace

void expectWatertight(render::TerrainRenderer& renderer, const math::Camera& camera, render::TerrainSettings s,
                      const std::string& where) {
    s.key.shading = render::Shading::Phong;
    s.key.effects = render::kEffectVertexCapture | render::kEffectLevelCapture;
    // World = model here, so a side is found by exact coordinates; the camera-relative path differs
    // only by the eye's translation in the same matrix, and the common-edge test covers it.
    s.cameraRelative = false;
    s.modelToWorld = glm::dmat4(1.0);
    const auto stats = renderer.draw(camera, s);
    ASSERT_TRUE(stats) << where << ": " << stats.error().message;
    const auto levels = renderer.capturedLevels();
    const auto vertices = renderer.capturedVertices(stats.value().counts.primitivesGenerated);
    const auto& grid = renderer.grid();
    const glm::vec2 texel = renderer.heightmap().spacing();
    const terrain::Spacing spacing = s.key.spacing;

    // Per patch, the distinct vertices on each of its four sides ([0] u=0, [1] v=0, [2] u=1, [3] v=1).
    std::vector<std::array<std::set<Bits>, 4>> sides(static_cast<std::size_t>(grid.patchCount()));
    std::size_t offset = 0;
    int badNormals = 0;
    for (int p = 0; p < grid.patchCount(); ++p) {
        const auto patch = static_cast<std::size_t>(p);
        const auto count = static_cast<std::size_t>(terrain::predictQuadTriangles(levels[patch], spacing, renderer.maxLevel()) * 3);
        ASSERT_LE(offset + count, vertices.size()) << where;
        const glm::vec2 lo = grid.corners[patch * 4], hi = grid.corners[patch * 4 + 2];
        for (std::size_t i = offset; i < offset + count; ++i) {
            const glm::vec3& v = vertices[i].world;
            if (v.x == lo.x * texel.x) sides[patch][0].insert(bits(v));
            if (v.z == lo.y * texel.y) sides[patch][1].insert(bits(v));
            if (v.x == hi.x * texel.x) sides[patch][2].insert(bits(v));
            if (v.z == hi.y * texel.y) sides[patch][3].insert(bits(v));
            // 1e-5: normalize() in float is within a few ulps of unit length.
            const glm::vec3& n = vertices[i].normal;
            badNormals += !(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) &&
                            std::fabs(glm::length(n) - 1.0f) < 1e-5f);
        }
        offset += count;
    }
    ASSERT_EQ(offset, vertices.size()) << where;
    EXPECT_EQ(badNormals, 0) << where << ": normals not finite or not unit length";
    const int merged = spacing == terrain::Spacing::Equal ? 0 : 2;
    for (int pz = 0; pz < grid.patchesZ; ++pz)
        for (int px = 0; px < grid.patchesX; ++px) {
            const auto p = static_cast<std::size_t>(pz * grid.patchesX + px);
            const auto segments = terrain::quadSegments(levels[p], spacing, renderer.maxLevel());
            // Sides on the map's border are left out: there an interior vertex of a fractional-odd
            // patch whose inner level is forced to 1 + 2^-16 lands exactly on the border (its
            // segment rounds to zero length in 16.16), which is degenerate but no crack.
            const bool shared[4] = {px > 0, pz > 0, px + 1 < grid.patchesX, pz + 1 < grid.patchesZ};
            for (int side = 0; side < 4; ++side) {
                if (!shared[side]) continue;
                const int n = static_cast<int>(sides[p][side].size()), expected = segments.outer[side] + 1;
                EXPECT_TRUE(n <= expected && n >= expected - merged)
                    << where << " patch " << p << " side " << side << ": " << n << " vertices, " << expected << " expected";
            }
            if (px + 1 < grid.patchesX) {
                EXPECT_EQ(sides[p][2], sides[p + 1][0]) << where << " patch " << p << " east";
            }
            if (pz + 1 < grid.patchesZ) {
                EXPECT_EQ(sides[p][3], sides[p + static_cast<std::size_t>(grid.patchesX)][1]) << where << " patch " << p << " south";
            }
        }
}

}  // namespace tessera::test
