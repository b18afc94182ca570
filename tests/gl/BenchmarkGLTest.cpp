// The benchmark: the same knobs and flight give the same triangle counts on every run, and the
// report folder holds every file with the documented columns and keys.
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "engine/bench/Benchmark.h"
#include "engine/bench/Report.h"
#include "engine/math/Perspective.h"
#include "tests/gl/GlTestEnvironment.h"
#include "tests/support/Scratch.h"

using namespace tessera;
namespace fs = std::filesystem;

class BenchmarkGLTest : public test::GlTest {};

namespace {

terrain::Heightmap hills() {
    return terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", terrain::squareTexels(0.02, 0.0, 30.0, 16384)).value();
}

// Two frames of 96 x 72, no warm-up: a few seconds on llvmpipe.
bench::BenchConfig shortRun() {
    bench::BenchConfig c;
    c.frames = 2;
    c.warmup = 0;
    c.width = 96;
    c.height = 72;
    return c;
}

}  // namespace

TEST_F(BenchmarkGLTest, SameKnobsAndFlightGiveTheSameTrianglesAndAFullReport) {
    const auto map = hills();
    bench::BenchConfig c = shortRun();
    c.sweeps = {{terrain::LodPolicy::Distance, {128}}, {terrain::LodPolicy::ErrorBounded, {2}}};
    const auto flight = bench::FlightPath::overview(map, math::focalPixels(72, 50.0));
    const auto a = bench::runBenchmark(map, "hills", flight, c, test::contextInfo(), {});
    const auto b = bench::runBenchmark(map, "hills", flight, c, test::contextInfo(), {});
    ASSERT_TRUE(a) << a.error().message;
    ASSERT_TRUE(b) << b.error().message;
    ASSERT_EQ(a.value().frames.size(), 4u);
    for (std::size_t i = 0; i < a.value().frames.size(); ++i) {
        EXPECT_EQ(a.value().frames[i].triangles, b.value().frames[i].triangles) << i;
        EXPECT_GT(a.value().frames[i].triangles, 0) << i;
    }

    const fs::path dir = test::scratchDir() / "report";
    ASSERT_TRUE(bench::writeReport(dir, {a.value()}, {"test device", "tessera bench (test)", c}));
    std::ifstream csv(dir / "results.csv");
    std::string header;
    std::getline(csv, header);
    // The first release's columns first, in their order; the added ones after them.
    EXPECT_EQ(header, "heightmap,policy,knob,frame,triangles,patches_culled,gpu_ms,cpu_ms,err_max_px,err_p99_px,"
                      "err_mean_px,psnr_db,wall_ms,err_p999_px,covered_px,artefact_px,first_artefact,artefact_max_px,"
                      "floor_max_px,coverage_missing_px,coverage_extra_px,holes_px,silhouette_px,searched,err_data_max_px,"
              "err_surface_max_px,drawn_knob,error_bound_px,binding,select_ms,upload_ms,terrain_ms,other_ms,readback_ms");
    int rows = 0;
    for (std::string line; std::getline(csv, line);) ++rows;
    EXPECT_EQ(rows, 4);
    const auto json = nlohmann::json::parse(std::ifstream(dir / "results.json"));
    ASSERT_TRUE(json["headline"].contains("hills"));
    EXPECT_TRUE(json["headline"]["hills"].contains("error-bounded"));
    EXPECT_TRUE(fs::exists(dir / "report.md"));
    EXPECT_TRUE(fs::exists(dir / "hills_plots.gnuplot"));
    // A wireframe per policy with a headline, at three times the frame size.
    int headlines = 0;
    for (const std::string policy : {"distance", "error-bounded"}) {
        if (json["headline"]["hills"][policy].is_null()) continue;
        ++headlines;
        EXPECT_TRUE(fs::exists(dir / ("hills_wireframe_" + policy + ".png"))) << policy;
    }
    EXPECT_GT(headlines, 0);
    ASSERT_EQ(int(a.value().wireframes.size()), headlines);
    for (const auto& w : a.value().wireframes) {
        EXPECT_EQ(w.image.width, 3 * c.width);
        EXPECT_EQ(w.image.pixels.size(), std::size_t(9 * c.width * c.height * 4));
    }
}

// Past its triangle limit the reference is error-bounded at kReferencePx: the policies' frames
// stay the same; with patches of 64 texels (the finest level is a segment a texel) it draws fewer
// triangles than one a texel, and its own error (the floor) is at most the larger of that target
// and the per-texel mesh's, which it is wherever its tables held a patch at the finest level. The
// nearest approach, found from the patches' boxes, is the one every texel gives.
TEST_F(BenchmarkGLTest, AReferencePastItsLimitIsErrorBoundedWithinItsTarget) {
    const auto map = hills();
    bench::BenchConfig c = shortRun();
    c.search = false;
    c.patchTexels = 64;
    c.sweeps = {{terrain::LodPolicy::Distance, {128}}};
    const auto flight = bench::FlightPath::overview(map, math::focalPixels(72, 50.0));
    const auto perTexel = bench::runBenchmark(map, "hills", flight, c, test::contextInfo(), {});
    c.maxReferenceTriangles = 2 * 256 * 256 - 1;
    const auto bounded = bench::runBenchmark(map, "hills", flight, c, test::contextInfo(), {});
    ASSERT_TRUE(perTexel) << perTexel.error().message;
    ASSERT_TRUE(bounded) << bounded.error().message;
    const bench::ReferenceMesh& a = perTexel.value().reference;
    const bench::ReferenceMesh& b = bounded.value().reference;
    EXPECT_TRUE(a.perTexel);
    EXPECT_EQ(a.policy, terrain::LodPolicy::Uniform);
    EXPECT_EQ(a.perTexelTriangles, 2 * 256 * 256);
    EXPECT_FALSE(b.perTexel);
    EXPECT_EQ(b.policy, terrain::LodPolicy::ErrorBounded);
    EXPECT_EQ(b.knob, bench::kReferencePx);
    // Against the data no level is finer than the per-texel mesh, which at 0.1 px it nearly is here.
    EXPECT_LE(b.meanTriangles, a.meanTriangles);
    EXPECT_LE(bounded.value().floorMaxPx, std::max<double>(bench::kReferencePx, perTexel.value().floorMaxPx));
    ASSERT_EQ(perTexel.value().frames.size(), bounded.value().frames.size());
    for (std::size_t i = 0; i < perTexel.value().frames.size(); ++i)
        EXPECT_EQ(perTexel.value().frames[i].triangles, bounded.value().frames[i].triangles) << i;

    double nearest = std::numeric_limits<double>::infinity();
    for (int frame = 0; frame < c.frames; ++frame) {
        const auto camera = bench::flightCamera(flight, flight.start() + flight.duration() * frame / (c.frames - 1), c, map);
        ASSERT_TRUE(camera);
        for (int z = 0; z < map.height(); ++z)
            for (int x = 0; x < map.width(); ++x)
                nearest = std::min(nearest, glm::length(camera.value().desc().eye - map.modelPoint(x, z)));
    }
    EXPECT_EQ(bounded.value().nearestApproachM, nearest);
    EXPECT_EQ(bounded.value().rtinGrid, 257);
    EXPECT_GT(bounded.value().rtinTriangles, 0);
}
