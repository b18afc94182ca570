// Effect costs as differences of timed frames.
#include "engine/bench/EffectCost.h"

#include "engine/bench/Benchmark.h"

namespace tessera::bench {
namespace {

render::TerrainSettings toggled(render::TerrainSettings s, render::Effect e, bool on) {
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
        const render::TerrainSettings off = toggled(base, e, false);
        render::TerrainSettings on = toggled(base, e, true);
        EffectCost cost;
        if (e == render::kEffectParticles) {
            on.particleDt = render::kParticleStep;  // as fly: a step a frame
            cost.particles = on.params.particles.count;
        }
        for (const render::EffectInfo& info : render::kEffects)
            if (info.bit == e) cost.name = std::string(info.name);
        cost.bytes = r.plan(on, timed.width(), timed.height()).totalBytes() - r.plan(off, timed.width(), timed.height()).totalBytes();
        // Compile both programs and settle before timing.
        for (int w = 0; w < std::max(1, warmup); ++w)
            for (const render::TerrainSettings* s : {&off, static_cast<const render::TerrainSettings*>(&on)})
                if (auto f = drawTimed(r, timed, cameras.front(), *s); !f) return f.error();
        for (const math::Camera& camera : cameras) {
            auto without = drawTimed(r, timed, camera, off);
            if (!without) return without.error();
            auto with = drawTimed(r, timed, camera, on);
            if (!with) return with.error();
            cost.wallMsWithout += without.value().wallMs;
            cost.gpuMsWithout += without.value().stats.counts.gpuMs;
            cost.wallMsWith += with.value().wallMs;
            cost.gpuMsWith += with.value().stats.counts.gpuMs;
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
