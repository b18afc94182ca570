// Popping along a slow flight: the frame-to-frame jump of the surface in pixels caused by the
// levels changing, per spacing mode. Fractional spacing morphs vertices in as a level grows;
// equal spacing inserts them whole, so it must pop more: compared on the mean over frames of
// each frame's largest jump, which one pixel cannot set (the single largest jump of the flight
// is printed beside it; on the hills fractional odd's and equal's lie within 4% of each other).
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/bench/Popping.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/gl/TestTerrain.h"

using namespace tessera;
using terrain::Spacing;

namespace {

class PoppingGLTest : public test::GlTest {};

void expectFractionalPopsLess(const test::TestTerrain& terrain) {
    bench::BenchConfig c;
    c.width = 160;
    c.height = 120;
    c.patchTexels = 32;
    const auto flight = bench::FlightPath::overview(terrain.map, 0.0);
    double popped[3] = {};
    const Spacing spacings[] = {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd};
    for (int i = 0; i < 3; ++i) {
        c.spacing = spacings[i];
        // Distance LOD: continuous levels, so each spacing's own way of growing a level shows.
        const auto r = bench::measurePopping(terrain.map, flight, c, test::contextInfo(), terrain::LodPolicy::Distance, 128.0f, 12);
        ASSERT_TRUE(r) << terrain.name << ": " << r.error().message;
        ASSERT_EQ(r.value().frames, 12);
        popped[i] = r.value().meanPx;
        std::printf("%s, %s: largest jump %.3f px, mean per frame %.3f px\n", terrain.name.c_str(),
                    std::string(terrain::spacingName(spacings[i])).c_str(), r.value().maxPx, r.value().meanPx);
    }
    EXPECT_GT(popped[0], 0.0) << terrain.name << ": no level changed along the flight, so the test would show nothing";
    EXPECT_LT(popped[1], popped[0]) << terrain.name << ": fractional_even should pop less than equal";
    EXPECT_LT(popped[2], popped[0]) << terrain.name << ": fractional_odd should pop less than equal";
}

TEST_F(PoppingGLTest, FractionalSpacingPopsLessThanEqualSpacing) {
    const test::TestTerrain real = test::realOrShipped();
    expectFractionalPopsLess(real);
    if (real.name != "hills") expectFractionalPopsLess({test::shippedHills(), "hills"});
}

}  // namespace
