// The triangle budget's search: never a frame over the budget but the floor, within its stated 2%
// of the budget where triangles are smooth in the knob, few frames predicted from a warm start,
// whole knobs where asked, and the knob itself where it fits.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/terrain/TriangleBudget.h"

using namespace tessera::terrain;

namespace {

// Error-bounded: triangles fall as the knob grows, about as 1 / knob^2 (a level per edge goes as
// 1 / sqrt(error)); counted as whole triangles.
std::int64_t errorBoundedFrame(float knob) { return std::int64_t(4e6 / (double(knob) * knob)) + 100; }

}  // namespace

TEST(TriangleBudgetTest, TheKnobBindsWhereItsFrameFits) {
    int calls = 0;
    const BudgetFit f = fitTriangleBudget(LodPolicy::ErrorBounded, 2.0f, std::nullopt, 2000000, false, [&](float k) {
        ++calls;
        return errorBoundedFrame(k);
    });
    EXPECT_EQ(f.binding, Binding::Knob);
    EXPECT_EQ(f.knob, 2.0f);
    EXPECT_EQ(f.triangles, errorBoundedFrame(2.0f));
    EXPECT_EQ(f.probes, 1);
    EXPECT_EQ(calls, 1);
}

TEST(TriangleBudgetTest, ACoarsenedFrameFitsAndFillsTheBudgetToItsTolerance) {
    for (const std::int64_t budget : {100000, 20000, 1001}) {
        const BudgetFit f = fitTriangleBudget(LodPolicy::ErrorBounded, 1.0f, std::nullopt, budget, false, errorBoundedFrame);
        EXPECT_EQ(f.binding, Binding::Budget) << budget;
        EXPECT_LE(f.triangles, budget) << budget;
        EXPECT_EQ(f.triangles, errorBoundedFrame(f.knob)) << budget;
        // The frame a step finer is over the budget, and the search stopped within 2% of it.
        EXPECT_GE(double(f.triangles), double(budget) / 1.02 - 1.0) << budget;
        EXPECT_GT(f.knob, 1.0f) << budget;
        EXPECT_LE(f.probes, 20) << budget;
    }
}

TEST(TriangleBudgetTest, AWarmStartFromTheLastFramesKnobPredictsFewFrames) {
    const BudgetFit cold = fitTriangleBudget(LodPolicy::ErrorBounded, 1.0f, std::nullopt, 50000, false, errorBoundedFrame);
    // The next frame of a steady flight: the same budget, a frame slightly dearer.
    const auto next = [](float k) { return errorBoundedFrame(k) + 300; };
    const BudgetFit warm = fitTriangleBudget(LodPolicy::ErrorBounded, 1.0f, cold.knob, 50000, false, next);
    EXPECT_EQ(warm.binding, Binding::Budget);
    EXPECT_LE(warm.triangles, 50000);
    EXPECT_GE(double(warm.triangles), 50000 / 1.02 - 1.0);
    EXPECT_LT(warm.probes, cold.probes);
    EXPECT_LE(warm.probes, 6);
}

TEST(TriangleBudgetTest, LargerIsFinerPoliciesAndWholeKnobsSearchTheOtherWay) {
    // Uniform under equal spacing: whole levels, 2 l^2 triangles in each of 100 patches.
    const auto uniform = [](float level) { return std::int64_t(200.0 * level * level); };
    const BudgetFit f = fitTriangleBudget(LodPolicy::Uniform, 64.0f, std::nullopt, 100000, true, uniform);
    EXPECT_EQ(f.binding, Binding::Budget);
    EXPECT_EQ(f.knob, 22.0f);  // 200 * 22^2 = 96,800; 23 would be 105,800
    EXPECT_EQ(f.triangles, 96800);
    // Distance: triangles grow as the square of the scale.
    const auto distance = [](float scale) { return std::int64_t(double(scale) * scale * 10.0); };
    const BudgetFit d = fitTriangleBudget(LodPolicy::Distance, 1000.0f, 900.0f, 1000000, false, distance);
    EXPECT_EQ(d.binding, Binding::Budget);
    EXPECT_LE(d.triangles, 1000000);
    EXPECT_GE(double(d.triangles), 1e6 / 1.02);
    EXPECT_LT(d.knob, 1000.0f);
}

TEST(TriangleBudgetTest, ATriangleCountThatIsNotMonotoneStillNeverExceedsTheBudget) {
    // A band of knobs where the frame jumps up (a selection that merges patches differently).
    const auto bumpy = [](float k) { return k > 2.0f && k < 3.0f ? std::int64_t(5e6) : errorBoundedFrame(k); };
    const BudgetFit f = fitTriangleBudget(LodPolicy::ErrorBounded, 1.0f, 2.5f, 200000, false, bumpy);
    EXPECT_LE(f.triangles, 200000);
    EXPECT_EQ(f.triangles, bumpy(f.knob));
}

TEST(TriangleBudgetTest, ABudgetBelowTheCoarsestFrameIsTheFloor) {
    const BudgetFit f = fitTriangleBudget(LodPolicy::ErrorBounded, 1.0f, std::nullopt, 50, false, errorBoundedFrame);
    EXPECT_EQ(f.binding, Binding::Floor);
    EXPECT_EQ(f.knob, knobRange(LodPolicy::ErrorBounded).most);
    EXPECT_EQ(f.triangles, errorBoundedFrame(f.knob));
    EXPECT_GT(f.triangles, 50);
}
