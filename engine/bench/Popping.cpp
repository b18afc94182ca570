// Frame-to-frame popping.
#include "engine/bench/Popping.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/math/Perspective.h"
#include "engine/render/Accuracy.h"

namespace tessera::bench {

core::Result<PoppingResult> measurePopping(const terrain::Heightmap& map, const FlightPath& flight,
                                           const BenchConfig& c, const gl::ContextInfo& info, terrain::LodPolicy policy,
                                           float knob, int steps) {
    auto rig = makeMeasuringRig(map, c, info, patchTexelsFor(c, map, info));
    if (!rig) return rig.error();
    auto& r = rig.value()->renderer;
    auto& t = rig.value()->target;
    const double dt = flight.duration() / 600.0;
    const auto deviation = [&](const math::Camera& camera, const render::TerrainSettings& s) -> core::Result<std::vector<float>> {
        t.clear(0.0f, 0.0f, 0.0f);
        if (auto st = r.draw(camera, s); !st) return st.error();
        // Measured through the drawing camera, whichever camera chose the levels.
        auto drawn = s;
        drawn.lodCamera.reset();
        const auto e = render::pixelErrors(t.readWorldPosition(), t.readDepth(), c.width, c.height,
                                           render::lodView(camera, drawn), map);
        std::vector<float> guarded = e.signedPx;
        for (std::size_t i = 0; i < guarded.size(); ++i)
            if (e.artefact[i]) guarded[i] = std::numeric_limits<float>::quiet_NaN();
        return guarded;
    };

    PoppingResult result{c.spacing};
    auto previous = flightCamera(flight, flight.start(), c, map);
    if (!previous) return previous.error();
    for (int step = 1; step <= steps; ++step) {
        auto camera = flightCamera(flight, flight.start() + dt * step, c, map);
        if (!camera) return camera.error();
        auto s = settingsFor(c, map, policy, knob, render::kEffectWorldPosition);
        auto now = deviation(camera.value(), s);
        if (!now) return now.error();
        s.lodCamera = previous.value();
        auto before = deviation(camera.value(), s);
        if (!before) return before.error();
        double frameMax = 0.0;
        for (std::size_t i = 0; i < now.value().size(); ++i)
            if (!std::isnan(now.value()[i]) && !std::isnan(before.value()[i]))
                frameMax = std::max(frameMax, double(std::fabs(now.value()[i] - before.value()[i])));
        result.maxPx = std::max(result.maxPx, frameMax);
        result.meanPx += frameMax / steps;
        ++result.frames;
        previous = std::move(camera);
    }
    return result;
}

}  // namespace tessera::bench
