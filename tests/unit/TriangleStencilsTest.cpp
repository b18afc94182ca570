// Triangle stencils against the data: the gap between a triangle and the data's mesh peaks at a
// point of the two meshes' overlay, here by hand where only one kind of point holds the peak.
#include <vector>

#include <gtest/gtest.h>

#include "engine/terrain/TriangleStencils.h"

using namespace tessera::terrain;

namespace {

// One triangle (corners in texels) over a patch of 2 x 2 texels with heights `texels` (3 x 3,
// row-major), its vertices at `heights`: the largest gap to the data's mesh the stencils find.
float gapOf(const std::vector<float>& texels, const std::vector<glm::vec2>& corners, const std::vector<float>& heights) {
    const Heightmap map = Heightmap::fromSamples(3, 3, texels, {}, "t").value();
    RingTriangle t;
    for (int i = 0; i < 3; ++i) t.uv[std::size_t(i)] = corners[std::size_t(i)] / 2.0f;
    const std::vector<std::vector<RingTriangle>> strips{{t}};
    const TriangleStencils s = TriangleStencils::strips(strips, 2, 2, ErrorReference::Data);
    PatchBatch batch;
    batch.width = batch.depth = 2;
    batch.lanes = PatchBatch::kFewLanes;
    batch.corners = {{0, 0}};
    std::vector<float> storage(PatchBatch::floats(2, 2, batch.lanes), 0.0f);
    batch.texels = storage.data();
    batch.gather(map);
    // The vertices in the order the stencils numbered them: the triangle's own.
    EXPECT_EQ(s.vertices.size(), 3u);
    std::vector<float> lanes(s.vertices.size() * std::size_t(batch.lanes), 0.0f);
    for (std::size_t v = 0; v < s.vertices.size(); ++v) lanes[v * std::size_t(batch.lanes)] = heights[v];
    float worst[PatchBatch::kSize] = {};
    s.measure(0, batch, lanes, worst);
    return worst[0];
}

}  // namespace

// A triangle inside the texel cells, 10 m up at one corner over flat data: the gap peaks at that
// vertex, inside a cell (a crossing halfway along a side holds 5 m, the texel under it none).
TEST(TriangleStencilsTest, AVertexInsideATexelCellHoldsThePeak) {
    EXPECT_FLOAT_EQ(gapOf(std::vector<float>(9, 0.0f), {{0.5f, 0.5f}, {1.5f, 0.5f}, {0.5f, 1.5f}}, {10.0f, 0.0f, 0.0f}), 10.0f);
}

// A flat triangle over a ridge 10 m high along the cell diagonal from texel (1, 0) to (0, 1) (the
// data's mesh may take that diagonal): its bottom side crosses the ridge at (0.8, 0.2), 10 m under
// it. Elsewhere the gap is less: 8 m where that side crosses the texel line x = 1, 4 m at the
// nearest vertex, none at the texel (1, 1) under the triangle's far side.
TEST(TriangleStencilsTest, ACrossingOfACellDiagonalHoldsThePeak) {
    const std::vector<float> ridge{0.0f, 10.0f, 0.0f, 10.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    EXPECT_FLOAT_EQ(gapOf(ridge, {{0.2f, 0.2f}, {1.8f, 0.2f}, {0.2f, 1.8f}}, {0.0f, 0.0f, 0.0f}), 10.0f);
}
