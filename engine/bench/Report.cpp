// Report files. Plots are drawn by gnuplot (Debian's gnuplot-nox) from data files written here;
// gnuplot is started without a shell, so no path or name is ever parsed as a command.
#include "engine/bench/Report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <spawn.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "engine/render/Accuracy.h"
#include "engine/render/ImageFile.h"
#include "engine/terrain/Rtin.h"

extern char** environ;

namespace tessera::bench {
namespace {

namespace fs = std::filesystem;

core::Status writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    if (!out) return core::makeError(core::ErrorCode::OutputFailed, "cannot write '" + path.string() + "'");
    return core::Ok{};
}

std::string num(double v, int precision = 3) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", precision, v);
    return b;
}

std::string megabytes(std::int64_t bytes) { return num(double(bytes) / 1e6, 1) + " MB"; }

std::string policyName(terrain::LodPolicy p) { return std::string(terrain::lodPolicyName(p)); }

nlohmann::json summaryJson(const Summary& s) {
    return {{"knob", s.knob}, {"triangles", s.triangles}, {"gpu_ms", s.gpuMs}, {"cpu_ms", s.cpuMs},
            {"wall_ms", s.wallMs}, {"err_max_px", s.errMaxPx}, {"err_p99_px", s.errP99Px},
            {"err_mean_px", s.errMeanPx}, {"psnr_db", std::isinf(s.psnrDb) ? nlohmann::json("inf") : nlohmann::json(s.psnrDb)},
            {"err_p999_px", s.errP999Px}, {"err_above_floor_px", s.errAboveFloorPx},
            {"triangles_per_covered_pixel", s.trianglesPerCoveredPixel}, {"artefact_pixels", s.artefactPixels},
            {"holes", s.holes}, {"silhouette_px", s.silhouettePx}, {"coverage_diff_pixels", s.coverageDiffPixels},
            {"searched", s.searched}, {"meets_target", s.meetsTarget}, {"err_data_max_px", s.errDataMaxPx},
            {"err_surface_max_px", s.errSurfaceMaxPx}};
}

// The first twelve columns are those of the first release; the rest were added after them.
std::string csv(const std::vector<HeightmapRun>& runs) {
    std::string out = "heightmap,policy,knob,frame,triangles,patches_culled,gpu_ms,cpu_ms,err_max_px,err_p99_px,"
                      "err_mean_px,psnr_db,wall_ms,err_p999_px,covered_px,artefact_px,first_artefact,artefact_max_px,"
                      "floor_max_px,coverage_missing_px,coverage_extra_px,holes_px,silhouette_px,searched,err_data_max_px,"
                      "err_surface_max_px,drawn_knob,error_bound_px,binding,select_ms,upload_ms,terrain_ms,other_ms,readback_ms\n";
    for (const auto& run : runs)
        for (const FrameRecord& f : run.frames)
            out += f.heightmap + "," + policyName(f.policy) + "," + num(f.knob, 4) + "," + std::to_string(f.frame) + "," +
                   std::to_string(f.triangles) + "," + std::to_string(f.patchesCulled) + "," + num(f.gpuMs, 4) + "," +
                   num(f.cpuMs, 4) + "," + num(f.errMaxPx, 4) + "," + num(f.errP99Px, 4) + "," + num(f.errMeanPx, 4) +
                   "," + num(f.psnrDb, 3) + "," + num(f.wallMs, 4) + "," + num(f.errP999Px, 4) + "," +
                   std::to_string(f.coveredPixels) + "," + std::to_string(f.artefactPixels) + "," +
                   std::to_string(f.firstArtefact) + "," + num(f.artefactMaxPx, 4) + "," + num(f.floorMaxPx, 4) + "," +
                   std::to_string(f.coverageMissing) + "," + std::to_string(f.coverageExtra) + "," +
                   std::to_string(f.holes) + "," + std::to_string(f.silhouettePx) + "," + (f.searched ? "1" : "0") + "," +
                   num(f.errDataMaxPx, 4) + "," + num(f.errSurfaceMaxPx, 4) + "," + num(f.drawnKnob, 4) + "," +
                   (f.policy == terrain::LodPolicy::ErrorBounded ? num(f.drawnKnob, 4) : std::string()) + "," +
                   std::string(terrain::bindingName(f.binding)) + "," + num(f.phases.selectMs, 4) + "," + num(f.phases.uploadMs, 4) +
                   "," + num(f.phases.terrainMs, 4) + "," + num(f.phases.otherMs, 4) + "," + num(f.phases.readbackMs, 4) + "\n";
    return out;
}

