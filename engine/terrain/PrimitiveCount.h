// Exact count of the triangles the tessellator makes for one quad patch (GL 4.6 section 11.2.2),
// with the D3D11 reference tessellator's 16.16 fixed-point rounding of fractional levels.
#pragma once

#include <cstdint>
#include <span>

#include "engine/terrain/TessLevels.h"

namespace tessera::terrain {

/// Segments along each edge and across the interior after clamping and rounding; outer[i] == 0 for
/// every edge when the patch is discarded (an outer level <= 0 or NaN).
struct QuadSegments {
    std::array<int, 4> outer{};
    std::array<int, 2> inner{};
    bool discarded = false;
    bool minimal = false;  // every level exactly one: the quad is split into two triangles
};

/// How the tessellator subdivides a patch with these levels; maxLevel is GL_MAX_TESS_GEN_LEVEL.
QuadSegments quadSegments(const QuadLevels& levels, Spacing spacing, int maxLevel);

/// sum(outer) + 2(i0-1)(i1-1) - 2, 2 for the minimal quad, 0 for a discarded patch.
std::int64_t predictQuadTriangles(const QuadLevels& levels, Spacing spacing, int maxLevel);

/// Sum over many patches.
std::int64_t predictTriangles(std::span<const QuadLevels> levels, Spacing spacing, int maxLevel);

}  // namespace tessera::terrain
