// `tessera plan --scene FILE`: the frame plan of a scene (render::planFrame) as JSON on stdout.
// The heightmap is read for its size and the context only for its limits; nothing is drawn.
#include "tessera/PlanCommand.h"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/gl/HeadlessContext.h"
#include "engine/render/FramePlan.h"
#include "engine/scene/FrameSetup.h"
#include "engine/scene/Scene.h"
#include "engine/terrain/Terrain.h"
#include "tessera/CommandOptions.h"

namespace tessera::cli {
namespace {

const char* kStageNames[] = {"vertex", "tess_control", "tess_evaluation", "fragment"};

nlohmann::json planJson(const render::FramePlan& plan) {
    nlohmann::json j;
    j["programs"] = nlohmann::json::array();
    for (const render::PlannedProgram& p : plan.programs) {
        nlohmann::json defines;
        for (std::size_t i = 0; i < p.defines.size(); ++i) defines[kStageNames[i]] = p.defines[i];
        j["programs"].push_back(
            {{"name", p.name}, {"key", p.family == "terrain" ? p.key.name() : p.family}, {"defines", defines}});
    }
    j["targets"] = nlohmann::json::array();
    for (const render::PlannedTarget& t : plan.targets)
        j["targets"].push_back(
            {{"name", t.name}, {"format", t.format}, {"width", t.width}, {"height", t.height}, {"samples", t.samples}});
    j["buffers"] = nlohmann::json::array();
    for (const render::PlannedBuffer& b : plan.buffers)
        j["buffers"].push_back({{"name", render::frameBufferName(b.id)}, {"bytes", b.bytes}});
    j["simulation"] = nlohmann::json::array();
    for (const std::string& s : plan.simulation) j["simulation"].push_back({{"name", s}});
    j["passes"] = nlohmann::json::array();
    for (const render::PlannedPass& p : plan.passes)
        j["passes"].push_back({{"name", render::framePassName(p.id)}, {"program", p.program}});
    j["output"] = {{"width", plan.outputWidth}, {"height", plan.outputHeight}, {"supersample", plan.supersample}};
    return j;
}

int run(const std::string& scenePath, const std::string& out) {
    auto sc = scene::loadScene(scenePath);
    if (!sc) return report(sc.error());
    auto context = gl::HeadlessContext::create({});
    if (!context) return report(context.error());
    const gl::ContextInfo& info = context.value().info();
    auto map = loadSceneHeightmap(sc.value(), render::loadableSide(info));
    if (!map) return report(map.error());
    const scene::Scene& s = sc.value();
    const auto terrainData = createSceneTerrain(s, map.value(), info);
    if (!terrainData) return report(terrainData.error());
    const glm::dvec3 worldOffset = scene::worldOffsetOf(s, map.value());
    const render::TerrainSettings settings = scene::frameSettings(s, map.value(), worldOffset, s.height, s.time);
    const math::CameraDesc camera = scene::frameCamera(s, map.value(), double(s.width) / s.height, worldOffset);
    const auto tiles = render::planHeightTiles(map.value().width(), map.value().height(), info.maxTextureSize, info.maxArrayTextureLayers);
    if (!tiles) return report(tiles.error());
    render::FrameRequest r = render::withHeightTiles(
        render::frameRequest(settings, terrainData.value(), info.maxTessLevel, s.width, s.height), tiles.value());
    auto imagery = loadSceneImagery(s, map.value(), info);
    if (!imagery) return report(imagery.error());
    if (imagery.value()) r.imagery = {imagery.value()->width, imagery.value()->height};
    r.msaa = s.msaa;
    r.supersample = s.supersample;
    r.floatDepth = camera.depth == math::DepthMode::ReversedZ;
    const std::string json = planJson(render::planFrame(r)).dump(2) + "\n";
    if (out.empty()) {
        std::fputs(json.c_str(), stdout);
        return 0;
    }
    std::ofstream file(out);
    file << json;
    if (!file) return report({core::ErrorCode::OutputFailed, "cannot write '" + out + "'"});
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

}  // namespace

std::function<int()> addPlanCommand(CLI::App& app) {
    auto paths = std::make_shared<std::pair<std::string, std::string>>();
    CLI::App* cmd = app.add_subcommand("plan", "print what a scene's frame compiles, allocates and runs, as JSON");
    cmd->add_option("--scene", paths->first, "the scene file (TOML, tessera_scene = 1)")->required();
    cmd->add_option("--out", paths->second, "write the plan to this file instead of standard output");
    return [cmd, paths] { return cmd->parsed() ? run(paths->first, paths->second) : -1; };
}

}  // namespace tessera::cli