// What each timing covers, by driver: the report's readers compare numbers across machines.
std::string timingNote(const std::string& device) {
    std::string s = "Timings are of the frame a user draws (culling on, no world-position target, no level capture, "
                    "no prediction): that draw alone is timed, and the error, coverage and PSNR come from a second, "
                    "untimed draw of the same frame with the instruments on. `gpu_ms` is GL_TIME_ELAPSED around the "
                    "draw calls; `cpu_ms` the API work (uniforms, bindings, draw calls) until the counters are read; "
                    "`wall_ms` from the first API call of the frame until glFinish returns.";
    if (device.find("llvmpipe") != std::string::npos)
        s += " On llvmpipe (" + device + ") the control and evaluation shaders run on the CPU inside the draw call, "
             "and the timer query mostly covers the deferred rasterization, so `wall_ms` is the figure that "
             "includes tessellation.";
    else
        s += " On a hardware driver (" + device + ") `gpu_ms` covers every shader stage and `wall_ms` adds the "
             "submission and the wait.";
    return s + "\n\n";
}

// A gnuplot single-quoted string: a quote inside is written twice.
std::string quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

// `gnuplot script` run in `dir`, no shell between: its exit status, or -1 when gnuplot is not on PATH.
int runGnuplot(const fs::path& dir, const std::string& script) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
    std::string program = "gnuplot", file = script;
    char* argv[] = {program.data(), file.data(), nullptr};
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return -1;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

constexpr terrain::LodPolicy kPolicies[] = {terrain::LodPolicy::Uniform, terrain::LodPolicy::Distance,
                                            terrain::LodPolicy::EdgePixels, terrain::LodPolicy::ErrorBounded};

// gnuplot: one curve per policy, error on a log axis.
std::string plotScript(const std::string& data, const std::string& png, const std::string& xColumn,
                       const std::string& xLabel, bool logX, const std::vector<terrain::LodPolicy>& policies,
                       const std::string& title) {
    std::string s = "set terminal pngcairo size 900,600 font 'sans,11' noenhanced\nset output " + quoted(png) + "\n";
    s += "set title " + quoted(title) + "\nset xlabel " + quoted(xLabel) +
         "\nset ylabel 'max screen-space error over the flight (px)'\n";
    s += "set logscale y\nset grid\nset key top right\n";
    if (logX) s += "set logscale x\n";
    s += "set arrow from graph 0, first 1 to graph 1, first 1 nohead dashtype 2 lc rgb '#888888'\nplot ";
    for (std::size_t i = 0; i < policies.size(); ++i) {
        if (i) s += ", ";
        s += quoted(data) + " index " + std::to_string(i) + " using " + xColumn + ":6 with linespoints lw 2 title " +
             quoted(policyName(policies[i]));
    }
    return s + "\n";
}

}  // namespace

nlohmann::json fetchedJson(const raster::Fetched& f) {
    nlohmann::json cache;
    if (f.cache)
        cache = {{"hits", f.cache->hits}, {"misses", f.cache->misses}, {"discarded", f.cache->discarded},
                 {"bytes_read", f.cache->bytesRead}, {"bytes_written", f.cache->bytesWritten}};
    return {{"requests", f.traffic ? nlohmann::json(f.traffic->requests) : nlohmann::json()},
            {"bytes_fetched", f.traffic ? nlohmann::json(f.traffic->bytes) : nlohmann::json()},
            {"wait_ms", f.waitMs},
            {"cache", cache}};
}

