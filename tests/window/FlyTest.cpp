// `tessera fly` driven under Xvfb: a played path and injected key presses, screenshots of the real
// window checked for terrain and for the toggled settings; recording and playing a flight back;
// and the message without a display.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/bench/FlightPath.h"
#include "engine/render/ImageFile.h"
#include "tests/support/Scratch.h"

namespace fs = std::filesystem;
using tessera::render::Rgba8Image;

namespace {

int fly(const std::string& args, std::string* output = nullptr) {
    const fs::path log = tessera::test::scratchDir() / "fly.log";
    const std::string cmd = std::string(TESSERA_BINARY) + " fly --heightmap " TESSERA_HEIGHTMAPS "/hills_257.png" +
                            " --height-scale 0.02 --texel-size 30 --size 640x400 --msaa 0 " + args + " > " + log.string() +
                            " 2>&1";
    const int status = std::system(cmd.c_str());
    if (output) {
        std::ifstream in(log);
        std::stringstream s;
        s << in.rdbuf();
        *output = s.str();
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Rgba8Image load(const fs::path& p) {
    auto image = tessera::render::readRgba8(p);
    EXPECT_TRUE(image) << p;
    return image ? image.value() : Rgba8Image{};
}

// The HUD covers the top-left corner, 365 px wide: look at the frame right of it, the last three
// eighths of a 640 px window (counted(): their pixels).
int firstCounted(const Rgba8Image& im) { return im.width * 5 / 8; }
int counted(const Rgba8Image& im) { return (im.width - firstCounted(im)) * im.height; }
int terrainPixels(const Rgba8Image& im) {
    int n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = firstCounted(im); x < im.width; ++x) {
            const auto* p = &im.pixels[(static_cast<std::size_t>(y) * im.width + x) * 4];
            const bool sky = p[0] == 158 && p[1] == 189 && p[2] == 219;
            n += !sky;
        }
    return n;
}

class FlyTest : public ::testing::Test {
protected:
    void SetUp() override { mDir = tessera::test::scratchDir(); }
    fs::path mDir;
};

}  // namespace

TEST_F(FlyTest, ShowsTerrainAndAToggledSettingChangesTheFrame) {
    ASSERT_EQ(fly("--frames 8 --fixed-step 0.5 --screenshot " + (mDir / "plain.png").string()), 0);
    ASSERT_EQ(fly("--frames 8 --fixed-step 0.5 --inject F4@2,F5@3 --screenshot " + (mDir / "toggled.png").string()), 0);
    const Rgba8Image plain = load(mDir / "plain.png"), toggled = load(mDir / "toggled.png");
    ASSERT_EQ(plain.width, 640);
    ASSERT_EQ(plain.height, 400);
    const int half = plain.width / 2 * plain.height;
    EXPECT_GT(terrainPixels(plain), counted(plain) / 5) << "the window shows too little terrain";
    EXPECT_LT(terrainPixels(plain), counted(plain)) << "no sky at all: the camera is not where the path says";
    // The same camera (fixed step), so every difference comes from wireframe and LOD colouring.
    int differing = 0;
    for (std::size_t i = 0; i < plain.pixels.size(); i += 4)
        differing += std::abs(int(plain.pixels[i]) - int(toggled.pixels[i])) + std::abs(int(plain.pixels[i + 1]) - int(toggled.pixels[i + 1])) > 24;
    EXPECT_GT(differing, half / 20);
}

// --imagery in the window: a plain blue image (a PNG stretched over the ungeoreferenced hills, with
// the warning saying so) is the terrain's colour in every frame, whatever the effects toggled: its lit
// pixels are blue-dominant, where the height ramp has none.
TEST_F(FlyTest, ImageryIsTheTerrainsColourWhateverIsToggled) {
    const fs::path image = mDir / "blue.png";
    ASSERT_TRUE(tessera::render::writeRgba8(image, {4, 4, [] {
        std::vector<std::uint8_t> p(64);
        for (std::size_t i = 0; i < p.size(); i += 4) p[i] = 30, p[i + 1] = 60, p[i + 2] = 230, p[i + 3] = 255;
        return p;
    }()}));
    std::string output;
    ASSERT_EQ(fly("--imagery " + image.string() + " --frames 4 --fixed-step 0.5 --inject F10@1 --screenshot " +
                      (mDir / "draped.png").string(), &output),
              0)
        << output;
    EXPECT_NE(output.find("stretched over the map's extent, as neither the map nor the imagery is georeferenced"), std::string::npos)
        << output;
    const Rgba8Image im = load(mDir / "draped.png");
    int blue = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = firstCounted(im); x < im.width; ++x) {
            const auto* p = &im.pixels[(static_cast<std::size_t>(y) * im.width + x) * 4];
            const bool sky = p[0] == 158 && p[1] == 189 && p[2] == 219;
            blue += !sky && p[2] > p[0] + 40 && p[2] > p[1] + 40;
        }
    EXPECT_GT(blue, terrainPixels(im) * 9 / 10) << "the frame is not drawn in the imagery's colour";
}

