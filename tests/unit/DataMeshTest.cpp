// The data's mesh: the cell diagonals read from a patch's triangles, its heights on those
// triangles, and the refusals of triangles that are not two a cell.
#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "engine/terrain/DataMesh.h"
#include "tests/unit/LodFixtures.h"

using namespace tessera;
using terrain::DataMesh;
using terrain::RingTriangle;

namespace {

// A w x d patch's triangles with every cell split along `main` (its (0,0)-(1,1) diagonal) or not.
std::vector<RingTriangle> grid(int w, int d, bool main) {
    std::vector<RingTriangle> out;
    for (int j = 0; j < d; ++j)
        for (int i = 0; i < w; ++i) {
            const auto uv = [&](int x, int z) { return glm::vec2(float(i + x) / float(w), float(j + z) / float(d)); };
            if (main) {
                out.push_back({{uv(0, 0), uv(1, 0), uv(1, 1)}});
                out.push_back({{uv(0, 0), uv(1, 1), uv(0, 1)}});
            } else {
                out.push_back({{uv(0, 0), uv(1, 0), uv(0, 1)}});
                out.push_back({{uv(1, 0), uv(1, 1), uv(0, 1)}});
            }
        }
    return out;
}

}  // namespace

TEST(DataMeshTest, HeightsLieOnTheDiagonalsOfTheDriversTriangles) {
    // 6 x 6 texels in patches of 4: sizes 4x4, 1x4, 4x1 and 1x1. One peak, h = 8 at (1, 1) only.
    const terrain::Heightmap map = test::syntheticMap(6, 6, [](int x, int z) { return x == 1 && z == 1 ? 8.0f : 0.0f; }, "peak");
    const auto sizes = DataMesh::patchSizes(map, 4);
    ASSERT_EQ(sizes.size(), 4u);
    std::map<std::pair<int, int>, std::vector<RingTriangle>> tris;
    for (const auto& [w, d] : sizes) tris[{w, d}] = grid(w, d, w == 4 && d == 4);
    auto mesh = DataMesh::create(map, 4, tris);
    ASSERT_TRUE(mesh) << mesh.error().message;
    const double sx = map.spacing().x, sz = map.spacing().y;
    // At texels the data itself.
    EXPECT_EQ(mesh.value().heightAt(1 * sx, 1 * sz), 8.0);
    EXPECT_EQ(mesh.value().heightAt(2 * sx, 1 * sz), 0.0);
    // Cell (0, 0) of the 4x4 patch is split along (0,0)-(1,1), which holds the peak: its centre
    // is half of it; the bilinear surface is a quarter.
    EXPECT_DOUBLE_EQ(mesh.value().heightAt(0.5 * sx, 0.5 * sz), 4.0);
    EXPECT_DOUBLE_EQ(map.heightAt(0.5 * sx, 0.5 * sz), 2.0);
    // Cell (1, 0) has the peak at its (0, 1) corner, off its main diagonal: linear on the
    // triangle (0,0), (1,1), (0,1) -- at (0.25, 0.75) a weight of 0.5 on the peak.
    EXPECT_DOUBLE_EQ(mesh.value().heightAt(1.25 * sx, 0.75 * sz), 4.0);
    // Flipping the 4x4 patch's diagonals moves the peak's cell centre to 0 (the other diagonal).
    tris[{4, 4}] = grid(4, 4, false);
    auto flipped = DataMesh::create(map, 4, tris);
    ASSERT_TRUE(flipped);
    EXPECT_DOUBLE_EQ(flipped.value().heightAt(0.5 * sx, 0.5 * sz), 0.0);
}

TEST(DataMeshTest, TrianglesThatAreNotTwoACellAreRefused) {
    const terrain::Heightmap map = test::syntheticMap(6, 6, [](int, int) { return 0.0f; }, "flat");
    std::map<std::pair<int, int>, std::vector<RingTriangle>> tris;
    for (const auto& [w, d] : DataMesh::patchSizes(map, 4)) tris[{w, d}] = grid(w, d, true);
    // One triangle too few.
    auto fewer = tris;
    fewer[{4, 4}].pop_back();
    EXPECT_FALSE(DataMesh::create(map, 4, fewer));
    // A vertex between texels.
    auto off = tris;
    off[{4, 4}][0].uv[1].x += 0.1f;
    EXPECT_FALSE(DataMesh::create(map, 4, off));
    // A cell split by both diagonals.
    auto both = tris;
    both[{4, 4}][1] = grid(4, 4, false)[1];
    EXPECT_FALSE(DataMesh::create(map, 4, both));
    // A size missing.
    auto missing = tris;
    missing.erase({1, 1});
    EXPECT_FALSE(DataMesh::create(map, 4, missing));
    EXPECT_TRUE(DataMesh::create(map, 4, tris));
}
