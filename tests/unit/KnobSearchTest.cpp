// The headline's bisection: it closes on the cheapest knob meeting the target to within the
// tolerance in triangles, on integers where asked, and stops where triangles stop being monotone.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/terrain/KnobSearch.h"

using tessera::terrain::Probe;
using tessera::terrain::searchCheapestKnob;

namespace {

// Triangles grow as the square of the knob; the target is met from 37.3 up.
Probe quadratic(float knob) { return {knob, double(knob) * knob, knob >= 37.3f}; }

}  // namespace

TEST(KnobSearchTest, ClosesOnTheCheapestMeetingKnobWithinTheTolerance) {
    int calls = 0;
    const auto r = searchCheapestKnob([&](float k) { ++calls; return quadratic(k); }, quadratic(64), quadratic(16), false);
    EXPECT_TRUE(r.best.meets);
    EXPECT_GE(r.best.knob, 37.3f);
    ASSERT_TRUE(r.missed);
    EXPECT_LE(r.best.triangles, r.missed->triangles * 1.02);  // the stated 2%
    EXPECT_LE(r.best.triangles, 37.3 * 37.3 * 1.02);
    EXPECT_EQ(r.evaluations, calls);
    EXPECT_LE(calls, 10);
}

TEST(KnobSearchTest, WorksWhereFewerTrianglesMeanALargerKnob) {
    // Pixels per segment: triangles fall with the knob; met at 2.5 and below.
    const auto f = [](float k) { return Probe{k, 1e6 / (double(k) * k), k <= 2.5f}; };
    const auto r = searchCheapestKnob(f, f(1), f(8), false);
    EXPECT_TRUE(r.best.meets);
    EXPECT_LE(r.best.knob, 2.5f);
    EXPECT_GT(r.best.knob, 2.45f);
}

TEST(KnobSearchTest, IntegerKnobsStopAtAdjacentLevels) {
    const auto f = [](float k) { return Probe{k, double(k) * k, k >= 6.0f}; };
    const auto r = searchCheapestKnob(f, f(16), f(2), true);
    EXPECT_EQ(r.best.knob, 6.0f);
    ASSERT_TRUE(r.missed);
    EXPECT_EQ(r.missed->knob, 5.0f);
}

TEST(KnobSearchTest, AMeetingKnobThatCostsMoreEndsTheSearch) {
    // Not monotone: between 3 and 5 the target is met at a cost above the best so far. The
    // search tries 2.83 (misses), then 4.76 (meets, dearer than 8's), and stops there.
    const auto f = [](float k) { return Probe{k, k > 3.0f && k < 5.0f ? 1e9 : double(k), k >= 3.0f}; };
    const auto r = searchCheapestKnob(f, f(8), f(1), false);
    EXPECT_EQ(r.best.knob, 8.0f);
    EXPECT_EQ(r.evaluations, 2);
}
