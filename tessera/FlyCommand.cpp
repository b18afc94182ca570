// `tessera fly`.
#include "tessera/FlyCommand.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <tuple>


#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include "engine/fly/FlightRecorder.h"
#include "engine/fly/FlyCamera.h"
#include "engine/fly/Hud.h"
#include "engine/gl/TopDownRows.h"
#include "engine/gl/Window.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/render/FrameTimeBudget.h"
#include "engine/render/ImageFile.h"
#include "engine/render/Present.h"
#include "engine/scene/FrameSetup.h"
#include "engine/scene/Scene.h"
#include "engine/terrain/OverviewCamera.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tessera/CommandOptions.h"
#include "tessera/StreamFeed.h"

namespace tessera::cli {
namespace {

struct FlyOptions {
    std::string scene;
    TerrainOptions terrain;
    std::string play, record, screenshot, inject, stats;
    int frames = 0;
    double fixedStep = 0.0;
    std::string size = "1280x720";
    int msaa = 4;
    std::string policy = std::string(terrain::lodPolicyName(scene::Scene{}.key.policy));
    std::optional<float> knob;  // unset: the policy's default
    std::int64_t triangleBudget = 0;
    double frameBudgetMs = 0.0;
    double heightBudgetMb = 0.0;  // 0: the whole map on the GPU
    std::string stream = "auto";  // auto: maps on a server stream by view
    bool untilStreamed = false;
    bool glDebug = false;
};

// Keys pressed in the window, consumed once per frame.
struct KeyQueue {
    std::vector<int> pressed;
    double scroll = 0.0;
};

void onKey(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
    static_cast<KeyQueue*>(glfwGetWindowUserPointer(w))->pressed.push_back(key);
}

void onScroll(GLFWwindow* w, double, double dy) { static_cast<KeyQueue*>(glfwGetWindowUserPointer(w))->scroll += dy; }

// "F4@10,F2@20": key names pressed at frame numbers.
core::Result<std::multimap<int, int>> parseInjected(const std::string& text) {
    std::multimap<int, int> keys;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, end - start);
        const std::size_t at = item.find('@');
        const auto code = at == std::string::npos ? std::nullopt : fly::keyCode(item.substr(0, at));
        char* rest = nullptr;
        const long frame = at == std::string::npos ? -1 : std::strtol(item.c_str() + at + 1, &rest, 10);
        if (!code || frame < 0 || (rest && *rest))
            return core::makeError(core::ErrorCode::Usage, "--inject '" + item + "' is not KEY@FRAME (e.g. F4@10)");
        keys.emplace(static_cast<int>(frame), *code);
        start = end + 1;
    }
    return keys;
}

render::Rgba8Image readWindow(int width, int height) {
    std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(width) * height * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    render::Rgba8Image image{width, height, gl::topDownRows(bottomUp, width, height)};
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    return image;
}

// The command line as a scene (as render makes one), so both paths fly through scene::frameCamera().
core::Result<scene::Scene> sceneFromOptions(const FlyOptions& o) {
    if (o.terrain.heightmap.empty()) return core::Error{core::ErrorCode::Usage, "fly: --heightmap or --scene is required"};
    auto size = parseSize("--size", o.size);
    if (!size) return size.error();
    scene::Scene sc;
    std::tie(sc.width, sc.height) = size.value();
    sc.msaa = o.msaa;
    setSceneTerrain(o.terrain, sc);
    sc.key.policy = terrain::parseLodPolicy(o.policy).value_or(sc.key.policy);
    sc.knob = o.knob.value_or(terrain::knobRange(sc.key.policy).byDefault);
    sc.triangleBudget = o.triangleBudget;
    sc.frameBudgetMs = o.frameBudgetMs;
    return sc;
}

