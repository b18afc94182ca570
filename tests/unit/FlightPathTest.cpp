// Flight paths: parsing with file:line errors, smooth interpolation through the keyframes,
// round trip through the text format, and the default flight's clearance.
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

TEST(FlightPathTest, RoundTripsThroughItsTextFormat) {
    const auto f = FlightPath::parse(kFlight, "f.flight").value();
    const auto g = FlightPath::parse(f.serialize(), "again");
    ASSERT_TRUE(g) << g.error().message;
    ASSERT_EQ(g.value().keyframes().size(), f.keyframes().size());
    for (std::size_t i = 0; i < f.keyframes().size(); ++i) EXPECT_NEAR(g.value().keyframes()[i].eye.y, f.keyframes()[i].eye.y, 1e-3);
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

TEST(FlightPathTest, DefaultFlightStaysAboveTheTerrainWithItsClearance) {
    std::vector<float> h(33 * 33);
    for (std::size_t i = 0; i < h.size(); ++i) h[i] = float((i * 7919) % 97);
    const auto map = tessera::terrain::Heightmap::fromSamples(33, 33, h, {1.0, 0.0, 10.0, 4096}, "noise").value();
    const double focal = 257.0;
    const FlightPath f = FlightPath::overview(map, focal);
    // The worst texel twist of this map is at most 97 * 2 / 4 m; 0.45 px at that distance.
    for (double t = f.start(); t <= f.start() + f.duration(); t += 0.25) {
        const auto k = f.at(t);
        EXPECT_GT(k.eye.y - map.maxHeight(), 0.0);
        EXPECT_NE(k.eye, k.target);
    }
    EXPECT_GE(f.keyframes().front().eye.y - map.maxHeight(), 0.1);
}
