// `tessera bench`.
#include "tessera/BenchCommand.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <unistd.h>

#include "engine/bench/Benchmark.h"
#include "engine/bench/Popping.h"
#include "engine/bench/Report.h"
#include "engine/gl/HeadlessContext.h"
#include "engine/math/Perspective.h"
#include "engine/scene/Scene.h"
#include "tessera/CommandOptions.h"

namespace tessera::cli {
namespace {

struct BenchOptions {
    std::string scene;
    int textureLimit = 0;  // 0: the context's
    std::vector<std::string> heightmaps;
    TerrainOptions terrain;
    std::string flight;
    std::vector<std::string> flights{"overview", "low"};
    std::vector<std::string> effects;
    double targetPx = 1.0;
    bool search = true;
    int frames = 24;
    int warmup = 3;
    std::string size = "320x240";
    std::string spacing = "equal";
    std::string errorReference = "data";
    int patchTexels = 0;
    int patchLevels = 0;
    std::vector<std::string> policies{"uniform", "distance", "edge-pixels", "error-bounded"};
    std::vector<float> uniformLevels, distanceScales, edgePixels, errorTargets;
    int poppingSteps = 12;
    std::int64_t triangleBudget = 0;
    double frameBudgetMs = 0.0;
    std::string out = "out/bench";
};

void progressBar(int done, int total, const std::string& what) {
    if (!isatty(fileno(stderr))) return;
    const int width = 30, filled = total ? width * done / total : width;
    std::fprintf(stderr, "\r[%.*s%*s] %d/%d %-40.40s", filled, "##############################", width - filled, "", done,
                 total, what.c_str());
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
}

int run(BenchOptions& o) {
    const auto size = parseSize("--size", o.size);
    if (!size) return report(size.error());
    const auto spacing = terrain::parseSpacing(o.spacing);
    if (!spacing) return report({core::ErrorCode::Usage, "--spacing '" + o.spacing + "' is not " + terrain::spacingNames()});
    if (o.frames < 1 || o.warmup < 0)
        return report({core::ErrorCode::InvalidValue, "--frames must be at least 1 and --warmup at least 0"});

    bench::BenchConfig config;
    config.frames = o.frames;
    config.warmup = o.warmup;
    config.width = size.value().first;
    config.height = size.value().second;
    config.spacing = *spacing;
    config.patchTexels = o.patchTexels;
    config.patchLevels = o.patchLevels;
    config.errorReference = errorReferenceOf(o.errorReference);
    config.targetPx = o.targetPx;
    config.search = o.search;
    config.triangleBudget = o.triangleBudget;
    config.frameBudgetMs = o.frameBudgetMs;
    if (!(o.targetPx > 0.0) || !std::isfinite(o.targetPx))
        return report({core::ErrorCode::InvalidValue, "--target-px " + std::to_string(o.targetPx) + " must be positive"});
    for (const std::string& f : o.flights)
        if (f != "overview" && f != "low")
            return report({core::ErrorCode::Usage, "--flights: '" + f + "' is not overview or low"});
    for (const std::string& name : o.effects) {
        const auto effect = render::parsePublicEffect(name);
        if (!effect) return report({core::ErrorCode::Usage, "--effects: '" + name + "' is not " + render::publicEffectNames()});
        config.effects.push_back(*effect);
    }
    const auto defaults = bench::BenchConfig::defaultSweeps();
    const std::vector<float>* custom[] = {&o.uniformLevels, &o.distanceScales, &o.edgePixels, &o.errorTargets};
    for (const std::string& name : o.policies) {
        const auto policy = terrain::parseLodPolicy(name);
        if (!policy)
            return report({core::ErrorCode::Usage, "--policies: '" + name + "' is not " + terrain::lodPolicyNames()});
        const auto index = static_cast<std::size_t>(*policy);
        bench::PolicySweep sweep{*policy, custom[index]->empty() ? defaults[index].knobs : *custom[index]};
        for (float k : sweep.knobs)
            if (!(k > 0.0f) || !std::isfinite(k))
                return report({core::ErrorCode::InvalidValue, "knob " + std::to_string(k) + " for " + name + " must be positive"});
        config.sweeps.push_back(sweep);
    }

    // A scene gives the map and how its frames look: size, shading, spacing, effects, patches.
    std::optional<scene::Scene> sc;
    std::vector<std::string> files = o.heightmaps;
    if (!o.scene.empty()) {
        auto loaded = scene::loadScene(o.scene);
        if (!loaded) return report(loaded.error());
        sc = std::move(loaded).value();
        files = {sc->heightmap.string()};
        config.width = sc->width;
        config.height = sc->height;
        config.fovYDegrees = sc->camera.fovYDegrees;
        config.shading = sc->key.shading;
        config.spacing = sc->key.spacing;
        config.frameEffects = sc->key.effects;
        config.params = sc->params;
        config.patchTexels = sc->patchTexels;
        config.patchLevels = sc->patchLevels;
        config.errorReference = sc->errorReference;
        if (sc->triangleBudget > 0) config.triangleBudget = sc->triangleBudget;
        if (sc->frameBudgetMs > 0.0) config.frameBudgetMs = sc->frameBudgetMs;
    } else if (files.empty()) {
        return report({core::ErrorCode::Usage, "bench: --heightmap or --scene is required"});
    }

    auto context = gl::HeadlessContext::create({false});
    if (!context) return report(context.error());
    const gl::ContextInfo info = context.value().info().withTextureLimit(o.textureLimit);

    std::vector<bench::HeightmapRun> runs;
    for (const std::string& file : files) {
        auto map = sc ? loadSceneHeightmap(*sc, render::loadableSide(info))
                      : loadHeightmap(file, heightmapOptions(o.terrain, render::loadableSide(info)));
        if (!map) return report(map.error());
        const terrain::Heightmap& m = map.value();
        const double focal = math::focalPixels(config.height, config.fovYDegrees);
        std::vector<bench::FlightPath> flights;
        if (!o.flight.empty()) {
            auto flight = bench::FlightPath::load(o.flight);
            if (!flight) return report(flight.error());
            flights.push_back(std::move(flight).value());
        } else {
            for (const std::string& f : o.flights) flights.push_back(f == "low" ? bench::FlightPath::low(m) : bench::FlightPath::overview(m, focal));
        }
        const std::string stem = std::filesystem::path(file).stem().string();
        for (std::size_t i = 0; i < flights.size(); ++i) {
            const std::string name = o.flight.empty() ? stem + "_" + flights[i].name() : stem;
            auto result = bench::runBenchmark(m, name, flights[i], config, info, progressBar);
            if (!result) return report(result.error());
            // Popping once per map, on its first flight.
            for (terrain::Spacing spacing : terrain::kSpacings) {
                if (o.poppingSteps < 1 || i > 0) break;
                bench::BenchConfig popping = config;
                popping.spacing = spacing;
                // One patch size for all three, so only the spacing differs (fractional odd's largest level).
                popping.patchTexels = config.patchTexels > 0 ? config.patchTexels : terrain::levelRange(terrain::Spacing::FractionalOdd, info.maxTessLevel).last;
                auto p = bench::measurePopping(m, flights[i], popping, info, terrain::LodPolicy::Distance, 256.0f, o.poppingSteps);
                if (!p) return report(p.error());
                result.value().popping.push_back(p.value());
            }
            runs.push_back(std::move(result).value());
        }
    }
    if (auto s = bench::writeReport(o.out, runs, {info.renderer, commandLine(), config}); !s) return report(s.error());
    std::printf("wrote %s/report.md, results.csv, results.json, plots and wireframe frames\n", o.out.c_str());
    return 0;
}

}  // namespace

std::function<int()> addBenchCommand(CLI::App& app) {
    auto options = std::make_shared<BenchOptions>();
    BenchOptions& o = *options;
    CLI::App* cmd = app.add_subcommand("bench", "run the offline LOD benchmark over a flight and write a report");
    cmd->add_option("--scene", o.scene,
                    "a scene file (TOML): its map, frame size, field of view, shading, spacing, effects and patches "
                    "instead of the options (policies, knobs and flights stay the options')");
    cmd->add_option("--heightmap", o.heightmaps, "heightmap image; repeat for several (same scale options)");
    addHeightScaleOptions(*cmd, o.terrain);
    cmd->add_option("--patch-texels", o.patchTexels, kPatchTexelsHelp)->check(CLI::Range(0, 4096));
    cmd->add_option("--patch-levels", o.patchLevels, "patch sizes from --patch-texels up, doubling (1: one size); "
                                                      "default 0: as many as fit the map")
        ->check(CLI::Range(0, terrain::kMaxPatchLevels));
    cmd->add_option("--flight", o.flight, "flight path file (tessera-flight 1); default: the flights of --flights");
    cmd->add_option("--flights", o.flights, "flights derived from the terrain: overview (high, the whole map), low "
                                            "(300 m over the ground, looking ahead)")->delimiter(',')->capture_default_str();
    cmd->add_option("--target-px", o.targetPx, "the headline's error target in pixels")->capture_default_str();
    cmd->add_flag("!--no-search", o.search, "take the headline from the sweep instead of bisecting for the cheapest knob");
    cmd->add_option("--frames", o.frames, "measured frames along the flight per configuration")->capture_default_str();
    cmd->add_option("--warmup", o.warmup, "unmeasured frames before each configuration")->capture_default_str();
    cmd->add_option("--size", o.size, "frame size WxH")->capture_default_str();
    addTextureLimitOption(*cmd, o.textureLimit);
    cmd->add_option("--spacing", o.spacing, terrain::spacingNames())->capture_default_str();
    addErrorReferenceOption(*cmd, o.errorReference);
    addTriangleBudgetOption(*cmd, o.triangleBudget, "timed frame");
    addFrameBudgetOption(*cmd, o.frameBudgetMs, "timed frame");
    cmd->add_option("--policies", o.policies, "comma-separated policies: " + terrain::lodPolicyNames())
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--uniform-levels", o.uniformLevels, "uniform levels to sweep (default 2,4,8,16,32)")->delimiter(',');
    cmd->add_option("--distance-scales", o.distanceScales, "distance scales (default 32..512)")->delimiter(',');
    cmd->add_option("--edge-pixels", o.edgePixels, "pixels per segment (default 16,8,4,2,1)")->delimiter(',');
    cmd->add_option("--error-targets", o.errorTargets, "error-bounded targets in pixels (default 8,4,2,1,0.5)")->delimiter(',');
    cmd->add_option("--popping-frames", o.poppingSteps,
                    "frames of the popping measure per spacing mode (0: skip it)")->capture_default_str();
    cmd->add_option("--effects", o.effects,
                    "effects whose cost to measure against the same flight without them: " + render::publicEffectNames())
        ->delimiter(',');
    cmd->add_option("--out", o.out, "report folder")->capture_default_str();
    return [cmd, options] { return cmd->parsed() ? run(*options) : -1; };
}

}  // namespace tessera::cli
