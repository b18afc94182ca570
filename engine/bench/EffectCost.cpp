// Effect costs as differences of timed frames.
#include "engine/bench/EffectCost.h"

#include <chrono>

#include "engine/bench/Benchmark.h"

namespace tessera::bench {
namespace {

render::TerrainSettings with(render::TerrainSettings s, render::Effect e, bool on) {
    // The wireframe is the overlay pass, not a bit of the terrain's program.
    if (e == render::kEffectWireframe) s.wireframeOverlay = on;
    else s.key.effects = on ? s.key.effects | e : s.key.effects & ~std::uint32_t(e);
    return s;
}

}  // namespace

core::Result<std::vector<EffectCost>> measureEffectCosts(render::TerrainRenderer& r, const gl::OffscreenTarget& timed,
                                                         const std::vector<math::Camera>& cameras,
                                                         const render::TerrainSettings& base,
                                                         const std::vector<render::Effect>& effects, int warmup) {
    std::vector<EffectCost> costs;
    for (render::Effect e : effects) {
        const render::TerrainSettings off = with(base, e, false), on = with(base, e, true);
        EffectCost cost;
        for (const render::EffectInfo& info : render::kEffects)
            if (info.bit == e) cost.name = std::string(info.name);
        cost.bytes = r.plan(on, timed.width(), timed.height()).totalBytes() - r.plan(off, timed.width(), timed.height()).totalBytes();
        const auto draw = [&](const math::Camera& camera, const render::TerrainSettings& s, double* wallMs,
                              double* gpuMs) -> core::Status {
            timed.bind();
            timed.clear(kSky[0], kSky[1], kSky[2]);
            const auto start = std::chrono::steady_clock::now();
            auto stats = r.draw(camera, s);
            if (!stats) return stats.error();
            glFinish();
            if (wallMs) *wallMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            if (gpuMs) *gpuMs += stats.value().counts.gpuMs;
            return core::Ok{};
        };
        // Compile both programs and settle before timing.
        for (int w = 0; w < std::max(1, warmup); ++w)
            for (const auto* s : {&off, &on})
                if (auto st = draw(cameras.front(), *s, nullptr, nullptr); !st) return st.error();
        for (const math::Camera& camera : cameras) {
            if (auto st = draw(camera, off, &cost.wallMsWithout, &cost.gpuMsWithout); !st) return st.error();
            if (auto st = draw(camera, on, &cost.wallMsWith, &cost.gpuMsWith); !st) return st.error();
        }
        const double n = double(cameras.size());
        cost.wallMsWithout /= n;
        cost.wallMsWith /= n;
        cost.gpuMsWithout /= n;
        cost.gpuMsWith /= n;
        costs.push_back(cost);
    }
    return costs;
}

}  // namespace tessera::bench
