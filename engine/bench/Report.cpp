// Report files. Plots are drawn by gnuplot (Debian's gnuplot-nox) from data files written here;
// gnuplot is started without a shell, so no path or name is ever parsed as a command.
#include "engine/bench/Report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <fstream>
#include <map>
#include <sstream>

#include <spawn.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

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

std::string policyName(terrain::LodPolicy p) { return std::string(terrain::lodPolicyName(p)); }

nlohmann::json summaryJson(const Summary& s) {
    return {{"knob", s.knob}, {"triangles", s.triangles}, {"gpu_ms", s.gpuMs}, {"cpu_ms", s.cpuMs},
            {"wall_ms", s.wallMs}, {"err_max_px", s.errMaxPx}, {"err_p99_px", s.errP99Px},
            {"err_mean_px", s.errMeanPx}, {"psnr_db", std::isinf(s.psnrDb) ? nlohmann::json("inf") : nlohmann::json(s.psnrDb)}};
}

std::string csv(const std::vector<HeightmapRun>& runs) {
    std::string out = "heightmap,policy,knob,frame,triangles,patches_culled,gpu_ms,cpu_ms,err_max_px,err_p99_px,"
                      "err_mean_px,psnr_db\n";
    for (const auto& run : runs)
        for (const FrameRecord& f : run.frames)
            out += f.heightmap + "," + policyName(f.policy) + "," + num(f.knob, 4) + "," + std::to_string(f.frame) + "," +
                   std::to_string(f.triangles) + "," + std::to_string(f.patchesCulled) + "," + num(f.gpuMs, 4) + "," +
                   num(f.cpuMs, 4) + "," + num(f.errMaxPx, 4) + "," + num(f.errP99Px, 4) + "," + num(f.errMeanPx, 4) +
                   "," + num(f.psnrDb, 3) + "\n";
    return out;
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
        for (const FrameRecord* f : g) {
            s.triangles += double(f->triangles);
            s.gpuMs += f->gpuMs;
            s.cpuMs += f->cpuMs;
            s.wallMs += f->wallMs;
            s.errMaxPx = std::max(s.errMaxPx, f->errMaxPx);
            s.errP99Px += f->errP99Px;
            s.errMeanPx += f->errMeanPx;
            s.psnrDb += f->psnrDb;
        }
        const double n = double(g.size());
        s.triangles /= n, s.gpuMs /= n, s.cpuMs /= n, s.wallMs /= n, s.errP99Px /= n, s.errMeanPx /= n, s.psnrDb /= n;
        out.push_back(s);
    }
    return out;
}