// --stats: one entry a frame, with the counts the renderer saw and the bound error-bounded LOD
// (fly's default policy, 1 px) holds; uniform LOD (F6, the next policy) has no bound to report, but
// what set its knob.
TEST_F(FlyTest, StatsHaveOneEntryPerFrameWithItsCountsAndBound) {
    const fs::path stats = mDir / "stats.json";
    ASSERT_EQ(fly("--frames 6 --fixed-step 0.5 --inject F6@3 --stats " + stats.string()), 0);
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("error_reference"), "data");
    EXPECT_EQ(j.at("size"), nlohmann::json({640, 400}));
    const auto& frames = j.at("frames");
    ASSERT_EQ(frames.size(), 6u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const auto& f = frames[i];
        EXPECT_GT(f.at("triangles").get<long long>(), 0) << i;
        EXPECT_GT(f.at("patches").get<int>(), 0) << i;
        EXPECT_GT(f.at("wall_ms").get<double>(), 0.0) << i;
        EXPECT_GE(f.at("gpu_ms").get<double>(), 0.0) << i;
        if (i < 3) {
            EXPECT_EQ(f.at("error_bound_px"), 1.0) << i;
            EXPECT_EQ(f.at("binding"), "knob") << i;
        } else {
            EXPECT_TRUE(f.at("error_bound_px").is_null()) << i;
            EXPECT_EQ(f.at("binding"), "knob") << i;
            EXPECT_EQ(f.at("knob"), 16.0) << i;  // uniform's default level
        }
    }
}

// --triangle-budget: every frame of the flight within it, generated triangles being the predicted
// ones, and the bound the budget left reported as such (coarser than the 1 px knob).
TEST_F(FlyTest, ATriangleBudgetHoldsEveryFrameAndSaysItBinds) {
    const fs::path stats = mDir / "budget.json";
    ASSERT_EQ(fly("--frames 5 --fixed-step 0.5 --triangle-budget 3000 --stats " + stats.string()), 0);
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& frames = j.at("frames");
    ASSERT_EQ(frames.size(), 5u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const auto& f = frames[i];
        EXPECT_GT(f.at("triangles").get<long long>(), 1000) << i;
        EXPECT_LE(f.at("triangles").get<long long>(), 3000) << i;
        EXPECT_EQ(f.at("binding"), "budget") << i;
        EXPECT_GT(f.at("error_bound_px").get<double>(), 1.0) << i;
        EXPECT_EQ(f.at("triangle_budget"), 3000) << i;
        EXPECT_GE(f.at("budget_probes").get<int>(), 2) << i;
    }
}

// --frame-budget-ms: the triangle budget follows the measured frame times. A target no frame can
// meet (10 us) halves the budget every frame, each frame within its budget; one every frame meets
// (100 s) leaves the knob to bind. Whether a flight holds a reachable target is the benchmark's
// and the note's measure, not a timed test's.
TEST_F(FlyTest, AFrameTimeBudgetSetsEachFramesTriangleBudgetFromTheLastFramesTime) {
    const fs::path tight = mDir / "tight.json", loose = mDir / "loose.json";
    ASSERT_EQ(fly("--frames 6 --fixed-step 0.5 --frame-budget-ms 0.01 --stats " + tight.string()), 0);
    ASSERT_EQ(fly("--frames 3 --fixed-step 0.5 --frame-budget-ms 100000 --stats " + loose.string()), 0);
    const nlohmann::json t = nlohmann::json::parse(std::ifstream(tight)), l = nlohmann::json::parse(std::ifstream(loose));
    long long previous = 0;  // what the last frame drew (at most its budget)
    for (std::size_t i = 0; i < t.at("frames").size(); ++i) {
        const auto& f = t.at("frames")[i];
        const long long budget = f.at("triangle_budget").get<long long>();
        EXPECT_EQ(f.at("frame_budget_ms"), 0.01) << i;
        EXPECT_LE(f.at("triangles").get<long long>(), budget) << i;
        if (i > 0) {
            EXPECT_EQ(budget, std::max(previous / 2, 1000LL)) << i << ": not half the last frame's " << previous;
        }
        previous = f.at("triangles").get<long long>();
    }
    for (const auto& f : l.at("frames")) EXPECT_EQ(f.at("binding"), "knob");
}

