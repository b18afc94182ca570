// `tessera render`.
#include "tessera/RenderCommand.h"

#include <cstdio>
#include <memory>
#include <tuple>

#include <glm/ext/matrix_transform.hpp>

#include <nlohmann/json.hpp>

#include "engine/bench/Report.h"
#include "engine/gl/HeadlessContext.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/render/ImageFile.h"
#include "engine/render/Supersample.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/FrameSetup.h"
#include "engine/scene/Scene.h"
#include "engine/terrain/OverviewCamera.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tessera/CommandOptions.h"

namespace tessera::cli {
namespace {

struct RenderOptions {
    std::string scene;
    TerrainOptions terrain;
    std::string worldOffset;
    bool reversedZ = false;
    std::string eye, target;
    double fov = scene::Scene{}.camera.fovYDegrees;
    std::string size = "640x480";
    std::string shading = "phong";
    std::string spacing = std::string(terrain::spacingName(scene::Scene{}.key.spacing));
    std::string policy = std::string(terrain::lodPolicyName(scene::Scene{}.key.policy));
    std::optional<float> knob;  // unset: the policy's default
    std::int64_t triangleBudget = 0;
    int msaa = scene::Scene{}.msaa;
    int supersample = scene::Scene{}.supersample;
    std::string out = "out/render.png";
    std::string exr;
    std::string stats;
    bool glDebug = false;
    bool wireframe = false;
    int textureLimit = 0;  // 0: the context's
    double heightBudgetMb = 0.0;  // 0: the whole map on the GPU
};

nlohmann::json statsJson(const render::FrameStats& s, std::int64_t predictedCpu, const gl::ContextInfo& info) {
    nlohmann::json j;
    j["patches"] = s.patches;
    j["patches_culled"] = s.patchesCulled.value_or(-1);
    j["primitives_generated"] = s.counts.primitivesGenerated;
    j["primitives_predicted"] = s.predictedFromLevels.value_or(-1);
    j["primitives_predicted_cpu"] = predictedCpu;
    j["tes_invocations"] = s.counts.tesInvocations ? nlohmann::json(*s.counts.tesInvocations) : nlohmann::json();
    j["tcs_patches"] = s.counts.tcsPatches ? nlohmann::json(*s.counts.tcsPatches) : nlohmann::json();
    j["gpu_ms"] = s.counts.gpuMs;
    j["renderer"] = info.renderer;
    j["max_tess_level"] = info.maxTessLevel;
    return j;
}

// The patch tree and the bounds this frame built over it: what they are, how long they took (on
// all cores), what they hold, and the most memory building them held at once, beside the map's.
nlohmann::json preprocessingJson(const terrain::Terrain& t) {
    nlohmann::json j;
    j["patch_texels"] = t.tree().basePatchTexels();
    j["patch_levels"] = t.tree().levelCount();
    const terrain::ErrorBounds* b = t.bounds();
    j["bounds"] = !b ? "none" : !b->hasTables() ? "patch bounds" : b->exactRings() ? "error tables with exact rings" : "error tables";
    j["bounds_ms"] = b ? b->buildMs : 0.0;
    j["bounds_bytes"] = b ? b->bytes() : 0;
    j["bounds_peak_bytes"] = !b || b->peakBytes < 0 ? nlohmann::json() : nlohmann::json(b->peakBytes);
    j["map_bytes"] = t.heightmap().bytes();
    j["map_out_of_core"] = t.heightmap().outOfCore();
    return j;
}

// How the heights lie on the GPU: null for one texture.
nlohmann::json heightTilesJson(const render::HeightTiles& t) {
    if (!t.tiled()) return nullptr;
    return {{"side", {t.side.x, t.side.y}}, {"count", {t.count.x, t.count.y}}};
}

// What the map is and where its spacing and placement came from.
nlohmann::json heightmapJson(const terrain::Heightmap& m, const glm::dvec3& worldOffset) {
    nlohmann::json j;
    j["file"] = m.name();
    j["width"] = m.width();
    j["height"] = m.height();
    j["sample_type"] = m.sampleType();
    j["texel_size"] = {m.spacing().x, m.spacing().y};
    j["texel_size_source"] = m.spacingSource();
    j["voids_filled"] = m.filledVoids();
    j["world_offset"] = {worldOffset.x, worldOffset.y, worldOffset.z};
    if (const auto& f = m.fetched()) j["network"] = bench::fetchedJson(*f);
    if (const auto& g = m.geo()) {
        j["crs"] = g->crs;
        j["geographic"] = g->geographic;
        j["origin"] = {g->origin.x, g->origin.y};
    }
    return j;
}

// The command line as a scene, so both paths render through renderScene().
core::Result<scene::Scene> sceneFromOptions(const RenderOptions& o) {
    scene::Scene sc;
    if (o.terrain.heightmap.empty()) return core::Error{core::ErrorCode::Usage, "render: --heightmap or --scene is required"};
    const auto size = parseSize("--size", o.size);
    if (!size) return size.error();
    std::tie(sc.width, sc.height) = size.value();
    const auto shading = render::parseShading(o.shading);
    if (!shading) return core::Error{core::ErrorCode::Usage, "--shading '" + o.shading + "' is not " + render::shadingNames()};
    const auto spacing = terrain::parseSpacing(o.spacing);
    if (!spacing)
        return core::Error{core::ErrorCode::Usage, "--spacing '" + o.spacing + "' is not " + terrain::spacingNames()};
    const auto policy = terrain::parseLodPolicy(o.policy);
    if (!policy)
        return core::Error{core::ErrorCode::Usage, "--policy '" + o.policy + "' is not " + terrain::lodPolicyNames()};
    sc.knob = o.knob.value_or(terrain::knobRange(*policy).byDefault);
    if (const std::string problem = terrain::knobProblem(*policy, sc.knob); !problem.empty())
        return core::makeError(core::ErrorCode::InvalidValue, "--" + problem);
    sc.key = {*shading, *spacing, *policy, sc.key.effects};  // the scene's default effects
    sc.triangleBudget = o.triangleBudget;
    sc.msaa = o.msaa;
    sc.supersample = o.supersample;
    sc.wireframe = o.wireframe;
    setSceneTerrain(o.terrain, sc);
    sc.camera.fovYDegrees = o.fov;
    if (o.reversedZ) sc.camera.depth = math::DepthMode::ReversedZ, sc.depthSet = true;
    // Each given vector option, parsed into its place; one not given leaves the default.
    const auto vec3 = [](const char* option, const std::string& text, auto& out) -> core::Status {
        if (text.empty()) return core::Ok{};
        auto v = parseVec3(option, text);
        if (!v) return v.error();
        out = v.value();
        return core::Ok{};
    };
    if (auto s = vec3("--eye", o.eye, sc.eye); !s) return s.error();
    if (auto s = vec3("--target", o.target, sc.target); !s) return s.error();
    if (auto s = vec3("--world-offset", o.worldOffset, sc.worldOffset); !s) return s.error();
    return sc;
}

int renderScene(const scene::Scene& sc, const RenderOptions& o) {
    // Errors found after parsing still name the scene file they came from.
    const auto fail = [&](core::Error e) {
        if (!sc.source.empty()) e.message = "scene '" + sc.source + "': " + e.message;
        return report(e);
    };
    auto context = gl::HeadlessContext::create({o.glDebug});
    if (!context) return report(context.error());
    const gl::ContextInfo info = context.value().info().withTextureLimit(o.textureLimit);

    const std::int64_t budget = budgetBytes(o.heightBudgetMb);
    auto map = loadSceneHeightmap(sc, render::loadableSide(info), budget);
    if (!map) return report(map.error());
    const glm::dvec3 worldOffset = scene::worldOffsetOf(sc, map.value());
    const math::CameraDesc desc = scene::frameCamera(sc, map.value(), double(sc.width) / sc.height, worldOffset);
    auto camera = math::Camera::create(desc);
    if (!camera) return fail(camera.error());

    auto terrainData = createSceneTerrain(sc, map.value(), info);
    if (!terrainData) return fail(terrainData.error());
    render::ProgramCache programs;
    auto renderer = render::TerrainRenderer::create(terrainData.value(), info, programs, budget);
    if (!renderer) return fail(renderer.error());
    describeResidency(renderer.value());
    auto imagery = loadSceneImagery(sc, map.value(), info);
    if (!imagery) return fail(imagery.error());
    if (imagery.value()) renderer.value().setImagery(*imagery.value());
    imagery.value().reset();  // on the GPU now
    const bool reversed = desc.depth == math::DepthMode::ReversedZ;
    const int n = sc.supersample;
    auto target = gl::OffscreenTarget::create(sc.width * n, sc.height * n, sc.msaa, false, reversed,
                                              sc.key.effects & render::kEffectEdges);
    if (!target) return report(target.error());

    render::TerrainSettings settings = scene::frameSettings(sc, map.value(), worldOffset, sc.height, sc.time);
    if (!o.stats.empty()) settings.key.effects |= render::kEffectLevelCapture;
    settings.params.contourWidthPx *= float(n);  // pixels of the output
    settings.params.edgeWidthPx *= n;

    target.value().bind();
    target.value().clear(0.62f, 0.74f, 0.86f, math::farDepth(desc.depth));
    auto stats = renderer.value().draw(camera.value(), settings);
    if (!stats) return report(stats.error());
    if (auto unmet = budgetUnmet(stats.value(), settings)) return fail(*unmet);

    // Supersampled: the box-filtered resolve; else the target's own 8-bit read-back.
    const std::vector<float> resolved = n > 1 ? render::boxDownsample(target.value().readRgbaFloat(), sc.width, sc.height, n)
                                              : std::vector<float>();
    const render::Rgba8Image image = n > 1 ? render::toRgba8(resolved, sc.width, sc.height)
                                           : render::Rgba8Image{sc.width, sc.height, target.value().readRgba8()};
    if (auto s = render::writeRgba8(o.out, image); !s) return report(s.error());
    std::printf("wrote %s\n", o.out.c_str());
    if (!o.exr.empty()) {
        if (auto s = render::writeRgbaFloat(o.exr, image.width, image.height, n > 1 ? resolved : target.value().readRgbaFloat()); !s)
            return report(s.error());
        std::printf("wrote %s\n", o.exr.c_str());
    }
    if (!o.stats.empty()) {
        const auto& r = renderer.value();
        render::TerrainSettings drawn = settings;
        drawn.knob = stats.value().knob;  // what the triangle budget left of it
        const auto cpuLevels = terrainData.value().levels(r.drawnPatches(), render::lodParams(camera.value(), drawn, r.maxLevel()),
                                                      render::lodView(camera.value(), drawn));
        auto json = statsJson(stats.value(), terrain::predictTriangles(cpuLevels, sc.key.spacing, r.maxLevel()), info);
        json.update(lodOutcomeJson(stats.value(), settings));
        json["heightmap"] = heightmapJson(map.value(), worldOffset);
        json["error_reference"] = terrain::errorReferenceName(sc.errorReference);
        json["preprocessing"] = preprocessingJson(terrainData.value());
        json["preprocessing"]["height_tiles"] = heightTilesJson(r.heightTiles());
        json["preprocessing"]["height_pyramid"] =
            r.pyramid().present() ? nlohmann::json{{"tile_side", r.pyramid().side}, {"tiles", r.pyramid().layers}, {"bytes", r.pyramid().bytes()}}
                                  : nlohmann::json(nullptr);
        const render::HeightResidency* resident = r.residency();
        json["preprocessing"]["height_residency"] =
            resident ? nlohmann::json{{"tile_side", resident->tiles().side.x}, {"tiles", resident->tiles().layers()},
                                      {"slots", resident->slots()}, {"bytes", resident->bytes()}, {"resident", resident->resident()},
                                      {"uploads", resident->uploads()}}
                     : nlohmann::json(nullptr);
        if (auto s = writeJson(o.stats, json); !s) return report(s.error());
    }
    return 0;
}

int run(const RenderOptions& o) {
    auto sc = o.scene.empty() ? sceneFromOptions(o) : scene::loadScene(o.scene);
    if (!sc) return report(sc.error());
    return renderScene(sc.value(), o);
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    RenderOptions& o = *options;
    CLI::App* cmd = app.add_subcommand("render", "render one headless frame of a heightmap to PNG");
    CLI::Option* sceneOption =
        cmd->add_option("--scene", o.scene, "a scene file (TOML, tessera_scene = 1) instead of the terrain, camera and look options");
    addTerrainOptions(*cmd, o.terrain);
    cmd->get_option("--heightmap")->required(false);  // unless --scene: checked in sceneFromOptions()
    cmd->add_option("--eye", o.eye, "camera position X,Y,Z in world metres (default: above the south-west corner)");
    cmd->add_option("--target", o.target, "point looked at X,Y,Z (default: the terrain's centre)");
    cmd->add_option("--fov", o.fov, "vertical field of view in degrees, in (0, 180)")->capture_default_str();
    cmd->add_option("--size", o.size, "frame size WxH in pixels")->capture_default_str();
    cmd->add_option("--shading", o.shading, render::shadingNames())->capture_default_str();
    cmd->add_option("--spacing", o.spacing, terrain::spacingNames())->capture_default_str();
    cmd->add_option("--policy", o.policy, "LOD policy: " + terrain::lodPolicyNames())->capture_default_str();
    addKnobOptions(*cmd, o.knob, o.triangleBudget);
    cmd->add_flag("--wireframe", o.wireframe, "draw the triangle wireframe over the shaded frame");
    cmd->add_option("--world-offset", o.worldOffset,
                    "place the terrain at X,Y,Z in the world (eye and target move with it); drawn camera-relative");
    cmd->add_flag("--reversed-z", o.reversedZ, "reversed-Z depth: [0, 1] clip range, 32-bit float depth, GL_GREATER");
    cmd->add_option("--msaa", o.msaa, "MSAA samples, 0 for none")->capture_default_str();
    cmd->add_option("--supersample", o.supersample,
                    "draw at N times the size in each direction and box-filter down (LOD stays the output's)")
        ->check(CLI::Range(1, 8))
        ->capture_default_str();
    cmd->add_option("--out", o.out, "PNG to write")->capture_default_str();
    cmd->add_option("--exr", o.exr, "also write the frame as float OpenEXR here");
    cmd->add_option("--stats", o.stats, "write JSON statistics here (turns on level capture)");
    cmd->add_flag("--gl-debug", o.glDebug, "debug context with KHR_debug output");
    addTextureLimitOption(*cmd, o.textureLimit);
    addHeightBudgetOption(*cmd, o.heightBudgetMb);
    for (CLI::Option* opt : cmd->get_options())
        if (opt != sceneOption && opt->get_name() != "--help" && opt->get_name() != "--out" && opt->get_name() != "--exr" &&
            opt->get_name() != "--stats" && opt->get_name() != "--gl-debug")
            sceneOption->excludes(opt);
    return [cmd, options] { return cmd->parsed() ? run(*options) : -1; };
}

}  // namespace tessera::cli
