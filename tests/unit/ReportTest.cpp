// The benchmark's summary and headline (the knob that meets 1 px with the fewest triangles), and
// the report folder written from hand-made frames: every file, the documented keys, and plots
// drawn even where a path or name holds a quote.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/bench/Report.h"
#include "tests/support/Scratch.h"

using namespace tessera;
using terrain::LodPolicy;
namespace fs = std::filesystem;

namespace {

bench::FrameRecord frame(LodPolicy policy, float knob, int index, std::int64_t triangles, double errMax) {
    return {"map", policy, knob, index, triangles, 2, 1.0 + index, 0.5, 3.0 + index, errMax, errMax / 2, errMax / 4, 40.0 + index};
}

// Distance at three knobs, two frames each: 64 never meets 1 px in its second frame; 128 does
// with fewer triangles than 256. Uniform meets it nowhere.
bench::HeightmapRun run() {
    bench::HeightmapRun r;
    r.name = "map";
    r.patches = 16;
    r.frames = {frame(LodPolicy::Distance, 64, 0, 1000, 0.9), frame(LodPolicy::Distance, 64, 1, 1200, 1.4),
                frame(LodPolicy::Distance, 128, 0, 3000, 0.7), frame(LodPolicy::Distance, 128, 1, 3400, 1.0),
                frame(LodPolicy::Distance, 256, 0, 9000, 0.2), frame(LodPolicy::Distance, 256, 1, 9600, 0.3),
                frame(LodPolicy::Uniform, 4, 0, 500, 3.0), frame(LodPolicy::Uniform, 4, 1, 500, 2.0)};
    return r;
}

}  // namespace

TEST(ReportTest, SummariesAverageFramesAndTakeTheWorstError) {
    const auto s = bench::summarize(run());
    ASSERT_EQ(s.size(), 4u);  // in the order the configurations first appear
    EXPECT_EQ(s[1].policy, LodPolicy::Distance);
    EXPECT_EQ(s[1].knob, 128.0f);
    EXPECT_DOUBLE_EQ(s[1].triangles, 3200.0);
    EXPECT_DOUBLE_EQ(s[1].errMaxPx, 1.0);   // max over frames
    EXPECT_DOUBLE_EQ(s[1].errP99Px, 0.425);  // mean of 0.35 and 0.5
    EXPECT_DOUBLE_EQ(s[1].gpuMs, 1.5);
    EXPECT_DOUBLE_EQ(s[1].wallMs, 3.5);
    EXPECT_DOUBLE_EQ(s[1].psnrDb, 40.5);
    EXPECT_EQ(s[3].policy, LodPolicy::Uniform);
}

TEST(ReportTest, TheHeadlineIsTheCheapestKnobMeetingTheBoundOverTheWholeFlight) {
    const auto s = bench::summarize(run());
    const auto h = bench::headline(s, LodPolicy::Distance);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->knob, 128.0f) << "64 misses 1 px in one frame; 128 meets it exactly, cheaper than 256";
    EXPECT_FALSE(bench::headline(s, LodPolicy::Uniform)) << "no uniform knob meets 1 px";
    EXPECT_FALSE(bench::headline(s, LodPolicy::ErrorBounded)) << "not in the run";
    auto r = run();
    r.targetPx = 1.5;
    const auto loose = bench::headline(bench::summarize(r), LodPolicy::Distance);
    ASSERT_TRUE(loose);
    EXPECT_EQ(loose->knob, 64.0f);
}

TEST(ReportTest, WritesEveryFileAndPlotsWhereNamesHoldQuotes) {
    const fs::path dir = test::scratchDir() / "it's here";
    auto r = run();
    r.name = "o'brien";
    for (auto& f : r.frames) f.heightmap = r.name;
    bench::BenchConfig config;
    config.frames = 2;
    ASSERT_TRUE(bench::writeReport(dir, {r}, {"a 'quoted' device", "tessera bench (test)", config}));
    std::ifstream csv(dir / "results.csv");
    std::string header, line;
    std::getline(csv, header);
    // The first release's columns first, in their order; the added ones after them.
    EXPECT_EQ(header, "heightmap,policy,knob,frame,triangles,patches_culled,gpu_ms,cpu_ms,err_max_px,err_p99_px,"
                      "err_mean_px,psnr_db,wall_ms,err_p999_px,covered_px,artefact_px,first_artefact,artefact_max_px,"
                      "floor_max_px,coverage_missing_px,coverage_extra_px,holes_px,silhouette_px,searched,err_data_max_px,"
              "err_surface_max_px,drawn_knob,error_bound_px,binding,select_ms,upload_ms,terrain_ms,other_ms,readback_ms");
    std::getline(csv, line);
    EXPECT_EQ(line, "o'brien,distance,64.0000,0,1000,2,1.0000,0.5000,0.9000,0.4500,0.2250,40.000,3.0000,0.0000,0,0,-1,"
                    "0.0000,0.0000,0,0,0,0,0,0.0000,0.0000,0.0000,,knob,0.0000,0.0000,0.0000,0.0000,0.0000");
    const auto json = nlohmann::json::parse(std::ifstream(dir / "results.json"));
    EXPECT_EQ(json["headline"]["o'brien"]["distance"]["knob"], 128.0);
    EXPECT_TRUE(json["headline"]["o'brien"]["uniform"].is_null());
    EXPECT_TRUE(fs::exists(dir / "report.md"));
    // gnuplot (installed by tools/deps) ran, without a shell to trip over the quotes.
    for (const char* plot : {"o'brien_accuracy_vs_time.png", "o'brien_accuracy_vs_triangles.png"})
        EXPECT_GT(fs::exists(dir / plot) ? fs::file_size(dir / plot) : 0, 1000u) << plot;
}

// A run whose heights lay in tiles says so in the report and in results.json; one texture says null.
TEST(ReportTest, TiledHeightsAreReported) {
    const fs::path dir = test::scratchDir();
    auto tiled = run(), whole = run();
    whole.name = "whole";
    for (auto& f : whole.frames) f.heightmap = whole.name;
    tiled.heightTiles.side = {53, 41};
    tiled.heightTiles.count = {5, 7};
    bench::BenchConfig config;
    config.frames = 2;
    ASSERT_TRUE(bench::writeReport(dir, {tiled, whole}, {"device", "tessera bench (test)", config}));
    std::stringstream md;
    md << std::ifstream(dir / "report.md").rdbuf();
    EXPECT_NE(md.str().find("heights past the texture limit in 5 x 7 tiles of 53 x 41 texels"), std::string::npos);
    const auto json = nlohmann::json::parse(std::ifstream(dir / "results.json"));
    EXPECT_EQ(json["runs"][tiled.name]["height_tiles"]["side"], nlohmann::json({53, 41}));
    EXPECT_EQ(json["runs"][tiled.name]["height_tiles"]["count"], nlohmann::json({5, 7}));
    EXPECT_TRUE(json["runs"]["whole"]["height_tiles"].is_null());
}