// One scene, one frame setup: render, fly --frames 1 and the benchmark (a flight held at the
// scene's camera, the scene's knob) draw the same triangles. The 12-texel tree under error-bounded
// LOD with culling: the defaults, where every command once built its frame its own way.
TEST_F(FlyTest, OneSceneGivesTheSameTrianglesInRenderFlyAndTheBenchmark) {
    const fs::path scene = mDir / "same.toml", flight = mDir / "held.path", renderStats = mDir / "render.json",
                   flyStats = mDir / "fly.json", bench = mDir / "bench";
    std::ofstream(scene) << "tessera_scene = 1\n[terrain]\nheightmap = \"" TESSERA_HEIGHTMAPS "/hills_257.png\"\n"
                         << "height_scale = 0.02\ntexel_size = 30\n[camera]\neye = [-500, 2400, 9000]\ntarget = [3800, 300, 3800]\n"
                         << "[render]\nwidth = 320\nheight = 200\nmsaa = 0\nknob = 2\n";
    std::ofstream(flight) << "tessera-flight 1\n0 -500 2400 9000 3800 300 3800\n1 -500 2400 9000 3800 300 3800\n";
    const auto run = [&](const std::string& args) {
        return std::system((std::string(TESSERA_BINARY) + " " + args + " > " + (mDir / "out.log").string() + " 2>&1").c_str());
    };
    ASSERT_EQ(run("render --scene " + scene.string() + " --out " + (mDir / "r.png").string() + " --stats " + renderStats.string()), 0);
    ASSERT_EQ(run("fly --scene " + scene.string() + " --frames 1 --stats " + flyStats.string()), 0);
    ASSERT_EQ(run("bench --scene " + scene.string() + " --flight " + flight.string() +
                  " --policies error-bounded --error-targets 2 --no-search --frames 1 --warmup 0 --popping-frames 0 --out " + bench.string()),
              0);
    const long long rendered = nlohmann::json::parse(std::ifstream(renderStats)).at("primitives_generated").get<long long>();
    const long long flown = nlohmann::json::parse(std::ifstream(flyStats)).at("frames")[0].at("triangles").get<long long>();
    std::ifstream csv(bench / "results.csv");
    std::string header, row, cell;
    std::getline(csv, header);
    std::getline(csv, row);
    std::vector<std::string> cells;
    for (std::stringstream in(row); std::getline(in, cell, ',');) cells.push_back(cell);
    ASSERT_GT(cells.size(), 4u) << row;
    const long long benched = std::stoll(cells[4]);  // heightmap,policy,knob,frame,triangles
    EXPECT_GT(rendered, 1000);
    EXPECT_EQ(flown, rendered);
    EXPECT_EQ(benched, rendered);
}