std::vector<Summary> summarize(const HeightmapRun& run) {
    std::map<std::pair<int, float>, std::vector<const FrameRecord*>> groups;
    std::vector<std::pair<int, float>> order;
    for (const FrameRecord& f : run.frames) {
        const auto key = std::make_pair(static_cast<int>(f.policy), f.knob);
        if (!groups.count(key)) order.push_back(key);
        groups[key].push_back(&f);
    }
    std::vector<Summary> out;
    for (const auto& key : order) {
        const auto& g = groups[key];
        Summary s{run.name, g.front()->policy, key.second, 0, 0, 0, 0, 0, 0, 0, 0};
        double covered = 0.0;
        std::vector<FrameRecord> frames;
        s.errAboveFloorPx = -std::numeric_limits<double>::infinity();
        for (const FrameRecord* f : g) {
            s.triangles += double(f->triangles);
            s.gpuMs += f->gpuMs;
            s.cpuMs += f->cpuMs;
            s.wallMs += f->wallMs;
            s.errMaxPx = std::max(s.errMaxPx, f->errMaxPx);
            s.errP99Px += f->errP99Px;
            s.errMeanPx += f->errMeanPx;
            s.psnrDb += f->psnrDb;
            s.errP999Px += f->errP999Px;
            s.errAboveFloorPx = std::max(s.errAboveFloorPx, f->errMaxPx - f->floorMaxPx);
            covered += f->coveredPixels;
            s.artefactPixels += f->artefactPixels;
            s.holes += f->holes;
            s.silhouettePx = std::max(s.silhouettePx, f->silhouettePx);
            s.coverageDiffPixels += f->coverageMissing + f->coverageExtra;
            s.searched = s.searched || f->searched;
            s.errDataMaxPx = std::max(s.errDataMaxPx, f->errDataMaxPx);
            s.errSurfaceMaxPx = std::max(s.errSurfaceMaxPx, f->errSurfaceMaxPx);
            frames.push_back(*f);
        }
        const double n = double(g.size());
        s.triangles /= n, s.gpuMs /= n, s.cpuMs /= n, s.wallMs /= n, s.errP99Px /= n, s.errMeanPx /= n, s.psnrDb /= n;
        s.errP999Px /= n, s.coverageDiffPixels /= n;
        s.trianglesPerCoveredPixel = covered > 0.0 ? s.triangles / (covered / n) : 0.0;
        s.meetsTarget = meetsTarget(frames, run.targetPx, run.aboveFloor);
        out.push_back(s);
    }
    return out;
}

std::optional<Summary> headline(const std::vector<Summary>& summaries, terrain::LodPolicy policy) {
    std::optional<Summary> best;
    for (const Summary& s : summaries)
        if (s.policy == policy && s.meetsTarget && (!best || s.triangles < best->triangles)) best = s;
    return best;
}

