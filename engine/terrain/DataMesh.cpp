// The data's mesh: a diagonal per texel cell, read from the driver's own triangles.
#include "engine/terrain/DataMesh.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace tessera::terrain {

std::vector<std::pair<int, int>> DataMesh::patchSizes(const Heightmap& map, int n) {
    std::set<std::pair<int, int>> sizes;
    for (int z0 = 0; z0 < map.height() - 1; z0 += n)
        for (int x0 = 0; x0 < map.width() - 1; x0 += n) sizes.insert({std::min(n, map.width() - 1 - x0), std::min(n, map.height() - 1 - z0)});
    return {sizes.begin(), sizes.end()};
}

core::Result<DataMesh> DataMesh::create(const Heightmap& map, int patchTexels,
                                        const std::map<std::pair<int, int>, std::vector<RingTriangle>>& triangles) {
    DataMesh mesh;
    mesh.mMap = &map;
    mesh.mPatchTexels = patchTexels;
    for (const auto& [size, tris] : triangles) {
        const auto [w, d] = size;
        // 1: main diagonal, 0: the other, -1: not yet seen; each cell's two triangles must agree.
        std::vector<char> cells(std::size_t(w) * d, char(-1));
        const auto refuse = [w = w, d = d](const std::string& why) {
            return core::makeError(core::ErrorCode::ContextUnavailable, "the driver's triangulation of a " + std::to_string(w) + "x" +
                                                                      std::to_string(d) + " patch at a segment per texel " + why);
        };
        if (tris.size() != std::size_t(2) * w * d) return refuse("has " + std::to_string(tris.size()) + " triangles, not two a cell");
        for (const RingTriangle& t : tris) {
            glm::ivec2 corner[3];
            glm::vec2 centre(0.0f);
            for (int k = 0; k < 3; ++k) {
                const glm::vec2 p = t.uv[std::size_t(k)] * glm::vec2(float(w), float(d));
                corner[k] = glm::ivec2(std::lround(p.x), std::lround(p.y));
                if (std::fabs(p.x - float(corner[k].x)) > 1e-3f || std::fabs(p.y - float(corner[k].y)) > 1e-3f)
                    return refuse("has a vertex off the texels");
                centre += p / 3.0f;
            }
            const glm::ivec2 cell(int(std::floor(centre.x)), int(std::floor(centre.y)));
            if (cell.x < 0 || cell.y < 0 || cell.x >= w || cell.y >= d) return refuse("has a triangle outside the patch");
            // The triangle's corners at (0, 0) and (1, 1) of its cell make the main diagonal.
            bool low = false, high = false;
            for (const glm::ivec2& c : corner) low |= c == cell, high |= c == cell + glm::ivec2(1);
            const char diagonal = low && high ? 1 : 0;
            char& seen = cells[std::size_t(cell.y) * w + cell.x];
            if (seen >= 0 && seen != diagonal) return refuse("splits a cell by both diagonals");
            seen = diagonal;
        }
        if (std::count(cells.begin(), cells.end(), char(-1)) != 0) return refuse("leaves a cell uncovered");
        mesh.mDiagonals[size] = std::move(cells);
    }
    for (const auto& size : patchSizes(map, patchTexels))
        if (!mesh.mDiagonals.count(size))
            return core::makeError(core::ErrorCode::ContextUnavailable,
                                   "no triangulation of the " + std::to_string(size.first) + "x" + std::to_string(size.second) + " patches");
    return mesh;
}

double DataMesh::heightAt(double x, double z) const {
    const Heightmap& m = *mMap;
    const double tx = std::clamp(x / m.spacing().x, 0.0, double(m.width() - 1)), tz = std::clamp(z / m.spacing().y, 0.0, double(m.height() - 1));
    const int i = std::min(int(tx), m.width() - 2), j = std::min(int(tz), m.height() - 2);
    const double fx = tx - i, fz = tz - j;
    const int n = mPatchTexels, px = i / n, pz = j / n;
    const int w = std::min(n, m.width() - 1 - px * n), d = std::min(n, m.height() - 1 - pz * n);
    const double h00 = m.at(i, j), h10 = m.at(i + 1, j), h01 = m.at(i, j + 1), h11 = m.at(i + 1, j + 1);
    if (mainDiagonal(w, d, i - px * n, j - pz * n))
        return fx >= fz ? h00 + fx * (h10 - h00) + fz * (h11 - h10) : h00 + fz * (h01 - h00) + fx * (h11 - h01);
    return fx + fz <= 1.0 ? h00 + fx * (h10 - h00) + fz * (h01 - h00) : h11 + (1.0 - fx) * (h01 - h11) + (1.0 - fz) * (h10 - h11);
}

}  // namespace tessera::terrain
