// Flight paths: parsing with file:line errors, smooth interpolation through the keyframes,
// round trip through the text format, and the default flight's clearance.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/bench/FlightPath.h"

using tessera::bench::FlightPath;
using tessera::core::ErrorCode;

namespace {

const char* kFlight =
    "tessera-flight 1\n"
    "# a comment line\n"
    "0   0 100 0    10 0 10\n"
    "2   50 120 0   60 0 10   # trailing comment\n"
    "5   80 90 40   90 0 50\n";

void expectError(const std::string& text, const std::string& message) {
    const auto f = FlightPath::parse(text, "f.flight");
    ASSERT_FALSE(f) << text;
    EXPECT_EQ(f.error().code, ErrorCode::FileCorrupt);
    EXPECT_EQ(f.error().message, message);
}

}  // namespace

TEST(FlightPathTest, ParsesAndPassesThroughEveryKeyframe) {
    const auto f = FlightPath::parse(kFlight, "f.flight");
    ASSERT_TRUE(f) << f.error().message;
    ASSERT_EQ(f.value().keyframes().size(), 3u);
    EXPECT_DOUBLE_EQ(f.value().duration(), 5.0);
    for (const auto& k : f.value().keyframes()) {
        const auto at = f.value().at(k.time);
        EXPECT_NEAR(at.eye.x, k.eye.x, 1e-9);
        EXPECT_NEAR(at.eye.y, k.eye.y, 1e-9);
        EXPECT_NEAR(at.target.z, k.target.z, 1e-9);
    }
    // Between keys the path is smooth: no jump across a key (C1 Hermite), and clamped at the ends.
    const double eps = 1e-6;
    const auto before = f.value().at(2.0 - eps), after = f.value().at(2.0 + eps);
    EXPECT_NEAR(before.eye.x, after.eye.x, 1e-3);
    EXPECT_EQ(f.value().at(-10).eye, f.value().keyframes().front().eye);
    EXPECT_EQ(f.value().at(99).eye, f.value().keyframes().back().eye);
}

TEST(FlightPathTest, RoundTripsThroughItsTextFormatExactly) {
    // Values with no short decimal form: serialisation writes the shortest text that reads back
    // as the same double, so every number must come back bit for bit.
    std::vector<tessera::bench::Keyframe> keys{
        {0.1 + 0.2, {1.0 / 3.0, 2.0 / 3.0, -1e-300}, {123456.789012345678, 1e9, -0.0}},
        {7.0 / 3.0, {std::nextafter(1.0, 2.0), 4.9e-324, 6378137.000000001}, {-1e9, 0.1, 299792458.5}}};
    const auto f = FlightPath::fromKeyframes(keys, "awkward");
    ASSERT_TRUE(f) << f.error().message;
    const auto g = FlightPath::parse(f.value().serialize(), "again");
    ASSERT_TRUE(g) << g.error().message;
    ASSERT_EQ(g.value().keyframes().size(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const auto& k = g.value().keyframes()[i];
        EXPECT_EQ(k.time, keys[i].time) << i;
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(k.eye[c], keys[i].eye[c]) << i << " eye " << c;
            EXPECT_EQ(k.target[c], keys[i].target[c]) << i << " target " << c;
        }
    }
    EXPECT_EQ(g.value().serialize(), f.value().serialize());
}

TEST(FlightPathTest, RefusesBrokenFilesNamingTheLine) {
    expectError("", "flight 'f.flight': empty: the first line must be 'tessera-flight 1'");
    expectError("tessera-flight 2\n", "flight 'f.flight':1: the first line must be 'tessera-flight 1'");
    expectError("tessera-flight 1\n0 1 2 3 4 5\n", "flight 'f.flight':2: expected 7 finite numbers: time, eye x y z, target x y z");
    expectError("tessera-flight 1\n0 1 2 3 4 5 6 7\n", "flight 'f.flight':2: unexpected '7' after the 7 numbers");
    expectError("tessera-flight 1\n0 1 2 3 4 5 6\n0 1 2 3 4 5 7\n",
                "flight 'f.flight':3: time 0.000000 is not later than the keyframe before");
    expectError("tessera-flight 1\n0 1 2 3 1 2 3\n", "flight 'f.flight':2: eye and target are the same point");
    expectError("tessera-flight 1\n0 1 2 nan 4 5 6\n1 1 2 3 4 5 6\n", "flight 'f.flight':2: expected 7 finite numbers: time, eye x y z, target x y z");
    expectError("tessera-flight 1\n0 1 2 3 4 5 6\n", "flight 'f.flight': needs at least two keyframes, has 1");
    expectError("tessera-flight 1\nzero 1 2 3 4 5 6\n", "flight 'f.flight':2: expected 7 finite numbers: time, eye x y z, target x y z");
}

