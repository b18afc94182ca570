// Benchmark runner.
#include "engine/bench/Benchmark.h"

#include <chrono>
#include <limits>

#include "engine/gl/OffscreenTarget.h"
#include "engine/math/Perspective.h"
#include "engine/render/Accuracy.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"

namespace tessera::bench {
namespace {

core::Result<math::Camera> cameraAt(const FlightPath& flight, int frame, const BenchConfig& c,
                                    const terrain::Heightmap& map) {
    return flightCamera(flight, flight.start() + (c.frames > 1 ? flight.duration() * frame / (c.frames - 1) : 0.0), c, map);
}

}  // namespace

core::Result<math::Camera> flightCamera(const FlightPath& flight, double t, const BenchConfig& c,
                                        const terrain::Heightmap& map) {
    const Keyframe k = flight.at(t);
    math::CameraDesc d = terrain::overviewCamera(map, double(c.width) / c.height, c.fovYDegrees);
    d.eye = k.eye;
    d.target = k.target;
    return math::Camera::create(d);
}

render::TerrainSettings settingsFor(const BenchConfig& c, const terrain::Heightmap& map, terrain::LodPolicy policy,
                                    float knob, std::uint32_t effects) {
    render::TerrainSettings s;
    s.key = {c.shading, c.spacing, policy, effects};
    s.knob = knob;
    s.viewportHeight = c.height;
    s.shading.lightPosition = terrain::northWestLight(map);
    return s;
}

core::Result<MeasuringRig> makeMeasuringRig(const terrain::Heightmap& map, const BenchConfig& c,
                                            const gl::ContextInfo& info, int patchTexels) {
    auto renderer = render::TerrainRenderer::create(map, info, patchTexels);
    if (!renderer) return renderer.error();
    auto target = gl::OffscreenTarget::create(c.width, c.height, 0, true);
    if (!target) return target.error();
    target.value().bind();
    return MeasuringRig{std::move(renderer).value(), std::move(target).value()};
}

int patchTexelsFor(const BenchConfig& c, const gl::ContextInfo& info) {
    return c.patchTexels > 0 ? c.patchTexels : terrain::levelRange(c.spacing, info.maxTessLevel).last;
}

std::vector<PolicySweep> BenchConfig::defaultSweeps() {
    return {{terrain::LodPolicy::Uniform, {4, 8, 16, 32, 64}},
            {terrain::LodPolicy::Distance, {64, 128, 256, 512, 1024, 2048}},
            {terrain::LodPolicy::EdgePixels, {32, 16, 8, 4, 2}},
            {terrain::LodPolicy::ErrorBounded, {8, 4, 3, 2, 1.5f, 1, 0.5f}}};
}

core::Result<HeightmapRun> runBenchmark(const terrain::Heightmap& map, const std::string& name, const FlightPath& flight,
                                        const BenchConfig& c, const gl::ContextInfo& info, const Progress& progress) {
    const int patchTexels = patchTexelsFor(c, info);
    if (patchTexels > info.maxTessLevel)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "patch size " + std::to_string(patchTexels) + " texels exceeds GL_MAX_TESS_GEN_LEVEL " +
                                   std::to_string(info.maxTessLevel) + ": full resolution would be out of reach");
    auto rig = makeMeasuringRig(map, c, info, patchTexels);
    if (!rig) return rig.error();
    auto& r = rig.value().renderer;
    auto& t = rig.value().target;
    const double focal = math::focalPixels(c.height, c.fovYDegrees);
    const auto effects = render::kEffectLevelCapture | render::kEffectCulling | render::kEffectWorldPosition;

    int configs = 0;
    for (const auto& s : c.sweeps) configs += static_cast<int>(s.knobs.size());
    const int total = c.frames * (configs + 1);
    int done = 0;

    HeightmapRun run;
    run.name = name;
    run.patches = r.grid().patchCount();
    run.boundsBuildMs = r.errorBounds().buildMs;

    // Warm-up: compile every program and let the driver settle before anything is measured.
    auto first = cameraAt(flight, 0, c, map);
    if (!first) return first.error();
    for (const auto& sweep : c.sweeps)
        for (float knob : sweep.knobs)
            for (int w = 0; w < c.warmup; ++w) {
                t.clear(0.62f, 0.74f, 0.86f);
                if (auto s = r.draw(first.value(), settingsFor(c, map, sweep.policy, knob, effects)); !s) return s.error();
            }

    for (int frame = 0; frame < c.frames; ++frame) {
        auto camera = cameraAt(flight, frame, c, map);
        if (!camera) return camera.error();
        t.clear(0.62f, 0.74f, 0.86f);
        auto full = settingsFor(c, map, terrain::LodPolicy::Uniform, float(patchTexels), effects);
        full.key.spacing = terrain::Spacing::Equal;
        if (auto s = r.draw(camera.value(), full); !s) return s.error();
        const render::Rgba8Image reference{c.width, c.height, t.readRgba8()};
        const auto floor = render::measureScreenError(t.readWorldPosition(),
                                                      render::TerrainRenderer::lodView(camera.value(), full), map, focal);
        run.floorMaxPx = std::max(run.floorMaxPx, floor.maxPx);
        if (progress) progress(++done, total, name + " reference");

        for (const auto& sweep : c.sweeps) {
            for (float knob : sweep.knobs) {
                t.clear(0.62f, 0.74f, 0.86f);
                const auto wallStart = std::chrono::steady_clock::now();
                const auto settings = settingsFor(c, map, sweep.policy, knob, effects);
                auto stats = r.draw(camera.value(), settings);
                if (!stats) return stats.error();
                glFinish();
                const double wallMs =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart).count();
                const auto err = render::measureScreenError(
                    t.readWorldPosition(), render::TerrainRenderer::lodView(camera.value(), settings), map, focal);
                const double quality = render::psnr({c.width, c.height, t.readRgba8()}, reference);
                const auto& st = stats.value();
                run.frames.push_back({name, sweep.policy, knob, frame, st.counts.primitivesGenerated,
                                      st.patchesCulled.value_or(0), st.counts.gpuMs, st.cpuMs, wallMs, err.maxPx,
                                      err.p99Px, err.meanPx, quality});
                if (progress)
                    progress(++done, total, name + " " + std::string(terrain::lodPolicyName(sweep.policy)) + " " +
                                                std::to_string(knob));
            }
        }
    }
    return run;
}

core::Status renderWireframeFrame(const terrain::Heightmap& map, const FlightPath& flight, const BenchConfig& c,
                                  const gl::ContextInfo& info, terrain::LodPolicy policy, float knob,
                                  const std::string& path) {
    auto renderer = render::TerrainRenderer::create(map, info, patchTexelsFor(c, info));
    if (!renderer) return renderer.error();
    // Three times the benchmark's size so the lines can be told apart; the levels still come from
    // the benchmark's viewport height, so the triangles are the ones that were measured.
    constexpr int kScale = 3;
    auto target = gl::OffscreenTarget::create(c.width * kScale, c.height * kScale, 4);
    if (!target) return target.error();
    auto camera = cameraAt(flight, 0, c, map);
    if (!camera) return camera.error();
    target.value().bind();
    target.value().clear(0.62f, 0.74f, 0.86f);
    auto s = settingsFor(c, map, policy, knob, render::kEffectCulling);
    s.wireframeOverlay = true;
    if (auto st = renderer.value().draw(camera.value(), s); !st) return st.error();
    return render::writeRgba8(path, {c.width * kScale, c.height * kScale, target.value().readRgba8()});
}

}  // namespace tessera::bench