int run(const FlyOptions& o) {
    // A scene gives the terrain, the window's size and samples, the first view and the settings.
    auto loaded = o.scene.empty() ? sceneFromOptions(o) : scene::loadScene(o.scene);
    if (!loaded) return report(loaded.error());
    const scene::Scene& sc = loaded.value();
    auto injected = parseInjected(o.inject);
    if (!injected) return report(injected.error());
    if (o.frames < 0 || o.fixedStep < 0.0 || !std::isfinite(o.fixedStep))
        return report({core::ErrorCode::InvalidValue, "--frames and --fixed-step must not be negative"});
    if (const std::string problem = terrain::knobProblem(sc.key.policy, sc.knob); !problem.empty())
        return report({core::ErrorCode::InvalidValue, "--" + problem});

    auto window = gl::Window::create({sc.width, sc.height, "Tessera: fly", o.glDebug, sc.msaa});
    if (!window) return report(window.error());
    const gl::ContextInfo& info = window.value().info();
    const std::int64_t budget = budgetBytes(o.heightBudgetMb);
    auto stream = openSceneStream(sc, render::loadableSide(info), o.stream);
    if (!stream) return report(stream.error());
    std::optional<terrain::Heightmap> whole;
    if (!stream.value()) {
        auto map = loadSceneHeightmap(sc, render::loadableSide(info), budget);
        if (!map) return report(map.error());
        whole = std::move(map).value();
    }
    const terrain::Heightmap& m = whole ? *whole : stream.value()->map();
    auto terrainData = createSceneTerrain(sc, m, info);
    if (!terrainData) return report(terrainData.error());
    render::ProgramCache programs;
    auto renderer = render::TerrainRenderer::create(terrainData.value(), info, programs, budget);
    if (!renderer) return report(renderer.error());
    describeResidency(renderer.value());
    StreamFeed feed(stream.value().get());
    if (stream.value()) stream.value()->start(terrainData.value());
    auto imagery = loadSceneImagery(sc, m, info);
    if (!imagery) return report(imagery.error());
    if (imagery.value()) renderer.value().setImagery(*imagery.value());
    imagery.value().reset();  // on the GPU now

    std::optional<bench::FlightPath> path;
    if (!o.play.empty()) {
        auto p = bench::FlightPath::load(o.play);
        if (!p) return report(p.error());
        path = std::move(p).value();
    } else if (o.frames > 0 && !sc.eye) {
        path = bench::FlightPath::overview(m, 0.0);  // a scene's own eye is held instead
    }

    KeyQueue queue;
    GLFWwindow* w = window.value().handle();
    glfwSetWindowUserPointer(w, &queue);
    glfwSetKeyCallback(w, onKey);
    glfwSetScrollCallback(w, onScroll);
    fly::Hud hud(w);  // after our callbacks, so ImGui chains to them

    const math::CameraDesc overview = terrain::overviewCamera(m, double(sc.width) / sc.height, sc.camera.fovYDegrees);
    fly::FlySettings settings;
    // Where the terrain lies in the world, as render places it: the camera flies in model space
    // and every frame is drawn camera-relative, so only the matrices see the offset.
    const glm::dvec3 worldOffset = scene::worldOffsetOf(sc, m);
    settings.shading = sc.key.shading;
    settings.spacing = sc.key.spacing;
    settings.policy = sc.key.policy;
    settings.knob() = sc.knob;
    settings.effects = sc.key.effects;
    settings.wireframe = sc.wireframe;
    settings.params = sc.params;
    settings.triangleBudget = sc.triangleBudget;
    settings.frameBudgetMs = sc.frameBudgetMs;
    fly::FlyCamera camera(sc.eye.value_or(overview.eye), sc.target.value_or(overview.target),
                          std::max(terrain::worldExtent(m).x, terrain::worldExtent(m).z) * 0.05);
    fly::FlightRecorder recorder;

    const int factor = sc.supersample, windowSamples = sc.msaa;
    const render::PresentPass present = render::PresentPass::create();
    std::optional<gl::OffscreenTarget> offscreen;  // only while the frame needs it
    bool offscreenEdges = false, offscreenReversed = false;

    const auto began = std::chrono::steady_clock::now();
    double flightTime = 0.0, lastReal = 0.0;
    glm::dvec2 lastCursor(0.0);
    glfwGetCursorPos(w, &lastCursor.x, &lastCursor.y);
    int screenshots = 0;
    bool warnedUnmet = false;  // a budget below the coarsest frame is said once
    std::optional<render::FrameTimeBudget> timer;  // under a frame-time budget
    double lastFrameMs = 0.0;
    nlohmann::json statFrames = nlohmann::json::array();
    for (int frame = 0; !window.value().shouldClose(); ++frame) {
        const auto frameStart = std::chrono::steady_clock::now();
        glfwPollEvents();
        const double real = std::chrono::duration<double>(frameStart - began).count();
        const double dt = o.fixedStep > 0.0 ? o.fixedStep : real - lastReal;
        lastReal = real;
        flightTime = o.fixedStep > 0.0 ? frame * o.fixedStep : real;

        for (int key : queue.pressed) fly::applyKey(settings, key);
        for (auto [it, end] = injected.value().equal_range(frame); it != end; ++it) fly::applyKey(settings, it->second);
        queue.pressed.clear();

        glm::dvec2 cursor;
        glfwGetCursorPos(w, &cursor.x, &cursor.y);
        const bool looking = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && !hud.wantsMouse();
        if (path) {
            const bench::Keyframe k = path->at(path->start() + flightTime);
            camera.setPose(k.eye, k.target, m);
        } else {
            const auto down = [&](int key) { return glfwGetKey(w, key) == GLFW_PRESS; };
            fly::FlyInput in;
            in.forward = down(GLFW_KEY_W), in.back = down(GLFW_KEY_S), in.left = down(GLFW_KEY_A);
            in.right = down(GLFW_KEY_D), in.down = down(GLFW_KEY_Q), in.up = down(GLFW_KEY_E);
            in.fast = down(GLFW_KEY_LEFT_SHIFT) || down(GLFW_KEY_RIGHT_SHIFT);
            in.look = looking ? cursor - lastCursor : glm::dvec2(0.0);
            in.scroll = hud.wantsMouse() ? 0.0 : queue.scroll;
            camera.update(dt, in, m);
        }
        lastCursor = cursor;
        queue.scroll = 0.0;

        int width = 0, height = 0;
        window.value().framebufferSize(width, height);
        if (width < 1 || height < 1) continue;  // minimised
        // The scene's camera at this eye: its near plane follows the eye's clearance, frame by frame,
        // unless the scene gives near and far; the aspect follows a resize.
        const math::CameraDesc desc =
            scene::frameCamera(sc, m, double(width) / height, camera.eye(), camera.target(), worldOffset, settings.effects);
        auto cam = math::Camera::create(desc);
        if (!cam) return report(cam.error());

        render::TerrainSettings frameSettings = settings.applyTo(scene::frameSettings(sc, m, worldOffset, height, sc.time + flightTime));
        frameSettings.params.contourWidthPx *= float(factor);  // pixels of the window
        frameSettings.params.edgeWidthPx *= factor;
        frameSettings.particleDt = float(std::min(dt, 0.1));  // a stalled frame does not fling them
        // A frame-time budget sets the triangle budget, within the one given (if any).
        if (settings.frameBudgetMs > 0.0) {
            if (!timer || timer->targetMs() != settings.frameBudgetMs) timer.emplace(settings.frameBudgetMs, settings.triangleBudget);
            frameSettings.triangleBudget = timer->budget(settings.triangleBudget);
        } else {
            timer.reset();
        }
        // The edges pass reads the frame's edge data and supersampling draws larger than the
        // window: both draw offscreen, then present into the window.
        // Reversed-Z too: its precision needs the float depth buffer the window has not.
        const bool edges = frameSettings.key.effects & render::kEffectEdges;
        const bool reversed = desc.depth == math::DepthMode::ReversedZ;
        if (edges || factor > 1 || reversed) {
            if (!offscreen || offscreen->width() != width * factor || offscreen->height() != height * factor ||
                offscreenEdges != edges || offscreenReversed != reversed) {
                auto t = gl::OffscreenTarget::create(width * factor, height * factor, windowSamples, false, reversed, edges);
                if (!t) return report(t.error());
                offscreen = std::move(t).value();
                offscreenEdges = edges;
                offscreenReversed = reversed;
            }
            offscreen->bind();
            offscreen->clear(0.62f, 0.74f, 0.86f, math::farDepth(desc.depth));
        } else {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, width, height);
            glClearColor(0.62f, 0.74f, 0.86f, 1.0f);
            glClearDepth(math::farDepth(desc.depth));
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        }
        // What has arrived of a streamed map goes in between frames; the frame never waits for it.
        nlohmann::json applied = feed.frame(camera.eye(), dt, terrainData.value(), renderer.value());
        auto stats = renderer.value().draw(cam.value(), frameSettings);
        if (!stats) return report(stats.error());
        if (auto unmet = budgetUnmet(stats.value(), frameSettings); unmet && !warnedUnmet) {
            std::fprintf(stderr, "tessera: warning: %s; drawing that frame\n", unmet->message.c_str());
            warnedUnmet = true;
        }
        if (edges || factor > 1 || reversed) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, width, height);
            if (auto s = present.draw(programs, *offscreen, factor); !s) return report(s.error());
        }
        const auto& st = stats.value();
        fly::HudStats hs;
        hs.gpuMs = st.counts.gpuMs;
        hs.triangles = st.counts.primitivesGenerated;
        hs.patches = st.patches;
        hs.culled = st.patchesCulled.value_or(0);
        hs.knob = st.knob;
        hs.binding = st.binding;
        hs.budgetProbes = st.budgetProbes;
        hs.budgetMs = st.budgetMs;
        hs.position = camera.eye();
        hs.altitude = camera.altitude(m);
        hs.speed = camera.speed();
        hs.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count();
        hs.frameMs = lastFrameMs;
        hs.triangleBudget = frameSettings.triangleBudget;
        const terrain::StreamCounts streamed = feed.counts();
        hs.streamTiles = streamed.tiles;
        hs.streamArrived = streamed.arrived;
        hud.draw(hs, settings);

        const bool last = ((o.frames > 0 && frame + 1 >= o.frames) || (!o.play.empty() && o.frames == 0 && flightTime >= path->duration())) &&
                          (!o.untilStreamed || !stream.value() || streamed.settled);
        if (settings.screenshot) {
            settings.screenshot = false;
            const std::string file = "tessera-screenshot-" + std::to_string(++screenshots) + ".png";
            if (auto s = render::writeRgba8(file, readWindow(width, height)); !s) return report(s.error());
            std::printf("wrote %s\n", file.c_str());
        }
        if (last && !o.screenshot.empty()) {
            if (auto s = render::writeRgba8(o.screenshot, readWindow(width, height)); !s) return report(s.error());
            std::printf("wrote %s\n", o.screenshot.c_str());
        }
        recorder.add(flightTime, camera.eye(), camera.target());
        window.value().swapBuffers();
        if (!o.stats.empty() || timer) {
            // The whole frame, input to swap, with the driver's work finished (llvmpipe draws on
            // the CPU, partly after the calls return), so frames do not overlap in the count:
            // what --stats reports and the frame-time budget holds.
            glFinish();
            lastFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count();
            if (timer) timer->update(lastFrameMs, st.counts.primitivesGenerated);
        }
        if (!o.stats.empty()) {
            // The CPU twin's count of the patches drawn, from the tables as the frame read them.
            render::TerrainSettings drawn = frameSettings;
            drawn.knob = st.knob;
            const auto cpuLevels = terrainData.value().levels(renderer.value().drawnPatches(),
                                                              render::lodParams(cam.value(), drawn, renderer.value().maxLevel()),
                                                              render::lodView(cam.value(), drawn));
            nlohmann::json entry{{"triangles", st.counts.primitivesGenerated},
                                 {"predicted", terrain::predictTriangles(cpuLevels, drawn.key.spacing, renderer.value().maxLevel())},
                                 {"patches", st.patches},
                                 {"wall_ms", lastFrameMs},
                                 {"gpu_ms", st.counts.gpuMs}};
            entry.update(lodOutcomeJson(st, frameSettings));
            if (timer) entry["frame_budget_ms"] = timer->targetMs();
            if (streamed.tiles > 0)
                entry["stream"] = {{"tiles", streamed.tiles}, {"arrived", streamed.arrived}, {"failed", streamed.failed},
                                   {"applied", std::move(applied)}, {"settled", streamed.settled}};
            statFrames.push_back(std::move(entry));
        }
        if (last) break;
    }

    if (!o.stats.empty()) {
        nlohmann::json json{{"size", {sc.width, sc.height}},
                            {"error_reference", terrain::errorReferenceName(terrainData.value().reference())},
                            {"frames", statFrames}};
        if (stream.value()) json["stream"] = streamJson(feed.counts());
        if (auto s = writeJson(o.stats, json); !s) return report(s.error());
    }
    if (!o.record.empty()) {
        auto recorded = recorder.path(o.record);
        if (!recorded) return report(recorded.error());
        std::ofstream out(o.record);
        out << recorded.value().serialize();
        if (!out) return report({core::ErrorCode::OutputFailed, "cannot write '" + o.record + "'"});
        std::printf("wrote %s (%zu keyframes)\n", o.record.c_str(), recorded.value().keyframes().size());
    }
    return 0;
}

}  // namespace

