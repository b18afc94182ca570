// The benchmark's report folder: results.csv, results.json (with the 1 px headline), gnuplot
// plots of accuracy against time and triangles, and report.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/bench/Benchmark.h"
#include "engine/core/Result.h"
#include "engine/raster/SourceAccess.h"

namespace tessera::bench {

/// One policy and knob over the whole flight.
struct Summary {
    std::string heightmap;
    terrain::LodPolicy policy;
    float knob;
    double triangles, gpuMs, cpuMs, wallMs;  // means over frames
    double errMaxPx;                          // max over frames
    double errP99Px, errMeanPx, psnrDb;       // means over frames
    double errP999Px = 0.0;                   // mean over frames
    double errAboveFloorPx = 0.0;  // max over frames of the frame's max error less its reference's
    double trianglesPerCoveredPixel = 0.0;    // mean triangles over mean covered pixels
    int artefactPixels = 0, holes = 0;        // sums over frames
    int silhouettePx = 0;                     // max over frames
    double coverageDiffPixels = 0.0;          // mean over frames of missing + extra
    bool searched = false;                    // a knob the bisection tried
    bool meetsTarget = false;                 // meetsTarget() over the flight
    double errDataMaxPx = 0.0, errSurfaceMaxPx = 0.0;  // max over frames against each reference
};

std::vector<Summary> summarize(const HeightmapRun& run);

/// A map's reading from a server, as --stats and results.json give it: requests, bytes, the wait,
/// and the block cache's hits, misses and discarded entries (null with the cache off).
nlohmann::json fetchedJson(const raster::Fetched& fetched);

/// The configuration meeting the run's target (meetsTarget()) with the fewest triangles, if any does.
std::optional<Summary> headline(const std::vector<Summary>& summaries, terrain::LodPolicy policy);

struct ReportInfo {
    std::string device;    // GL_RENDERER
    std::string command;   // how the run was made
    BenchConfig config;
};

/// Writes every file; plots need gnuplot on PATH (a note in report.md says so when it is absent).
core::Status writeReport(const std::filesystem::path& dir, const std::vector<HeightmapRun>& runs, const ReportInfo& info);

}  // namespace tessera::bench