TEST(FlightPathTest, DefaultFlightKeepsTheFullResolutionFloorUnderItsPixelBound) {
    std::vector<float> h(33 * 33);
    for (std::size_t i = 0; i < h.size(); ++i) h[i] = float((i * 7919) % 97);
    const auto map = tessera::terrain::Heightmap::fromSamples(33, 33, h, tessera::terrain::squareTexels(1.0, 0.0, 10.0, 4096), "noise").value();
    // The full-resolution surface's own error: the largest twist |h00 + h11 - h10 - h01| / 4 of a
    // texel cell (computed here, not taken from the code under test).
    double floorMetres = 0.0;
    for (int z = 0; z + 1 < 33; ++z)
        for (int x = 0; x + 1 < 33; ++x)
            floorMetres = std::max(floorMetres, std::fabs(double(map.at(x, z)) + map.at(x + 1, z + 1) - map.at(x + 1, z) -
                                                          map.at(x, z + 1)) / 4.0);
    ASSERT_GT(floorMetres, 10.0);  // noisy enough that the bound, not the 12% clearance, sets the height
    const double focal = 257.0;
    const FlightPath f = FlightPath::overview(map, focal);
    // No point of the terrain is nearer the eye than its height above the highest ground, so the
    // floor seen from anywhere on the flight projects to at most floor * focal / that height.
    // 1e-9 relative: the interpolated height is the keyframes' height up to rounding.
    for (double t = f.start(); t <= f.start() + f.duration(); t += 0.25) {
        const auto k = f.at(t);
        const double above = k.eye.y - map.maxHeight();
        ASSERT_GT(above, 0.0) << t;
        EXPECT_LE(floorMetres * focal / above, 0.45 * (1.0 + 1e-9)) << "t " << t << ": " << above << " m above";
        EXPECT_NE(k.eye, k.target);
    }
    // Without a focal length only the scenic clearance applies: 12% of the map's size (320 m).
    const FlightPath low = FlightPath::overview(map, 0.0);
    for (const auto& k : low.keyframes()) EXPECT_NEAR(k.eye.y - map.maxHeight(), 0.12 * 320.0, 1e-6);
}

TEST(FlightPathTest, TheLowFlightFollowsTheGroundAtItsClearanceAndLooksAhead) {
    // A ridge across the map, 400 m high in the middle, on 50 m texels (3.2 km a side).
    std::vector<float> h(65 * 65);
    for (int z = 0; z < 65; ++z)
        for (int x = 0; x < 65; ++x) h[std::size_t(z) * 65 + x] = float(400.0 * std::exp(-std::pow((x - 32) / 8.0, 2)));
    const auto map = tessera::terrain::Heightmap::fromSamples(65, 65, h, tessera::terrain::squareTexels(1.0, 0.0, 50.0, 4096), "ridge").value();
    const FlightPath f = FlightPath::low(map, 300.0);
    EXPECT_EQ(f.name(), "low");
    double lowest = 1e9, highest = 0.0;
    for (double t = f.start(); t <= f.start() + f.duration(); t += 0.1) {
        const auto k = f.at(t);
        // Never under the ground beneath it plus most of the clearance: the spline between
        // keyframes stays within a keyframe's spacing, where the keyframes took the highest
        // ground (Catmull-Rom may dip a little below the keyframes' own heights: 10%).
        const float ground = map.sample(float(k.eye.x / 50.0), float(k.eye.z / 50.0));
        EXPECT_GE(k.eye.y - ground, 270.0) << "t " << t;
        // Looking ahead and 5 degrees down, to the horizon.
        const glm::dvec3 view = glm::normalize(k.target - k.eye);
        EXPECT_NEAR(view.y, -std::sin(5.0 * 3.14159265358979 / 180.0), 2e-3) << "t " << t;
        lowest = std::min(lowest, k.eye.y - ground);
        highest = std::max(highest, k.eye.y - ground);
    }
    // It follows the ground: it climbs over the ridge rather than flying at the ridge's height.
    EXPECT_LT(lowest, 400.0);
    EXPECT_GT(highest, 300.0);
}