std::optional<Summary> headline(const std::vector<Summary>& summaries, terrain::LodPolicy policy, double maxErrorPx) {
    std::optional<Summary> best;
    for (const Summary& s : summaries)
        if (s.policy == policy && s.errMaxPx <= maxErrorPx && (!best || s.triangles < best->triangles)) best = s;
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
    std::string md = "# Tessera LOD benchmark\n\nDevice: " + info.device + "  \nCommand: `" + info.command + "`  \n" +
                     std::to_string(info.config.frames) + " frames per configuration at " + json["size"].get<std::string>() +
                     ", spacing " + json["spacing"].get<std::string>() + ", " + std::to_string(info.config.warmup) +
                     " warm-up frames each.\n\n";
    md += "Error: the vertical distance between the rendered surface and the bilinear full-resolution heightfield, "
          "projected to pixels at the point's distance (max over the flight; p99 and mean averaged over frames). "
          "PSNR: the shaded frame against the full-resolution reference with the same camera. "
          "`gpu_ms` is GL_TIME_ELAPSED; on llvmpipe it does not include the deferred rasterization, so `wall ms` "
          "(until glFinish returns) is also given.\n\n";

    for (const HeightmapRun& run : runs) {
        const auto summaries = summarize(run);
        md += "## " + run.name + "\n\n" + std::to_string(run.patches) + " patches; error tables built in " +
              num(run.boundsBuildMs, 1) + " ms. Full-resolution floor (the reference's own max error): " +
              num(run.floorMaxPx, 3) + " px.\n\n";

        // Headline.
        md += "### Headline: max error at most 1 px over the whole flight\n\n";
        md += "| policy | knob | triangles | GPU ms | wall ms | max err px | triangles / uniform | triangles / distance |\n";
        md += "|---|---|---|---|---|---|---|---|\n";
        const auto uniform = headline(summaries, terrain::LodPolicy::Uniform);
        const auto distance = headline(summaries, terrain::LodPolicy::Distance);
        for (terrain::LodPolicy p : kPolicies) {
            const auto h = headline(summaries, p);
            json["headline"][run.name][policyName(p)] =
                h ? nlohmann::json{{"knob", h->knob}, {"triangles", h->triangles}, {"gpu_ms", h->gpuMs},
                                   {"err_max_px", h->errMaxPx}}
                  : nlohmann::json();
            if (!h) {
                md += "| " + policyName(p) + " | no knob in the sweep meets 1 px | | | | | | |\n";
                continue;
            }
            md += "| " + policyName(p) + " | " + num(h->knob, 2) + " | " + num(h->triangles, 0) + " | " + num(h->gpuMs, 3) +
                  " | " + num(h->wallMs, 1) + " | " + num(h->errMaxPx, 3) + " | " +
                  (uniform ? num(h->triangles / uniform->triangles, 3) : "-") + " | " +
                  (distance ? num(h->triangles / distance->triangles, 3) : "-") + " |\n";
        }
        md += "\n### Every configuration\n\n| policy | knob | triangles | culled | GPU ms | CPU ms | wall ms | max err px "
              "| p99 px | mean px | PSNR dB |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::map<std::pair<int, float>, double> culled;
        for (const FrameRecord& f : run.frames) culled[{static_cast<int>(f.policy), f.knob}] += f.patchesCulled;
        for (const Summary& s : summaries) {
            json["summary"][run.name][policyName(s.policy)].push_back(summaryJson(s));
            md += "| " + policyName(s.policy) + " | " + num(s.knob, 2) + " | " + num(s.triangles, 0) + " | " +
                  num(culled[{static_cast<int>(s.policy), s.knob}] / info.config.frames, 1) + " | " + num(s.gpuMs, 3) +
                  " | " + num(s.cpuMs, 3) + " | " + num(s.wallMs, 1) + " | " + num(s.errMaxPx, 3) + " | " +
                  num(s.errP99Px, 3) + " | " + num(s.errMeanPx, 3) + " | " + num(s.psnrDb, 2) + " |\n";
            if (s.policy == terrain::LodPolicy::ErrorBounded && s.errMaxPx > s.knob + run.floorMaxPx + 0.05)
                md += "\n*error-bounded at " + num(s.knob, 2) + " px: exceeded in some frame even allowing for the "
                      "floor*\n";
        }
        for (const Summary& s : summaries)
            if (s.policy == terrain::LodPolicy::ErrorBounded && s.knob < run.floorMaxPx)
                md += "\nThe " + num(s.knob, 2) + " px target is below the full-resolution floor (" +
                      num(run.floorMaxPx, 3) + " px): it cannot be met at the maximum level.\n";

        // Plot data: one block per policy (gnuplot's index), columns knob, triangles, gpu, cpu, wall, err.
        std::string data;
        std::vector<terrain::LodPolicy> plotted;
        for (terrain::LodPolicy p : kPolicies) {
            std::string block;
            for (const Summary& s : summaries)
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
        for (terrain::LodPolicy p : kPolicies)
            if (headline(summaries, p)) md += "[" + policyName(p) + "](" + stem + "_wireframe_" + policyName(p) + ".png) ";
        md += "\n\n";
    }
    if (auto s = writeText(dir / "results.json", json.dump(2) + "\n"); !s) return s;
    return writeText(dir / "report.md", md);
}

}  // namespace tessera::bench
