// The frame-time budget: a controller that turns measured frame times into the triangle budget
// of the next frame (TerrainSettings::triangleBudget), so a flight holds a target time.
//
// A frame's time is modelled as t = a + b N for N triangles (fixed costs a, a cost b per
// triangle). The controller steps the budget in log space by half the log of T / t:
//     N' = N (T / t)^(1/2), at most doubled or halved per frame.
// With s = bN / (a + bN) in (0, 1], the sensitivity of log t to log N, the error log(t / T)
// shrinks by 1 - s/2 per frame, a factor in [1/2, 1): it converges without overshoot, so a steady
// flight does not oscillate, and after a jump (t twice the target) it is within 15% of the target in
// three frames where time follows triangles (s near 1). Fixed costs slow it (s small), never
// reverse it. A frame whose knob bound (Binding::Knob) drew fewer triangles than the budget gives
// no evidence past them: the budget then starts from what was drawn, so it does not wind up above
// anything a frame can use.
#pragma once

#include <algorithm>
#include <cstdint>

namespace tessera::render {

class FrameTimeBudget {
public:
    /// targetMs > 0; the first frame's triangle budget is `within` (the triangle budget given
    /// beside it), else kFirst.
    FrameTimeBudget(double targetMs, std::int64_t within) : mTargetMs(targetMs), mBudget(within > 0 ? within : kFirst) {}

    double targetMs() const { return mTargetMs; }
    /// The next frame's triangle budget, at most `within` where that is given (> 0).
    std::int64_t budget(std::int64_t within = 0) const { return within > 0 ? std::min(mBudget, within) : mBudget; }
    /// After a frame of `triangles` (what it drew, at most the budget) that took `frameMs`.
    void update(double frameMs, std::int64_t triangles);

    /// The least budget it sets: a frame always has a few patches to draw.
    static constexpr std::int64_t kLeast = 1000;
    /// The largest target a command or scene takes, in ms.
    static constexpr double kMostTargetMs = 1e5;
    /// The first frame's budget where no triangle budget is given.
    static constexpr std::int64_t kFirst = 1000000;

private:
    double mTargetMs;
    std::int64_t mBudget;
};

}  // namespace tessera::render