// A scene's camera fields reach fly as they reach render: the terrain 10,000 km from the origin
// with reversed-Z depth and the scene's near and far draws the frame of the terrain at the origin
// (every frame is camera-relative); a near plane past the terrain draws only sky.
TEST_F(FlyTest, HonoursTheScenesWorldOffsetDepthModeAndNearFar) {
    const auto scene = [&](const std::string& name, const std::string& terrain, const std::string& camera) {
        const fs::path file = mDir / name;
        std::ofstream(file) << "tessera_scene = 1\n[terrain]\nheightmap = \"" TESSERA_HEIGHTMAPS "/hills_257.png\"\n"
                            << "height_scale = 0.02\ntexel_size = 30\n" << terrain << "[camera]\neye = [-500, 2400, 9000]\n"
                            << "target = [3800, 300, 3800]\n" << camera << "[render]\nwidth = 640\nheight = 400\nmsaa = 0\n";
        return file.string();
    };
    const std::string plain = scene("plain.toml", "", "near = 10.0\nfar = 40000.0\n");
    const std::string moved = scene("moved.toml", "world_offset = [1e7, 0, 1e7]\n", "near = 10.0\nfar = 40000.0\ndepth = \"reversed-z\"\n");
    const std::string clipped = scene("clipped.toml", "", "near = 30000.0\nfar = 40000.0\n");
    for (const auto& [file, shot] : {std::pair{plain, "plain.png"}, {moved, "moved.png"}, {clipped, "clipped.png"}})
        ASSERT_EQ(std::system((std::string(TESSERA_BINARY) + " fly --scene " + file + " --frames 2 --fixed-step 0.5 --screenshot " + (mDir / shot).string() +
                               " > " + (mDir / "fly.log").string() + " 2>&1").c_str()),
                  0)
            << file;
    const Rgba8Image a = load(mDir / "plain.png"), b = load(mDir / "moved.png"), c = load(mDir / "clipped.png");
    ASSERT_GT(terrainPixels(a), counted(a) / 5);
    // Depth precision differs between the modes (24-bit fixed against 32-bit float reversed), so
    // a few pixels along silhouettes may resolve apart: at most 1 %.
    int differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
        differing += std::abs(int(a.pixels[i]) - int(b.pixels[i])) + std::abs(int(a.pixels[i + 1]) - int(b.pixels[i + 1])) > 24;
    EXPECT_LE(differing, a.width * a.height / 100);
    EXPECT_LT(terrainPixels(c), terrainPixels(a) / 4) << "the scene's near plane is ignored (or the HUD reaches into the part counted)";
}

// With edges (F11) the frame is drawn offscreen and presented: the same frame as drawn into the
// window, but for the edge lines, which only darken it.
TEST_F(FlyTest, EdgesDrawOffscreenAndPresentTheSameFrameWithLines) {
    ASSERT_EQ(fly("--frames 4 --fixed-step 0.5 --screenshot " + (mDir / "plain.png").string()), 0);
    ASSERT_EQ(fly("--frames 4 --fixed-step 0.5 --inject F11@1 --screenshot " + (mDir / "edges.png").string()), 0);
    const Rgba8Image plain = load(mDir / "plain.png"), edges = load(mDir / "edges.png");
    ASSERT_EQ(plain.pixels.size(), edges.pixels.size());
    int same = 0, darker = 0, brighter = 0, terrain = 0;
    for (int y = 0; y < plain.height; ++y)
        for (int x = plain.width / 2; x < plain.width; ++x) {  // clear of the HUD
            const std::size_t i = (std::size_t(y) * plain.width + x) * 4;
            int most = 0, least = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = int(edges.pixels[i + c]) - int(plain.pixels[i + c]);
                most = std::max(most, d);
                least = std::min(least, d);
            }
            // 1 level: the offscreen frame is half-float, rounded to 8 bits once more on presenting.
            same += most <= 1 && least >= -1;
            darker += least < -64;
            brighter += most > 1;
            terrain += !(plain.pixels[i] == 158 && plain.pixels[i + 1] == 189 && plain.pixels[i + 2] == 219);
        }
    const int half = plain.width / 2 * plain.height;
    EXPECT_EQ(brighter, 0) << "edges are blended black: nothing gets brighter";
    EXPECT_GT(darker, terrain / 200) << "too few edge pixels: " << darker << " of " << terrain << " terrain pixels";
    EXPECT_GT(same, half * 8 / 10) << "the presented frame is not the frame: " << same << " of " << half << " pixels match";
}

