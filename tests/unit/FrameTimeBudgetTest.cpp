// The frame-time controller on a model frame, t = a + b N: it settles on the target without
// oscillating, recovers within a few frames after a jump, and holds with fixed costs and noise.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "engine/render/FrameTimeBudget.h"

using tessera::render::FrameTimeBudget;

namespace {

struct Plant {
    double fixedMs, perTriangleMs;
    double frameMs(std::int64_t n) const { return fixedMs + perTriangleMs * double(n); }
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

TEST(FrameTimeBudgetTest, ASteadyFlightSettlesOnTheTargetWithoutOscillating) {
    // 20 ms fixed, 100 ns a triangle; a 50 ms target is 300,000 triangles. From 2 million.
    const Plant plant{20.0, 1e-4};
    FrameTimeBudget c(50.0, 2000000);
    std::vector<double> times;
    double previous = 1e9;
    for (int frame = 0; frame < 60; ++frame) {
        const double t = plant.frameMs(c.budget());
        times.push_back(t);
        // From one side, ever nearer: no overshoot, no oscillation (until within rounding).
        const double error = std::log(t / 50.0);
        if (std::fabs(error) > 1e-4) {
            EXPECT_GT(error, 0.0) << frame << ": overshot the target";
            EXPECT_LE(error, previous + 1e-12) << frame << ": the error grew";
        }
        previous = error;
        c.update(t, c.budget());
    }
    EXPECT_NEAR(median({times.begin() + 30, times.end()}), 50.0, 50.0 * 0.15);
    EXPECT_NEAR(times.back(), 50.0, 0.5);
}

TEST(FrameTimeBudgetTest, AfterAJumpItRecoversInAFewFrames) {
    Plant plant{2.0, 1e-4};
    FrameTimeBudget c(40.0, 380000);
    for (int frame = 0; frame < 30; ++frame) c.update(plant.frameMs(c.budget()), c.budget());
    plant.perTriangleMs *= 2.0;  // the view turns to rough ground: each triangle costs twice as much
    int frames = 0;
    for (double t = plant.frameMs(c.budget()); std::fabs(t / 40.0 - 1.0) > 0.15; t = plant.frameMs(c.budget())) {
        c.update(t, c.budget());
        ++frames;
        ASSERT_LE(frames, 10);
    }
    EXPECT_LE(frames, 3);
}

TEST(FrameTimeBudgetTest, NoisyFramesHoldTheMedianAndNoFrameReachesTwiceTheTarget) {
    const Plant plant{15.0, 1e-4};
    FrameTimeBudget c(60.0, 100000);
    std::vector<double> times;
    unsigned seed = 12345;
    for (int frame = 0; frame < 90; ++frame) {
        seed = seed * 1664525u + 1013904223u;
        const double noise = 1.0 + 0.2 * (double(seed >> 8) / double(1u << 24) - 0.5);  // +-10%
        const double t = plant.frameMs(c.budget()) * noise;
        if (frame >= 30) times.push_back(t);
        c.update(t, c.budget());
    }
    EXPECT_NEAR(median(times), 60.0, 60.0 * 0.15);
    EXPECT_LT(*std::max_element(times.begin(), times.end()), 120.0);
}

TEST(FrameTimeBudgetTest, AFrameTheKnobHeldBelowTheBudgetDoesNotWindItUp) {
    FrameTimeBudget c(100.0, 500000);
    for (int frame = 0; frame < 20; ++frame) c.update(10.0, 20000);  // fast: the knob drew 20,000
    EXPECT_LE(c.budget(), 2 * 20000 * 2);
    c.update(1000.0, 20000);
    EXPECT_GE(c.budget(), FrameTimeBudget::kLeast);
}