std::function<int()> addFlyCommand(CLI::App& app) {
    auto options = std::make_shared<FlyOptions>();
    FlyOptions& o = *options;
    CLI::App* cmd = app.add_subcommand("fly", "fly over a heightmap in a window, with a HUD of live LOD statistics");
    cmd->add_option("--scene", o.scene,
                    "a scene file (TOML): its terrain, window size, samples, first view, LOD and effects instead of the options");
    addTerrainOptions(*cmd, o.terrain);
    cmd->get_option("--heightmap")->required(false);  // unless --scene: checked in run()
    cmd->add_option("--play", o.play, "fly this flight path and exit at its end");
    cmd->add_option("--record", o.record, "record the flight to this file (the format the benchmark reads)");
    cmd->add_option("--frames", o.frames, "exit after N frames (flying the played path, else held at the scene's eye, else the overview path)");
    cmd->add_option("--screenshot", o.screenshot, "save the last frame of the window to this PNG");
    cmd->add_option("--stats", o.stats,
                    "write JSON here at exit: per frame its triangles, patches, wall ms (input to swap, glFinish'd), GPU ms, "
                    "the knob drawn, error-bounded LOD's bound in pixels, what set it (knob or budget), and the budget's search");
    cmd->add_option("--inject", o.inject, "scripted key presses KEY@FRAME,... (e.g. F4@10,F2@20), as if typed");
    cmd->add_option("--fixed-step", o.fixedStep, "seconds of flight per frame instead of real time (reproducible runs)");
    cmd->add_option("--size", o.size, "window size WxH")->capture_default_str();
    cmd->add_option("--policy", o.policy, "LOD policy: " + terrain::lodPolicyNames())
        ->check([](const std::string& s) { return terrain::parseLodPolicy(s) ? std::string() : "'" + s + "' is not " + terrain::lodPolicyNames(); })
        ->capture_default_str();
    addKnobOptions(*cmd, o.knob, o.triangleBudget);
    addFrameBudgetOption(*cmd, o.frameBudgetMs, "frame");
    cmd->add_option("--msaa", o.msaa, "MSAA samples of the window")->capture_default_str();
    addHeightBudgetOption(*cmd, o.heightBudgetMb);
    addStreamOption(*cmd, o.stream);
    cmd->add_flag("--until-streamed", o.untilStreamed,
                  "with --frames or --play: fly on (held at the path's end) until every tile of a streamed map has arrived and "
                  "its tables are measured");
    cmd->add_flag("--gl-debug", o.glDebug, "debug context with KHR_debug output");
    cmd->footer("Keys:\n" + std::string(fly::keyHelp()) +
                "\nWithout a display, run it under xvfb-run, or use the headless commands (render, bench).");
    return [cmd, options] { return cmd->parsed() ? run(*options) : -1; };
}

}  // namespace tessera::cli
