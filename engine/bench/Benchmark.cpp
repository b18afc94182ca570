// Benchmark runner.
#include "engine/bench/Benchmark.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include <glm/geometric.hpp>

#include "engine/bench/Report.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/math/Perspective.h"
#include "engine/render/Accuracy.h"
#include "engine/render/FrameTimeBudget.h"
#include "engine/render/RingCapture.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/KnobSearch.h"
#include "engine/terrain/OverviewCamera.h"
#include "engine/terrain/Rtin.h"

namespace tessera::bench {
namespace {


core::Result<math::Camera> cameraAt(const FlightPath& flight, int frame, const BenchConfig& c,
                                    const terrain::Heightmap& map) {
    return flightCamera(flight, flight.start() + (c.frames > 1 ? flight.duration() * frame / (c.frames - 1) : 0.0), c, map);
}

// The reference of one frame (ReferenceMesh): what every configuration is compared with.
struct Reference {
    std::vector<float> world;
    render::Rgba8Image colour;
    double floorMaxPx = 0.0;
};

double meanTriangles(const std::vector<FrameRecord>& frames) {
    double sum = 0.0;
    for (const FrameRecord& f : frames) sum += double(f.triangles);
    return frames.empty() ? 0.0 : sum / double(frames.size());
}

// The closest any frame's eye comes to a texel of the surface. Texels are scanned only in base
// patches whose box (patch bounds: the heights' range) lies nearer than the nearest so far, so a
// 16,801^2 map costs a few patches per camera instead of 282 million texels.
double nearestApproach(const std::vector<math::Camera>& cameras, terrain::Terrain& terrain) {
    const terrain::Heightmap& map = terrain.heightmap();
    const terrain::PatchGrid& grid = terrain.tree().levels.front();
    const terrain::ErrorBounds& bounds = terrain.patchBounds();
    const glm::dvec2 spacing(map.modelPoint(1, 1).x, map.modelPoint(1, 1).z);
    double nearest = std::numeric_limits<double>::infinity();
    for (const math::Camera& c : cameras) {
        const glm::dvec3 eye = c.desc().eye;
        std::vector<std::pair<double, int>> order;
        for (int p = 0; p < grid.patchCount(); ++p) {
            const glm::vec2 lo = grid.corners[std::size_t(p) * 4], hi = grid.corners[std::size_t(p) * 4 + 2];
            const float* b = &bounds.patchBounds[std::size_t(p) * 8];
            const glm::dvec3 boxLo(lo.x * spacing.x, b[0], lo.y * spacing.y), boxHi(hi.x * spacing.x, b[1], hi.y * spacing.y);
            order.emplace_back(glm::length(glm::clamp(eye, boxLo, boxHi) - eye), p);
        }
        std::sort(order.begin(), order.end());
        for (const auto& [boxDistance, p] : order) {
            if (boxDistance >= nearest) break;
            const glm::vec2 lo = grid.corners[std::size_t(p) * 4], hi = grid.corners[std::size_t(p) * 4 + 2];
            for (int z = int(lo.y); z <= int(hi.y); ++z)
                for (int x = int(lo.x); x <= int(hi.x); ++x) nearest = std::min(nearest, glm::length(eye - map.modelPoint(x, z)));
        }
    }
    return nearest;
}

}  // namespace

core::Result<math::Camera> flightCamera(const FlightPath& flight, double t, const BenchConfig& c,
                                        const terrain::Heightmap& map) {
    const Keyframe k = flight.at(t);
    return math::Camera::create(terrain::viewCamera(map, double(c.width) / c.height, c.fovYDegrees, k.eye, k.target));
}

render::TerrainSettings settingsFor(const BenchConfig& c, const terrain::Heightmap& map, terrain::LodPolicy policy,
                                    float knob, std::uint32_t effects) {
    render::TerrainSettings s;
    s.key = {c.shading, c.spacing, policy, effects};
    s.knob = knob;
    s.triangleBudget = c.triangleBudget;
    s.viewportHeight = c.height;
    s.shading.lightPosition = terrain::northWestLight(map);
    s.params = c.params;
    return s;
}

core::Result<TimedFrame> drawTimed(render::TerrainRenderer& r, const gl::OffscreenTarget& target, const math::Camera& camera,
                                   const render::TerrainSettings& settings) {
    target.bind();
    target.clear(kSky[0], kSky[1], kSky[2]);
    const auto start = std::chrono::steady_clock::now();
    auto stats = r.draw(camera, settings);
    if (!stats) return stats.error();
    glFinish();
    return TimedFrame{stats.value(), std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count()};
}

core::Result<std::unique_ptr<MeasuringRig>> makeMeasuringRig(const terrain::Heightmap& map, const BenchConfig& c,
                                                             const gl::ContextInfo& info, int patchTexels) {
    auto terrain = terrain::Terrain::create(map, patchTexels, c.patchLevels, info.maxTessLevel, c.errorReference);
    if (!terrain) return terrain.error();
    auto target = gl::OffscreenTarget::create(c.width, c.height, 0, true);
    if (!target) return target.error();
    auto rig = std::make_unique<MeasuringRig>(MeasuringRig{std::move(terrain).value(), {}, {}, std::move(target).value()});
    auto renderer = render::TerrainRenderer::create(rig->terrain, info, rig->programs);
    if (!renderer) return renderer.error();
    rig->renderer = std::move(renderer).value();
    rig->target.bind();
    return rig;
}

int patchTexelsFor(const BenchConfig& c, const terrain::Heightmap& map, const gl::ContextInfo& info) {
    if (c.patchTexels > 0) return c.patchTexels;
    const int fitted = render::fittedPatchTexels(map.width(), map.height(), c.patchLevels, info.maxTessLevel, info.maxTextureBufferTexels);
    return std::min(fitted, terrain::levelRange(c.spacing, info.maxTessLevel).last);
}

std::vector<PolicySweep> BenchConfig::defaultSweeps() {
    // Coarse: the search refines the headline. Uniform 32 is already 2.7 segments per texel of the
    // default 12-texel patches (14 million triangles on a 1025^2 map).
    return {{terrain::LodPolicy::Uniform, {2, 4, 8, 16, 32}},
            {terrain::LodPolicy::Distance, {32, 64, 128, 256, 512}},
            {terrain::LodPolicy::EdgePixels, {16, 8, 4, 2, 1}},
            {terrain::LodPolicy::ErrorBounded, {8, 4, 2, 1, 0.5f}}};
}

ReferenceMesh referenceMesh(const terrain::Heightmap& map, const BenchConfig& c, int patchTexels) {
    ReferenceMesh m;
    m.perTexelTriangles = 2 * std::int64_t(map.width() - 1) * (map.height() - 1);
    m.perTexel = m.perTexelTriangles <= c.maxReferenceTriangles;
    m.policy = m.perTexel ? terrain::LodPolicy::Uniform : terrain::LodPolicy::ErrorBounded;
    m.knob = m.perTexel ? float(patchTexels) : kReferencePx;
    return m;
}

bool meetsTarget(const std::vector<FrameRecord>& frames, double targetPx, bool aboveFloor) {
    return std::all_of(frames.begin(), frames.end(), [&](const FrameRecord& f) {
        return f.errMaxPx <= targetPx + (aboveFloor ? f.floorMaxPx : 0.0);
    });
}

namespace {

// The frame at three times the benchmark's size, so the lines can be told apart; the levels still
// come from the benchmark's viewport height, so the triangles are the ones that were measured.
core::Result<render::Rgba8Image> wireframeFrame(render::TerrainRenderer& r, const math::Camera& camera, const BenchConfig& c,
                                                const terrain::Heightmap& map, terrain::LodPolicy policy, float knob) {
    constexpr int kScale = 3;
    auto target = gl::OffscreenTarget::create(c.width * kScale, c.height * kScale, 4);
    if (!target) return target.error();
    target.value().bind();
    target.value().clear(kSky[0], kSky[1], kSky[2]);
    // Multisampled, so without the edges pass (which reads single-sampled edge data).
    auto s = settingsFor(c, map, policy, knob, c.frameEffects & ~std::uint32_t(render::kEffectEdges));
    s.wireframeOverlay = true;
    if (auto st = r.draw(camera, s); !st) return st.error();
    return render::Rgba8Image{c.width * kScale, c.height * kScale, target.value().readRgba8()};
}

}  // namespace

core::Result<HeightmapRun> runBenchmark(const terrain::Heightmap& map, const std::string& name, const FlightPath& flight,
                                        const BenchConfig& c, const gl::ContextInfo& info, const Progress& progress) {
    const int patchTexels = patchTexelsFor(c, map, info);
    if (patchTexels > info.maxTessLevel)
        return core::makeError(core::ErrorCode::InvalidValue,
                               "patch size " + std::to_string(patchTexels) + " texels exceeds GL_MAX_TESS_GEN_LEVEL " +
                                   std::to_string(info.maxTessLevel) + ": full resolution would be out of reach");
    auto rig = makeMeasuringRig(map, c, info, patchTexels);
    if (!rig) return rig.error();
    auto dataMesh = render::captureDataMesh(info, map, patchTexels);
    if (!dataMesh) return dataMesh.error();
    const terrain::ReferenceHeights data(dataMesh.value()), surface(map);
    const terrain::ReferenceHeights& truth = c.errorReference == terrain::ErrorReference::Data ? data : surface;
    auto& r = rig.value()->renderer;
    auto& measured = rig.value()->target;
    // The timed frame draws into a target like a user's: colour and depth, no world positions.
    bool edges = c.frameEffects & render::kEffectEdges;
    for (render::Effect e : c.effects) edges = edges || e == render::kEffectEdges;
    auto timedTarget = gl::OffscreenTarget::create(c.width, c.height, 0, false, false, edges);
    if (!timedTarget) return timedTarget.error();
    auto& timed = timedTarget.value();
    const std::uint32_t userEffects = c.frameEffects;
    const std::uint32_t measuringEffects =
        render::kEffectLevelCapture | render::kEffectWorldPosition | (c.frameEffects & render::kEffectCulling);

    int configs = 0;
    for (const auto& s : c.sweeps) configs += static_cast<int>(s.knobs.size());
    int total = c.frames * (configs + 1), done = 0;

    HeightmapRun run;
    run.name = name;
    run.flight = flight.name();
    run.patches = r.terrain().tree().levels.front().patchCount();
    run.patchTexels = patchTexels;
    run.patchLevels = r.terrain().tree().levelCount();

    std::vector<math::Camera> cameras;
    for (int frame = 0; frame < c.frames; ++frame) {
        auto camera = cameraAt(flight, frame, c, map);
        if (!camera) return camera.error();
        cameras.push_back(std::move(camera).value());
    }

    // Warm-up: compile every program and let the driver settle before anything is measured.
    for (const auto& sweep : c.sweeps)
        for (float knob : sweep.knobs)
            for (int w = 0; w < c.warmup; ++w)
                if (auto s = drawTimed(r, timed, cameras.front(), settingsFor(c, map, sweep.policy, knob, userEffects)); !s)
                    return s.error();

    run.reference = referenceMesh(map, c, patchTexels);
    std::vector<Reference> references;
    double referenceTriangles = 0.0;
    for (int frame = 0; frame < c.frames; ++frame) {
        measured.bind();
        measured.clear(kSky[0], kSky[1], kSky[2]);
        auto full = settingsFor(c, map, run.reference.policy, run.reference.knob,
                                render::kEffectWorldPosition | (c.frameEffects & render::kEffectCulling));
        full.key.spacing = terrain::Spacing::Equal;
        auto drawn = r.draw(cameras[frame], full);
        if (!drawn) return drawn.error();
        referenceTriangles += double(drawn.value().counts.primitivesGenerated) / c.frames;
        Reference ref{measured.readWorldPosition(), {c.width, c.height, measured.readRgba8()}, 0.0};
        ref.floorMaxPx = render::measureScreenError(ref.world, measured.readDepth(), c.width, c.height,
                                                    render::lodView(cameras[frame], full), truth).maxPx;
        run.floorMaxPx = std::max(run.floorMaxPx, ref.floorMaxPx);
        references.push_back(std::move(ref));
        if (progress) progress(++done, total, name + " reference");
    }
    run.reference.meanTriangles = referenceTriangles;
    // A target the reference itself misses is asked of each policy above its floor.
    const bool aboveFloor = run.floorMaxPx > c.targetPx;
    run.targetPx = c.targetPx;
    run.aboveFloor = aboveFloor;

    // Every frame of one configuration: the timed draw, then the measuring draw of the same frame.
    const auto evaluate = [&](terrain::LodPolicy policy, float knob, bool searched) -> core::Result<std::vector<FrameRecord>> {
        std::vector<FrameRecord> records;
        // Under a frame-time budget, one controller over the configuration's flight.
        std::optional<render::FrameTimeBudget> timer;
        if (c.frameBudgetMs > 0.0) timer.emplace(c.frameBudgetMs, c.triangleBudget);
        for (int frame = 0; frame < c.frames; ++frame) {
            const math::Camera& camera = cameras[frame];
            auto timedSettings = settingsFor(c, map, policy, knob, userEffects);
            timedSettings.timePhases = true;
            if (timer) timedSettings.triangleBudget = timer->budget(c.triangleBudget);
            auto timedFrame = drawTimed(r, timed, camera, timedSettings);
            if (!timedFrame) return timedFrame.error();
            const double wallMs = timedFrame.value().wallMs;
            if (timer) timer->update(wallMs, timedFrame.value().stats.counts.primitivesGenerated);

            measured.bind();
            measured.clear(kSky[0], kSky[1], kSky[2]);
            auto settings = settingsFor(c, map, policy, knob, measuringEffects);
            const auto& st = timedFrame.value().stats;
            if (timedSettings.triangleBudget > 0) {
                // The timed frame's knob, which its own triangles fit: the same frame, not a new search.
                settings.knob = st.knob;
                settings.triangleBudget = st.counts.primitivesGenerated;
            }
            auto instrumented = r.draw(camera, settings);
            if (!instrumented) return instrumented.error();
            const std::vector<float> world = measured.readWorldPosition();
            const std::vector<float> depth = measured.readDepth();
            const auto errData = render::measureScreenError(world, depth, c.width, c.height, render::lodView(camera, settings), data);
            const auto errSurface =
                render::measureScreenError(world, depth, c.width, c.height, render::lodView(camera, settings), surface);
            const auto& err = c.errorReference == terrain::ErrorReference::Data ? errData : errSurface;
            const auto coverage = render::compareCoverage(world, references[frame].world, c.width, c.height);
            const double quality = render::psnr({c.width, c.height, measured.readRgba8()}, references[frame].colour);
            FrameRecord f{name, policy, knob, frame, st.counts.primitivesGenerated,
                          instrumented.value().patchesCulled.value_or(0), st.counts.gpuMs, st.cpuMs, wallMs, err.maxPx,
                          err.p99Px, err.meanPx, quality};
            f.errP999Px = err.p999Px;
            f.coveredPixels = err.coveredPixels;
            f.artefactPixels = err.artefactPixels;
            f.firstArtefact = err.firstArtefact;
            f.artefactMaxPx = err.artefactMaxPx;
            f.floorMaxPx = references[frame].floorMaxPx;
            f.coverageMissing = coverage.missing;
            f.coverageExtra = coverage.extra;
            f.holes = coverage.holes;
            f.silhouettePx = coverage.silhouettePx;
            f.searched = searched;
            f.errDataMaxPx = errData.maxPx;
            f.errSurfaceMaxPx = errSurface.maxPx;
            f.drawnKnob = st.knob;
            f.phases = st.phases;
            f.binding = st.binding;
            records.push_back(f);
            if (progress)
                progress(++done, total, name + " " + std::string(terrain::lodPolicyName(policy)) + " " + std::to_string(knob));
        }
        run.frames.insert(run.frames.end(), records.begin(), records.end());
        return records;
    };

    for (const auto& sweep : c.sweeps) {
        std::vector<terrain::Probe> probes;
        for (float knob : sweep.knobs) {
            auto frames = evaluate(sweep.policy, knob, false);
            if (!frames) return frames.error();
            probes.push_back({knob, meanTriangles(frames.value()), meetsTarget(frames.value(), c.targetPx, aboveFloor)});
        }
        if (!c.search) continue;
        // The bracket: the sweep's cheapest knob that meets the target and the dearest cheaper one that misses.
        std::optional<terrain::Probe> meets, misses;
        for (const terrain::Probe& p : probes)
            if (p.meets && (!meets || p.triangles < meets->triangles)) meets = p;
        for (const terrain::Probe& p : probes)
            if (meets && !p.meets && p.triangles < meets->triangles && (!misses || p.triangles > misses->triangles)) misses = p;
        if (!meets || !misses) continue;
        std::optional<core::Error> failure;
        total += c.frames * 10;  // at most this many more (searchCheapestKnob's default)
        const auto probe = [&](float knob) -> terrain::Probe {
            if (failure) return {knob, 0.0, false};
            auto frames = evaluate(sweep.policy, knob, true);
            if (!frames) {
                failure = frames.error();
                return {knob, 0.0, false};
            }
            return {knob, meanTriangles(frames.value()), meetsTarget(frames.value(), c.targetPx, aboveFloor)};
        };
        const terrain::SearchResult found =
            terrain::searchCheapestKnob(probe, *meets, *misses, terrain::wholeKnobs(sweep.policy, c.spacing));
        if (failure) return *failure;
        total -= c.frames * (10 - found.evaluations);
    }

    const double focal = math::focalPixels(c.height, c.fovYDegrees);
    run.nearestApproachM = nearestApproach(cameras, rig.value()->terrain);
    run.rtinErrorM = c.targetPx * run.nearestApproachM / (focal * terrain::offAxisFactor(c.fovYDegrees, double(c.width) / c.height));
    run.rtinGrid = terrain::Rtin::gridFor(map);
    if (run.rtinGrid <= terrain::kMaxRtinGrid) {
        const auto rtinStart = std::chrono::steady_clock::now();
        run.rtinTriangles = terrain::Rtin::build(map).triangles(run.rtinErrorM);
        run.rtinBuildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - rtinStart).count();
    }
    // Whatever the frames needed: the patch bounds alone, or the error tables with them (the exact
    // rings only under equal spacing).
    run.heightTiles = r.heightTiles();
    run.mapBytes = map.bytes();
    run.fetched = map.fetched();
    if (const terrain::ErrorBounds* b = r.terrain().bounds()) {
        run.boundsBuildMs = b->buildMs;
        run.boundsBytes = b->bytes();
        run.boundsPeakBytes = b->peakBytes;
        run.errorTables = b->hasTables();
    }

    const auto summaries = summarize(run);
    for (const auto& sweep : c.sweeps)
        if (const auto h = headline(summaries, sweep.policy)) {
            auto image = wireframeFrame(r, cameras.front(), c, map, sweep.policy, h->knob);
            if (!image) return image.error();
            run.wireframes.push_back({sweep.policy, std::move(image).value()});
        }
    if (!c.effects.empty() && !c.sweeps.empty()) {
        const PolicySweep& first = c.sweeps.front();
        const auto h = headline(summaries, first.policy);
        run.effectPolicy = first.policy;
        run.effectKnob = h ? h->knob : first.knobs.front();
        auto costs = measureEffectCosts(r, timed, cameras, settingsFor(c, map, run.effectPolicy, run.effectKnob, userEffects),
                                        c.effects, c.warmup);
        if (!costs) return costs.error();
        run.effectCosts = std::move(costs).value();
    }
    return run;
}

}  // namespace tessera::bench