// P toggles the particles: flakes appear in the frame, and they move from one frame to the next
// while the camera stands still (a played flight whose two keyframes are the same pose).
TEST_F(FlyTest, ParticlesFallFromFrameToFrame) {
    const fs::path still = mDir / "still.flight";
    std::ofstream(still) << "tessera-flight 1\n0  1500 40 6000  3800 450 3800\n100  1500 40 6000  3800 450 3800\n";
    const std::string play = "--play " + still.string() + " --fixed-step 0.1 ";
    ASSERT_EQ(fly(play + "--frames 6 --screenshot " + (mDir / "plain.png").string()), 0);
    ASSERT_EQ(fly(play + "--frames 6 --inject P@1 --screenshot " + (mDir / "snow6.png").string()), 0);
    ASSERT_EQ(fly(play + "--frames 9 --inject P@1 --screenshot " + (mDir / "snow9.png").string()), 0);
    const Rgba8Image plain = load(mDir / "plain.png"), six = load(mDir / "snow6.png"), nine = load(mDir / "snow9.png");
    const auto differing = [](const Rgba8Image& a, const Rgba8Image& b) {
        int n = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = a.width / 2; x < a.width; ++x) {  // clear of the HUD
                const std::size_t i = (std::size_t(y) * a.width + x) * 4;
                n += std::abs(int(a.pixels[i]) - int(b.pixels[i])) + std::abs(int(a.pixels[i + 1]) - int(b.pixels[i + 1])) > 24;
            }
        return n;
    };
    EXPECT_GT(differing(plain, six), 50) << "no flakes in the frame";
    EXPECT_GT(differing(six, nine), 50) << "the flakes did not move";
}

// The lecture's hierarchy spins with fly's time: the same still camera half a second later sees the
// spheres elsewhere (and the terrain where it was).
TEST_F(FlyTest, TheSphereHierarchySpins) {
    const fs::path still = mDir / "still.flight";
    std::ofstream(still) << "tessera-flight 1\n0  1800 110 6080  1800 80 5700\n100  1800 110 6080  1800 80 5700\n";
    const std::string play = "--scene " TESSERA_HEIGHTMAPS "/hills_spheres.toml --play " + still.string() + " --fixed-step 0.5 ";
    ASSERT_EQ(fly(play + "--frames 2 --screenshot " + (mDir / "a.png").string()), 0);
    ASSERT_EQ(fly(play + "--frames 3 --screenshot " + (mDir / "b.png").string()), 0);
    const Rgba8Image a = load(mDir / "a.png"), b = load(mDir / "b.png");
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    int moved = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = a.width / 2; x < a.width; ++x) {  // clear of the HUD
            const std::size_t i = (std::size_t(y) * a.width + x) * 4;
            moved += std::abs(int(a.pixels[i]) - int(b.pixels[i])) + std::abs(int(a.pixels[i + 2]) - int(b.pixels[i + 2])) > 24;
        }
    EXPECT_GT(moved, 200) << "the spheres did not turn";
}

TEST_F(FlyTest, RecordsAFlightThatPlaysBack) {
    const fs::path flight = mDir / "recorded.flight";
    ASSERT_EQ(fly("--frames 10 --fixed-step 0.5 --record " + flight.string()), 0);
    const auto path = tessera::bench::FlightPath::load(flight);
    ASSERT_TRUE(path) << path.error().message;
    EXPECT_GE(path.value().keyframes().size(), 8u);
    std::string out;
    ASSERT_EQ(fly("--play " + flight.string() + " --fixed-step 0.5 --screenshot " + (mDir / "played.png").string(), &out), 0)
        << out;
    EXPECT_GT(terrainPixels(load(mDir / "played.png")), 0);
}

TEST_F(FlyTest, BadInputAndNoDisplayAreRefusedWithAClearMessage) {
    std::string out;
    EXPECT_EQ(fly("--frames 2 --inject F4", &out), 2);
    EXPECT_NE(out.find("--inject 'F4' is not KEY@FRAME"), std::string::npos) << out;
    std::ofstream(mDir / "bad.flight") << "tessera-flight 1\n0 1 2 3\n";
    EXPECT_EQ(fly("--play " + (mDir / "bad.flight").string(), &out), 2);
    EXPECT_NE(out.find("bad.flight':2: expected 7 finite numbers"), std::string::npos) << out;
    const std::string display = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
    unsetenv("DISPLAY");
    EXPECT_EQ(fly("--frames 2", &out), 3);
    if (!display.empty()) setenv("DISPLAY", display.c_str(), 1);
    EXPECT_NE(out.find("xvfb-run"), std::string::npos) << out;
}

TEST_F(FlyTest, HelpListsTheKeys) {
    std::string out;
    const std::string cmd = std::string(TESSERA_BINARY) + " fly --help > " + (mDir / "help.txt").string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream in(mDir / "help.txt");
    std::stringstream s;
    s << in.rdbuf();
    for (const char* key : {"F1", "F4", "F5", "F12", "W/A/S/D", "--play", "--record", "--screenshot"})
        EXPECT_NE(s.str().find(key), std::string::npos) << key;
}