core::Status writeReport(const fs::path& dir, const std::vector<HeightmapRun>& runs, const ReportInfo& info) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return core::makeError(core::ErrorCode::OutputFailed, "cannot create '" + dir.string() + "': " + ec.message());
    if (auto s = writeText(dir / "results.csv", csv(runs)); !s) return s;

    nlohmann::json json;
    json["device"] = info.device;
    json["command"] = info.command;
    json["frames"] = info.config.frames;
    json["size"] = std::to_string(info.config.width) + "x" + std::to_string(info.config.height);
    json["spacing"] = std::string(terrain::spacingName(info.config.spacing));
    json["error_reference"] = std::string(terrain::errorReferenceName(info.config.errorReference));
    std::string md = "# Tessera LOD benchmark\n\nDevice: " + info.device + "  \nCommand: `" + info.command + "`  \n" +
                     std::to_string(info.config.frames) + " frames per configuration at " + json["size"].get<std::string>() +
                     ", spacing " + json["spacing"].get<std::string>() + ", " + std::to_string(info.config.warmup) +
                     " warm-up frames each.\n\n";
    md += "Error: at every covered pixel, the pixel distance between the projections of the drawn point and the "
          "reference point at the same x, z, through the drawing camera; the reference is " +
          std::string(terrain::errorReferenceMeaning(info.config.errorReference)) + " (`" +
          std::string(terrain::errorReferenceName(info.config.errorReference)) +
          "`), and error-bounded LOD's knob counts against it too. The max against each reference is in results.csv "
          "(err_data_max_px, err_surface_max_px). A "
          "pixel whose world point does not project back into its own pixel (beyond " +
          num(render::kReprojectionTolerancePx, 2) +
          " px) is an artefact: counted, reported apart, and left out of the statistics. Max over the flight; p99.9, "
          "p99 and mean averaged over frames. Coverage: against the reference of the same camera (each run names it); "
          "holes are missing pixels enclosed by the surface, the silhouette error is the thickness of the band where "
          "coverage differs. PSNR: the shaded frame against the reference.\n\n" +
          timingNote(info.device);

    for (const HeightmapRun& run : runs) {
        const auto summaries = summarize(run);
        const std::string target = num(run.targetPx, 2) + " px" + (run.aboveFloor ? " above the floor" : "");
        const std::string sizes = run.patchLevels > 1 ? ", in a tree of " + std::to_string(run.patchLevels) + " sizes up to " +
                                                            std::to_string(run.patchTexels << (run.patchLevels - 1))
                                                      : "";
        md += "## " + run.name + "\n\nFlight: " + run.flight + ". " + std::to_string(run.patches) + " base patches of " +
              std::to_string(run.patchTexels) + " texels" + sizes + (run.errorTables ? "; error tables" : "; patch bounds") +
              " built in " + num(run.boundsBuildMs, 1) + " ms, holding " + megabytes(run.boundsBytes) +
              (run.boundsPeakBytes >= 0 ? ", at most " + megabytes(run.boundsPeakBytes) + " while built" : "") + " (the map: " +
              megabytes(run.mapBytes) + ")" +
              (run.fetched ? "; read from a server in " + num(run.fetched->waitMs, 0) + " ms: " +
                                 (run.fetched->traffic ? std::to_string(run.fetched->traffic->requests) + " requests, " +
                                                             megabytes(run.fetched->traffic->bytes)
                                                       : std::string(raster::Fetched::kNotCounted)) +
                                 (run.fetched->cache ? "; " + raster::describe(*run.fetched->cache) : "")
                           : "") +
              (run.heightTiles.tiled() ? "; heights past the texture limit in " + std::to_string(run.heightTiles.count.x) + " x " +
                                             std::to_string(run.heightTiles.count.y) + " tiles of " + std::to_string(run.heightTiles.side.x) +
                                             " x " + std::to_string(run.heightTiles.side.y) + " texels"
                                       : "") +
              ". Reference: " +
              (run.reference.perTexel ? std::string("one segment per texel")
                                      : "error-bounded at " + num(run.reference.knob, 2) + " px (one segment per texel would be " +
                                            std::to_string(run.reference.perTexelTriangles) + " triangles)") +
              ", " + num(run.reference.meanTriangles, 0) + " triangles a frame. Floor (the reference's own max error): " +
              num(run.floorMaxPx, 3) + " px" +
              (run.aboveFloor ? ", above the target, so each policy is asked for the target above each frame's floor"
                              : "") +
              ".\n\n";
        json["runs"][run.name] = {{"flight", run.flight}, {"patch_texels", run.patchTexels}, {"patch_levels", run.patchLevels},
                                  {"reference", {{"policy", policyName(run.reference.policy)},
                                                 {"knob", run.reference.knob},
                                                 {"per_texel_triangles", run.reference.perTexelTriangles},
                                                 {"mean_triangles", run.reference.meanTriangles}}},
                                  {"floor_max_px", run.floorMaxPx}, {"target_px", run.targetPx},
                                  {"above_floor", run.aboveFloor}, {"bounds_build_ms", run.boundsBuildMs},
                                  {"bounds_bytes", run.boundsBytes},
                                  {"bounds_peak_bytes", run.boundsPeakBytes < 0 ? nlohmann::json() : nlohmann::json(run.boundsPeakBytes)},
                                  {"map_bytes", run.mapBytes},
                                  {"network", run.fetched ? fetchedJson(*run.fetched) : nlohmann::json()},
                                  {"height_tiles", run.heightTiles.tiled() ? nlohmann::json{{"side", {run.heightTiles.side.x, run.heightTiles.side.y}},
                                                                                            {"count", {run.heightTiles.count.x, run.heightTiles.count.y}}}
                                                                           : nlohmann::json()},
                                  {"rtin", {{"nearest_approach_m", run.nearestApproachM},
                                            {"world_error_m", run.rtinErrorM},
                                            {"grid", run.rtinGrid},
                                            {"triangles", run.rtinTriangles ? nlohmann::json(run.rtinTriangles) : nlohmann::json()},
                                            {"build_ms", run.rtinBuildMs}}}};

        // Headline.
        md += "### Headline: the fewest triangles at a measured " + target + " over the whole flight\n\n";
        const std::string rtinWhat = "the best static mesh for the same guarantee, built for " + num(run.rtinErrorM, 2) +
                                     " m, what " + num(run.targetPx, 2) + " px means at the flight's nearest approach, " +
                                     num(run.nearestApproachM, 0) + " m";
        md += "Each policy's knob found by bisection to within 2% in triangles. RTIN (" + rtinWhat + "): " +
              (run.rtinTriangles ? std::to_string(run.rtinTriangles) + " triangles"
                                 : "not built, its " + std::to_string(run.rtinGrid) + "^2 grid is past the largest, " +
                                       std::to_string(terrain::kMaxRtinGrid) + "^2") +
              ".\n\n";
        md += "| policy | knob | triangles | triangles / covered px | GPU ms | wall ms | max err px | p99.9 px | above floor px "
              "| artefact px | holes | silhouette px | triangles / cheapest other | triangles / distance | triangles / RTIN |\n";
        md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        const auto distance = headline(summaries, terrain::LodPolicy::Distance);
        for (terrain::LodPolicy p : kPolicies) {
            const auto h = headline(summaries, p);
            std::optional<Summary> other;
            for (terrain::LodPolicy q : kPolicies)
                if (q != p)
                    if (const auto o = headline(summaries, q); o && (!other || o->triangles < other->triangles)) other = o;
            json["headline"][run.name][policyName(p)] =
                h ? nlohmann::json{{"knob", h->knob}, {"triangles", h->triangles}, {"gpu_ms", h->gpuMs},
                                   {"err_max_px", h->errMaxPx}, {"wall_ms", h->wallMs},
                                   {"triangles_per_covered_pixel", h->trianglesPerCoveredPixel},
                                   {"err_p999_px", h->errP999Px}, {"err_above_floor_px", h->errAboveFloorPx},
                                   {"searched", h->searched},
                                   {"vs_cheapest_other", other ? nlohmann::json(h->triangles / other->triangles) : nlohmann::json()},
                                   {"vs_rtin", run.rtinTriangles ? nlohmann::json(h->triangles / double(run.rtinTriangles)) : nlohmann::json()}}
                  : nlohmann::json();
            if (!h) {
                md += "| " + policyName(p) + " | no knob meets " + target + " | | | | | | | | | | | | | |\n";
                continue;
            }
            md += "| " + policyName(p) + " | " + num(h->knob, 3) + (h->searched ? " (searched)" : "") + " | " +
                  num(h->triangles, 0) + " | " + num(h->trianglesPerCoveredPixel, 3) + " | " + num(h->gpuMs, 3) + " | " +
                  num(h->wallMs, 1) + " | " + num(h->errMaxPx, 3) + " | " + num(h->errP999Px, 3) + " | " +
                  num(h->errAboveFloorPx, 3) + " | " + std::to_string(h->artefactPixels) + " | " +
                  std::to_string(h->holes) + " | " + std::to_string(h->silhouettePx) + " | " +
                  (other ? num(h->triangles / other->triangles, 3) : "-") + " | " +
                  (distance ? num(h->triangles / distance->triangles, 3) : "-") + " | " +
                  (run.rtinTriangles ? num(h->triangles / double(run.rtinTriangles), 3) : "-") + " |\n";
        }
        md += "\n### Every configuration\n\n| policy | knob | triangles | culled | GPU ms | CPU ms | wall ms | max err px "
              "| p99.9 px | p99 px | mean px | above floor px | artefact px | coverage diff px | holes | silhouette px | PSNR dB "
              "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::map<std::pair<int, float>, double> culled;
        for (const FrameRecord& f : run.frames) culled[{static_cast<int>(f.policy), f.knob}] += f.patchesCulled;
        for (const Summary& s : summaries) {
            json["summary"][run.name][policyName(s.policy)].push_back(summaryJson(s));
            md += "| " + policyName(s.policy) + " | " + num(s.knob, 3) + (s.searched ? " (s)" : "") + " | " +
                  num(s.triangles, 0) + " | " + num(culled[{static_cast<int>(s.policy), s.knob}] / info.config.frames, 1) +
                  " | " + num(s.gpuMs, 3) + " | " + num(s.cpuMs, 3) + " | " + num(s.wallMs, 1) + " | " +
                  num(s.errMaxPx, 3) + " | " + num(s.errP999Px, 3) + " | " + num(s.errP99Px, 3) + " | " +
                  num(s.errMeanPx, 3) + " | " + num(s.errAboveFloorPx, 3) + " | " + std::to_string(s.artefactPixels) +
                  " | " + num(s.coverageDiffPixels, 1) + " | " + std::to_string(s.holes) + " | " +
                  std::to_string(s.silhouettePx) + " | " + num(s.psnrDb, 2) + " |\n";
            if (s.policy == terrain::LodPolicy::ErrorBounded && s.errAboveFloorPx > s.knob)
                md += "\n*error-bounded at " + num(s.knob, 3) + " px: exceeded in some frame even allowing for the "
                      "floor*\n";
        }
        md += "\n(s): a knob the search tried.\n\n";
        if (!run.effectCosts.empty()) {
            md += "### Effect costs\n\nEach effect against the same flight without it, at " + policyName(run.effectPolicy) +
                  " " + num(run.effectKnob, 3) + " with the frames' own effects (one among them: against them without "
                  "it): the frames drawn "
                  "alternately without and with it, timed as above (wall until glFinish, GPU query), so the "
                  "differences include the control and evaluation stages on drivers that run them inside the draw "
                  "call. Memory: the buffers and targets its frame plan adds. Particles: each frame with them runs one "
                  "simulation step (a compute dispatch) and draws them all; their cost per million is the wall cost "
                  "divided by their count in millions.\n\n| effect | wall ms without | wall ms with | "
                  "wall ms cost | GPU ms cost | memory bytes | wall ms per million particles |\n|---|---|---|---|---|---|---|\n";
            for (const EffectCost& e : run.effectCosts) {
                md += "| " + e.name + " | " + num(e.wallMsWithout, 2) + " | " + num(e.wallMsWith, 2) + " | " +
                      num(e.wallMsWith - e.wallMsWithout, 2) + " | " + num(e.gpuMsWith - e.gpuMsWithout, 3) + " | " +
                      std::to_string(e.bytes) + " | " +
                      (e.particles > 0 ? num((e.wallMsWith - e.wallMsWithout) / (double(e.particles) / 1e6), 2) : std::string()) +
                      " |\n";
                nlohmann::json row = {{"name", e.name}, {"policy", policyName(run.effectPolicy)}, {"knob", run.effectKnob},
                                      {"wall_ms_without", e.wallMsWithout}, {"wall_ms_with", e.wallMsWith},
                                      {"wall_ms_cost", e.wallMsWith - e.wallMsWithout}, {"gpu_ms_without", e.gpuMsWithout},
                                      {"gpu_ms_with", e.gpuMsWith}, {"gpu_ms_cost", e.gpuMsWith - e.gpuMsWithout}, {"bytes", e.bytes}};
                if (e.particles > 0) {
                    row["particles"] = e.particles;
                    row["wall_ms_per_million_particles"] = (e.wallMsWith - e.wallMsWithout) / (double(e.particles) / 1e6);
                }
                json["runs"][run.name]["effects"].push_back(row);
            }
            md += "\n";
        }

        // Plot data: one block per policy (gnuplot's index), columns knob, triangles, gpu, cpu, wall,
        // err; in order of triangles, so the sweep's and the search's knobs draw one curve.
        std::string data;
        std::vector<terrain::LodPolicy> plotted;
        auto byTriangles = summaries;
        std::stable_sort(byTriangles.begin(), byTriangles.end(),
                         [](const Summary& a, const Summary& b) { return a.triangles < b.triangles; });
        for (terrain::LodPolicy p : kPolicies) {
            std::string block;
            for (const Summary& s : byTriangles)
                if (s.policy == p)
                    block += num(s.knob, 4) + " " + num(s.triangles, 0) + " " + num(s.gpuMs, 5) + " " + num(s.cpuMs, 5) +
                             " " + num(s.wallMs, 3) + " " + num(std::max(s.errMaxPx, 1e-4), 5) + "\n";
            if (block.empty()) continue;
            data += block + "\n\n";
            plotted.push_back(p);
        }
        const std::string stem = run.name;
        if (auto s = writeText(dir / (stem + "_plot.dat"), data); !s) return s;
        const std::string time = plotScript(stem + "_plot.dat", stem + "_accuracy_vs_time.png", "5",
                                            "mean frame time until glFinish (ms, " + info.device + ")", true, plotted,
                                            run.name + ": accuracy against time");
        const std::string tris = plotScript(stem + "_plot.dat", stem + "_accuracy_vs_triangles.png", "2",
                                            "mean triangles per frame", true, plotted,
                                            run.name + ": accuracy against triangles");
        if (auto s = writeText(dir / (stem + "_plots.gnuplot"), time + tris); !s) return s;
        const int gnuplotStatus = runGnuplot(dir, stem + "_plots.gnuplot");
        if (gnuplotStatus > 0)
            return core::makeError(core::ErrorCode::OutputFailed, "gnuplot failed (exit " + std::to_string(gnuplotStatus) +
                                                                      ") on " + (dir / (stem + "_plots.gnuplot")).string());
        if (gnuplotStatus == 0) {
            md += "\n![accuracy against time](" + stem + "_accuracy_vs_time.png)\n![accuracy against triangles](" + stem +
                  "_accuracy_vs_triangles.png)\n";
        } else {
            md += "\n(gnuplot is not installed: run `gnuplot " + stem + "_plots.gnuplot` here for the plots.)\n";
        }
        if (!run.popping.empty()) {
            md += "\n### Popping\n\nThe largest frame-to-frame jump of the surface caused by the levels changing (distance "
                  "LOD, knob 256, a slow flight: 1/600 of it per frame; each frame drawn with the previous frame's "
                  "levels and its own):\n\n| spacing | frames | largest jump px | mean per frame px |\n|---|---|---|---|\n";
            for (const PoppingResult& p : run.popping) {
                const std::string spacing(terrain::spacingName(p.spacing));
                json["popping"][run.name][spacing] = {{"max_px", p.maxPx}, {"mean_px", p.meanPx}, {"frames", p.frames}};
                md += "| " + spacing + " | " + std::to_string(p.frames) + " | " + num(p.maxPx, 3) + " | " + num(p.meanPx, 3) + " |\n";
            }
        }
        md += "\nWireframe frames (first frame of the flight, each policy at its headline knob): ";
        for (const WireframeFrame& w : run.wireframes) {
            const std::string png = stem + "_wireframe_" + policyName(w.policy) + ".png";
            if (auto s = render::writeRgba8(dir / png, w.image); !s) return s;
            md += "[" + policyName(w.policy) + "](" + png + ") ";
        }
        md += "\n\n";
    }
    if (auto s = writeText(dir / "results.json", json.dump(2) + "\n"); !s) return s;
    return writeText(dir / "report.md", md);
}

}  // namespace tessera::bench
