// The RTIN reference: a flat map needs the two root triangles, full accuracy needs every texel
// cell's two, and the count grows monotonically as the error allowed shrinks.
#include <gtest/gtest.h>

#include "engine/terrain/Rtin.h"

using namespace tessera::terrain;

namespace {

Heightmap noisy(int w, int h) {
    std::vector<float> v(std::size_t(w) * h);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float((i * 7919) % 53);
    return Heightmap::fromSamples(w, h, v, {}, "noise").value();
}

}  // namespace

TEST(RtinTest, FlatNeedsTwoTrianglesAndFullAccuracyEveryCell) {
    const Rtin flat = Rtin::build(Heightmap::fromSamples(17, 17, std::vector<float>(17 * 17, 3.0f), {}, "flat").value());
    EXPECT_EQ(flat.gridSize(), 17);
    EXPECT_EQ(flat.triangles(0.0), 2);
    // Noise: every midpoint errs, so an error below all of them splits down to the cells.
    const Rtin full = Rtin::build(noisy(17, 17));
    EXPECT_EQ(full.triangles(-1.0), 2 * 16 * 16);
    EXPECT_EQ(full.triangles(1e9), 2);
}

TEST(RtinTest, FewerTrianglesForALargerErrorAndNoneOutsideTheMap) {
    const Rtin r = Rtin::build(noisy(17, 17));
    std::int64_t previous = r.triangles(-1.0);
    for (double metres : {0.5, 2.0, 8.0, 20.0, 60.0}) {
        const std::int64_t n = r.triangles(metres);
        EXPECT_LE(n, previous) << metres;
        previous = n;
    }
    // A map that is not 2^k + 1 is padded to the next one; the padding's triangles do not count:
    // at full accuracy, 2 a cell of the 13 x 9 map.
    const Rtin padded = Rtin::build(noisy(13, 9));
    EXPECT_EQ(padded.gridSize(), 17);
    EXPECT_EQ(padded.triangles(-1.0), 2 * 12 * 8);
}

TEST(RtinTest, OneRaisedTexelSplitsEveryTriangleAboveIt) {
    // Flat but for texel (1, 0), the midpoint of one of the smallest hypotenuses: every ancestor's
    // own midpoint is flat, so only the errors carried up the hierarchy can reach it.
    std::vector<float> v(17 * 17, 0.0f);
    v[1] = 10.0f;
    const Rtin r = Rtin::build(Heightmap::fromSamples(17, 17, v, {}, "bump").value());
    EXPECT_EQ(r.triangles(10.0), 2);
    // Splitting down to the texel takes a chain of splits from the root, each adding triangles
    // (and their diamond neighbours, for a crack-free mesh): far more than the two roots.
    EXPECT_GT(r.triangles(5.0), 10);
}
