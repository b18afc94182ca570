// The frame-time controller.
#include "engine/render/FrameTimeBudget.h"

#include <algorithm>
#include <cmath>

namespace tessera::render {

void FrameTimeBudget::update(double frameMs, std::int64_t triangles) {
    if (!(frameMs > 0.0) || !std::isfinite(frameMs)) return;
    const double from = double(std::max<std::int64_t>(std::min(triangles, mBudget), kLeast));
    const double step = std::clamp(std::sqrt(mTargetMs / frameMs), 0.5, 2.0);
    mBudget = std::max<std::int64_t>(kLeast, std::int64_t(from * step));
}

}  // namespace tessera::render
