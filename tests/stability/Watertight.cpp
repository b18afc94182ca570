// Shared-edge bit identity from transform feedback.
#include "tests/stability/Watertight.h"

#include <algorithm>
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
    const auto& tree = renderer.terrain().tree();
    const auto& nodes = renderer.drawnPatches();
    const glm::vec2 texel = renderer.terrain().heightmap().spacing();
    const terrain::Spacing spacing = s.key.spacing;
    ASSERT_EQ(levels.size(), nodes.size()) << where;

    // Per drawn patch, the distinct vertices on each of its four sides ([0] u=0, [1] v=0, [2] u=1,
    // [3] v=1); and which drawn patch covers each base patch.
    const terrain::PatchGrid& base = tree.levels.front();
    std::vector<int> cover(static_cast<std::size_t>(base.patchCount()), -1);
    std::vector<std::array<std::set<Bits>, 4>> sides(nodes.size());
    std::size_t offset = 0;
    int badNormals = 0;
    for (std::size_t p = 0; p < nodes.size(); ++p) {
        const terrain::PatchNode& node = nodes[p];
        const int n = 1 << node.level;
        for (int z = node.pz * n; z < std::min((node.pz + 1) * n, base.patchesZ); ++z)
            for (int x = node.px * n; x < std::min((node.px + 1) * n, base.patchesX); ++x) cover[std::size_t(z * base.patchesX + x)] = int(p);
        const auto count = static_cast<std::size_t>(terrain::predictQuadTriangles(levels[p], spacing, renderer.maxLevel()) * 3);
        ASSERT_LE(offset + count, vertices.size()) << where;
        const auto& corners = tree.levels[std::size_t(node.level)].corners;
        const std::size_t q = std::size_t(node.pz * tree.levels[std::size_t(node.level)].patchesX + node.px) * 4;
        const glm::vec2 lo = corners[q], hi = corners[q + 2];
        for (std::size_t i = offset; i < offset + count; ++i) {
            const glm::vec3& v = vertices[i].world;
            if (v.x == lo.x * texel.x) sides[p][0].insert(bits(v));
            if (v.z == lo.y * texel.y) sides[p][1].insert(bits(v));
            if (v.x == hi.x * texel.x) sides[p][2].insert(bits(v));
            if (v.z == hi.y * texel.y) sides[p][3].insert(bits(v));
            // 1e-5: normalize() in float is within a few ulps of unit length.
            const glm::vec3& nrm = vertices[i].normal;
            badNormals += !(std::isfinite(nrm.x) && std::isfinite(nrm.y) && std::isfinite(nrm.z) &&
                            std::fabs(glm::length(nrm) - 1.0f) < 1e-5f);
        }
        offset += count;
    }
    ASSERT_EQ(offset, vertices.size()) << where;
    ASSERT_EQ(std::count(cover.begin(), cover.end(), -1), 0) << where << ": base patches no drawn patch covers";
    EXPECT_EQ(badNormals, 0) << where << ": normals not finite or not unit length";
    const int merged = spacing == terrain::Spacing::Equal ? 0 : 2;
    for (std::size_t p = 0; p < nodes.size(); ++p) {
        const terrain::PatchNode& node = nodes[p];
        const auto segments = terrain::quadSegments(levels[p], spacing, renderer.maxLevel());
        const int n = 1 << node.level;
        const int x0 = node.px * n, z0 = node.pz * n;
        const int x1 = std::min(x0 + n, base.patchesX) - 1, z1 = std::min(z0 + n, base.patchesZ) - 1;
        // The base patches across each side, at its first and its last base patch.
        const int across[4][4] = {{x0 - 1, z0, x0 - 1, z1}, {x0, z0 - 1, x1, z0 - 1}, {x1 + 1, z0, x1 + 1, z1}, {x0, z1 + 1, x1, z1 + 1}};
        for (int side = 0; side < 4; ++side) {
            const int* a = across[side];
            // Sides on the map's border are left out: there an interior vertex of a fractional-odd
            // patch whose inner level is forced to 1 + 2^-16 lands exactly on the border (its
            // segment rounds to zero length in 16.16), which is degenerate but no crack.
            if (a[0] < 0 || a[1] < 0 || a[2] >= base.patchesX || a[3] >= base.patchesZ) continue;
            const int count = static_cast<int>(sides[p][std::size_t(side)].size()), expected = segments.outer[std::size_t(side)] + 1;
            EXPECT_TRUE(count <= expected && count >= expected - merged)
                << where << " patch " << p << " side " << side << ": " << count << " vertices, " << expected << " expected";
            const auto first = std::size_t(cover[std::size_t(a[1] * base.patchesX + a[0])]);
            const auto last = std::size_t(cover[std::size_t(a[3] * base.patchesX + a[2])]);
            const std::size_t opposite = std::size_t((side + 2) % 4);
            if (nodes[first].level == node.level && side >= 2) {
                EXPECT_EQ(sides[p][std::size_t(side)], sides[first][opposite]) << where << " patch " << p << " side " << side;
            } else if (nodes[first].level == node.level - 1) {
                // A 2:1 join: the coarse side's vertices are exactly its two fine sides'.
                EXPECT_NE(first, last) << where << " patch " << p << " side " << side;
                std::set<Bits> fine = sides[first][opposite];
                fine.insert(sides[last][opposite].begin(), sides[last][opposite].end());
                EXPECT_EQ(sides[p][std::size_t(side)], fine) << where << " patch " << p << " side " << side << " (2:1 join)";
            } else {
                EXPECT_TRUE(nodes[first].level == node.level || nodes[first].level == node.level + 1)
                    << where << " patch " << p << " side " << side << ": neighbour at level " << nodes[first].level;
            }
        }
    }
}

}  // namespace tessera::test
