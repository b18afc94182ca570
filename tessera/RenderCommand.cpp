// `tessera render`.
#include "tessera/RenderCommand.h"

#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "engine/gl/HeadlessContext.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/render/ImageFile.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/OverviewCamera.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tessera/CommandOptions.h"

namespace tessera::cli {
namespace {

struct RenderOptions {
    TerrainOptions terrain;
    std::string eye, target;
    double fov = 50.0;
    std::string size = "640x480";
    std::string shading = "phong";
    std::string spacing = "fractional_odd";
    std::string policy = "distance";
    float knob = 256.0f;
    int msaa = 4;
    std::string out = "out/render.png";
    std::string exr;
    std::string stats;
    bool glDebug = false;
    bool wireframe = false;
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

int run(const RenderOptions& o) {
    const auto size = parseSize("--size", o.size);
    if (!size) return report(size.error());
    const auto shading = render::parseShading(o.shading);
    if (!shading) return report({core::ErrorCode::Usage, "--shading '" + o.shading + "' is not phong, gouraud or gooch"});
    const auto spacing = terrain::parseSpacing(o.spacing);
    if (!spacing)
        return report({core::ErrorCode::Usage,
                       "--spacing '" + o.spacing + "' is not equal, fractional_even or fractional_odd"});
    const auto policy = terrain::parseLodPolicy(o.policy);
    if (!policy)
        return report({core::ErrorCode::Usage,
                       "--policy '" + o.policy + "' is not uniform, distance, edge-pixels or error-bounded"});
    if (!(o.knob > 0.0f) || !std::isfinite(o.knob))
        return report({core::ErrorCode::InvalidValue, "--knob " + std::to_string(o.knob) + " must be positive and finite"});

    auto context = gl::HeadlessContext::create({o.glDebug});
    if (!context) return report(context.error());
    const gl::ContextInfo& info = context.value().info();

    auto map = terrain::Heightmap::load(o.terrain.heightmap, heightmapOptions(o.terrain, info.maxTextureSize));
    if (!map) return report(map.error());
    for (const auto& w : map.value().warnings()) std::fprintf(stderr, "tessera: warning: %s\n", w.c_str());

    const double aspect = double(size.value().first) / size.value().second;
    math::CameraDesc desc = terrain::overviewCamera(map.value(), aspect, o.fov);
    if (!o.eye.empty()) {
        auto eye = parseVec3("--eye", o.eye);
        if (!eye) return report(eye.error());
        desc.eye = eye.value();
    }
    if (!o.target.empty()) {
        auto target = parseVec3("--target", o.target);
        if (!target) return report(target.error());
        desc.target = target.value();
    }
    auto camera = math::Camera::create(desc);
    if (!camera) return report(camera.error());

    auto renderer = render::TerrainRenderer::create(map.value(), info, o.terrain.patchTexels);
    if (!renderer) return report(renderer.error());
    auto target = gl::OffscreenTarget::create(size.value().first, size.value().second, o.msaa);
    if (!target) return report(target.error());

    render::TerrainSettings settings;
    settings.key = {*shading, *spacing, *policy,
                    render::kEffectCulling | (o.stats.empty() ? 0u : std::uint32_t(render::kEffectLevelCapture))};
    settings.knob = o.knob;
    settings.viewportHeight = size.value().second;
    settings.wireframeOverlay = o.wireframe;
    settings.shading.lightPosition = terrain::northWestLight(map.value());

    target.value().bind();
    glClearColor(0.62f, 0.74f, 0.86f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    auto stats = renderer.value().draw(camera.value(), settings);
    if (!stats) return report(stats.error());

    const render::Rgba8Image image{target.value().width(), target.value().height(), target.value().readRgba8()};
    if (auto s = render::writeRgba8(o.out, image); !s) return report(s.error());
    std::printf("wrote %s\n", o.out.c_str());
    if (!o.exr.empty()) {
        if (auto s = render::writeRgbaFloat(o.exr, image.width, image.height, target.value().readRgbaFloat()); !s)
            return report(s.error());
        std::printf("wrote %s\n", o.exr.c_str());
    }
    if (!o.stats.empty()) {
        const auto& r = renderer.value();
        const auto cpuLevels =
            terrain::computeLevels(r.grid(), map.value(), r.lodParams(camera.value(), settings),
                                   render::TerrainRenderer::lodView(camera.value(), settings), r.builtErrorBounds());
        const auto json = statsJson(stats.value(), terrain::predictTriangles(cpuLevels, *spacing, r.maxLevel()), info);
        std::ofstream file(o.stats);
        file << json.dump(2) << "\n";
        if (!file) return report({core::ErrorCode::OutputFailed, "cannot write '" + o.stats + "'"});
        std::printf("wrote %s\n", o.stats.c_str());
    }
    return 0;
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    RenderOptions& o = *options;
    CLI::App* cmd = app.add_subcommand("render", "render one headless frame of a heightmap to PNG");
    addTerrainOptions(*cmd, o.terrain);
    cmd->add_option("--eye", o.eye, "camera position X,Y,Z in world metres (default: above the south-west corner)");
    cmd->add_option("--target", o.target, "point looked at X,Y,Z (default: the terrain's centre)");
    cmd->add_option("--fov", o.fov, "vertical field of view in degrees, in (0, 180)")->capture_default_str();
    cmd->add_option("--size", o.size, "frame size WxH in pixels")->capture_default_str();
    cmd->add_option("--shading", o.shading, "phong, gouraud or gooch")->capture_default_str();
    cmd->add_option("--spacing", o.spacing, "equal, fractional_even or fractional_odd")->capture_default_str();
    cmd->add_option("--policy", o.policy, "LOD policy: uniform, distance, edge-pixels or error-bounded")
        ->capture_default_str();
    cmd->add_option("--knob", o.knob,
                    "the policy's knob: uniform level, distance scale, pixels per segment, or max error in pixels")
        ->capture_default_str();
    cmd->add_flag("--wireframe", o.wireframe, "draw the triangle wireframe over the shaded frame");
    cmd->add_option("--msaa", o.msaa, "MSAA samples, 0 for none")->capture_default_str();
    cmd->add_option("--out", o.out, "PNG to write")->capture_default_str();
    cmd->add_option("--exr", o.exr, "also write the frame as float OpenEXR here");
    cmd->add_option("--stats", o.stats, "write JSON statistics here (turns on level capture)");
    cmd->add_flag("--gl-debug", o.glDebug, "debug context with KHR_debug output");
    return [cmd, options] { return cmd->parsed() ? run(*options) : -1; };
}

}  // namespace tessera::cli
