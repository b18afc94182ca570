// Shared option parsing.
#include "tessera/CommandOptions.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "engine/render/FrameTimeBudget.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::cli {
namespace {

bool parseDouble(const std::string& s, double& out) {
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, out);
    return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts(1);
    for (char c : text) {
        if (c == separator) parts.emplace_back();
        else parts.back() += c;
    }
    return parts;
}

}  // namespace

void addAccessOptions(CLI::App& app, raster::AccessPolicy& policy) {
    app.add_flag("--allow-network", policy.network,
                 "let maps be read from servers: http(s) URLs (a COG by range requests), GDAL connection strings and "
                 "service descriptions (GDAL_WMS XML), and VRT sources on servers");
    app.add_flag("--allow-outside-files", policy.outsideFiles,
                 "let a map read files outside its own folder: a VRT's raw bands (any file's bytes as heights) and sources");
    app.add_option("--network-timeout", policy.timeoutSeconds, "seconds one network request may take, connecting included")
        ->check(CLI::Range(0.1, 3600.0))
        ->capture_default_str();
    policy.cache.folder = raster::defaultCacheFolder();
    app.add_option("--cache", policy.cache.folder, "folder where blocks read from servers are kept between runs")
        ->capture_default_str();
    app.add_option_function<std::int64_t>(
           "--cache-size", [&policy](const std::int64_t& mib) { policy.cache.maxBytes = mib << 20; },
           "MiB the cache folder may hold, least recently read entries going first (0: no cache)")
        ->check(CLI::Range(std::int64_t(0), std::int64_t(1) << 24))
        ->default_str(std::to_string(policy.cache.maxBytes >> 20));
    app.add_option("--cache-max-age", policy.cache.maxAgeHours,
                   "hours an entry lasts where its server cannot say whether it changed (the tiles behind a service "
                   "description); entries of a server that validates them (ETag, Last-Modified) last until it changes")
        ->check(CLI::Range(0.0, 1e6))
        ->capture_default_str();
}

void addTerrainOptions(CLI::App& app, TerrainOptions& o) {
    app.add_option("--heightmap", o.heightmap,
                   "heightmap: any raster GDAL reads (GeoTIFF, SRTM .hgt, PNG, VRT, ...) or OpenEXR; with --allow-network "
                   "also an http(s) URL, a GDAL connection string or a GDAL_WMS service description")
        ->required();
    app.add_option("--imagery", o.imagery,
                   "an 8-bit RGB (or grey) image draped over the map as its colour: a file, or with --allow-network a URL or "
                   "service description; placed by both georeferencings (reprojected where the CRSs differ), else stretched "
                   "over the map");
    addHeightScaleOptions(app, o);
    app.add_option("--patch-texels", o.patchTexels, kPatchTexelsHelp)->check(CLI::Range(0, 4096))->capture_default_str();
    app.add_option("--patch-levels", o.patchLevels,
                   "patch sizes from --patch-texels up, doubling, chosen per frame by the LOD policy (0: as many as fit)")
        ->check(CLI::Range(0, terrain::kMaxPatchLevels))
        ->capture_default_str();
    addErrorReferenceOption(app, o.errorReference);
}

void addErrorReferenceOption(CLI::App& app, std::string& reference) {
    std::string help = "what error-bounded LOD's knob and the measured error count against:";
    for (terrain::ErrorReference r : terrain::kErrorReferences)
        help += std::string(" ") + std::string(terrain::errorReferenceName(r)) + " (" + std::string(terrain::errorReferenceMeaning(r)) + ")";
    app.add_option("--error-reference", reference, help)
        ->check([](const std::string& s) {
            return terrain::parseErrorReference(s) ? std::string() : "'" + s + "' is not " + terrain::errorReferenceNames();
        })
        ->capture_default_str();
}

void addKnobOptions(CLI::App& app, std::optional<float>& knob, std::int64_t& triangleBudget) {
    std::string help = "the policy's knob (default):";
    for (terrain::LodPolicy p : terrain::kLodPolicies) {
        char text[96];
        std::snprintf(text, sizeof text, " %s: %s (%g)", std::string(terrain::lodPolicyName(p)).c_str(),
                      std::string(terrain::lodKnobName(p)).c_str(), double(terrain::knobRange(p).byDefault));
        help += text;
    }
    app.add_option("--knob", knob, help);
    addTriangleBudgetOption(app, triangleBudget, "frame");
}

void addTriangleBudgetOption(CLI::App& app, std::int64_t& triangleBudget, const std::string& frames) {
    app.add_option("--triangle-budget", triangleBudget,
                   "every " + frames + " at most N triangles, exactly: the knob is coarsened until the frame fits (0: none)")
        ->check(CLI::Range(std::int64_t(0), std::int64_t(1) << 40))
        ->capture_default_str();
}

void addFrameBudgetOption(CLI::App& app, double& frameBudgetMs, const std::string& frames) {
    app.add_option("--frame-budget-ms", frameBudgetMs,
                   "hold each " + frames + " to T ms (wall, glFinish'd) by a triangle budget from the last frames' times (0: none)")
        ->check(CLI::Range(0.0, render::FrameTimeBudget::kMostTargetMs));
}

nlohmann::json lodOutcomeJson(const render::FrameStats& s, const render::TerrainSettings& settings) {
    const bool bounded = settings.key.policy == terrain::LodPolicy::ErrorBounded;
    nlohmann::json j{{"knob", s.knob},
                     {"error_bound_px", bounded ? nlohmann::json(s.knob) : nlohmann::json()},
                     {"binding", terrain::bindingName(s.binding)}};
    if (settings.triangleBudget > 0) {
        j["triangle_budget"] = settings.triangleBudget;
        j["budget_probes"] = s.budgetProbes;
        j["budget_search_ms"] = s.budgetMs;
    }
    return j;
}

std::optional<core::Error> budgetUnmet(const render::FrameStats& s, const render::TerrainSettings& settings) {
    if (s.binding != terrain::Binding::Floor) return std::nullopt;
    return core::Error{core::ErrorCode::InvalidValue,
                       "triangle budget " + std::to_string(settings.triangleBudget) + " is below this frame's least: " +
                           std::to_string(s.predictedGiven.value_or(0)) + " triangles at the coarsest " +
                           std::string(terrain::lodPolicyName(settings.key.policy)) + " knob"};
}

core::Status writeJson(const std::string& path, const nlohmann::json& json) {
    std::ofstream file(path);
    file << json.dump(2) << "\n";
    if (!file) return core::makeError(core::ErrorCode::OutputFailed, "cannot write '" + path + "'");
    std::printf("wrote %s\n", path.c_str());
    return core::Ok{};
}

terrain::ErrorReference errorReferenceOf(const std::string& name) { return terrain::parseErrorReference(name).value_or(terrain::ErrorReference::Data); }

void addHeightScaleOptions(CLI::App& app, TerrainOptions& o) {
    app.add_option("--height-scale", o.heightScale, "metres per stored unit")->capture_default_str();
    app.add_option("--height-offset", o.heightOffset, "metres added after scaling")->capture_default_str();
    app.add_option("--texel-size", o.texelSize,
                   "metres between texels, S or EAST,SOUTH (default: from the file's georeferencing, else 1)")
        ->expected(1, 2)
        ->delimiter(',')
        ->check([](const std::string& s) {
            double v = 0.0;
            return parseDouble(s, v) && v > 0.0 ? std::string() : "'" + s + "' is not a positive finite number of metres";
        });
    app.add_option("--encoding", o.encoding, "colour-encoded elevation: " + raster::encodingNames())
        ->check([](const std::string& s) {
            return raster::parseEncoding(s) ? std::string() : "'" + s + "' is not " + raster::encodingNames();
        })
        ->capture_default_str();
    app.add_flag("--fill-voids", o.fillVoids, "fill no-data and NaN samples from the voids' rims instead of refusing the map");
}

terrain::HeightmapOptions heightmapOptions(const TerrainOptions& o, int maxSide) {
    terrain::HeightmapOptions h;
    h.heightScale = o.heightScale;
    h.heightOffset = o.heightOffset;
    if (!o.texelSize.empty()) h.texelSize = glm::dvec2(o.texelSize.front(), o.texelSize.back());
    h.maxSize = maxSide;
    h.encoding = raster::parseEncoding(o.encoding).value_or(raster::Encoding::None);
    h.fillVoids = o.fillVoids;
    return h;
}

void setSceneTerrain(const TerrainOptions& o, scene::Scene& sc) {
    sc.heightmap = o.heightmap;
    sc.imagery = o.imagery;
    sc.heightmapOptions = heightmapOptions(o, 16384);
    sc.patchTexels = o.patchTexels;
    sc.patchLevels = o.patchLevels;
    sc.errorReference = errorReferenceOf(o.errorReference);
}

core::Result<terrain::Heightmap> loadHeightmap(const std::filesystem::path& path, const terrain::HeightmapOptions& options) {
    auto map = terrain::Heightmap::load(path, options);
    if (!map) return map;
    for (const auto& w : map.value().warnings()) std::fprintf(stderr, "tessera: warning: %s\n", w.c_str());
    std::fprintf(stderr, "tessera: %s\n", map.value().describe().c_str());
    return map;
}

core::Result<terrain::Heightmap> loadSceneHeightmap(const scene::Scene& sc, int maxSide, std::int64_t memoryBudget) {
    terrain::HeightmapOptions options = sc.heightmapOptions;
    options.maxSize = maxSide;
    options.memoryBudget = memoryBudget;
    auto map = loadHeightmap(sc.heightmap, options);
    if (!map && !sc.source.empty()) return core::Error{map.error().code, "scene '" + sc.source + "': " + map.error().message};
    return map;
}

core::Result<terrain::Terrain> createSceneTerrain(const scene::Scene& sc, const terrain::Heightmap& map, const gl::ContextInfo& info) {
    int texels = sc.patchTexels;
    if (texels == 0) {
        texels = render::fittedPatchTexels(map.width(), map.height(), sc.patchLevels, info.maxTessLevel, info.maxTextureBufferTexels);
        if (texels != terrain::kDefaultPatchTexels)
            std::fprintf(stderr, "tessera: patches of %d texels: in smaller ones this %dx%d map's error tables would pass %lld MiB "
                                 "or GL_MAX_TEXTURE_BUFFER_SIZE (--patch-texels sets the side)\n",
                         texels, map.width(), map.height(), static_cast<long long>(render::kErrorTableBudget >> 20));
    }
    return terrain::Terrain::create(map, texels, sc.patchLevels, info.maxTessLevel, sc.errorReference);
}

core::Result<std::optional<raster::Imagery>> loadSceneImagery(const scene::Scene& sc, const terrain::Heightmap& map,
                                                              const gl::ContextInfo& info) {
    if (sc.imagery.empty()) return std::optional<raster::Imagery>{};
    auto imagery = raster::loadImagery(sc.imagery.string(), {map.width(), map.height(), map.geo(), std::min(info.maxTextureSize, 8192)});
    if (!imagery)
        return sc.source.empty() ? imagery.error() : core::Error{imagery.error().code, "scene '" + sc.source + "': " + imagery.error().message};
    for (const auto& w : imagery.value().warnings) std::fprintf(stderr, "tessera: warning: %s\n", w.c_str());
    const auto& c = imagery.value().cache;
    std::fprintf(stderr, "tessera: imagery '%s': %dx%d, %s%s\n", sc.imagery.c_str(), imagery.value().width, imagery.value().height,
                 imagery.value().alignment.c_str(), c ? (c->hits ? "; from the block cache" : "; fetched into the block cache") : "");
    return std::optional<raster::Imagery>(std::move(imagery).value());
}

void addTextureLimitOption(CLI::App& app, int& limit) {
    app.add_option("--texture-limit", limit, "tile the heights past N texels a side instead of GL_MAX_TEXTURE_SIZE (tests the tiled path)")
        ->check(CLI::Range(2, 1 << 20));
}

void addHeightBudgetOption(CLI::App& app, double& megabytes) {
    app.add_option("--height-budget", megabytes,
                   "keep at most N MB of the map's own heights on the GPU, in tiles resident by view (a patch tree with a "
                   "pyramid), and in memory: a larger map is read by blocks into a scratch file in $TMPDIR and mapped")
        ->check(CLI::Range(0.001, 1048576.0));
}

std::int64_t budgetBytes(double megabytes) { return std::int64_t(megabytes * double(1 << 20)); }

void describeResidency(const render::TerrainRenderer& renderer) {
    const render::HeightResidency* r = renderer.residency();
    if (!r) return;
    const int side = r->tiles().side.x;
    std::fprintf(stderr,
                 "tessera: heights resident by view: %d of the map's %d tiles of %d^2 texels (%lld bytes) under the height "
                 "budget, beside the height pyramid's %lld bytes, which stays whole\n",
                 r->slots(), r->tiles().layers(), side, static_cast<long long>(r->bytes()),
                 static_cast<long long>(renderer.pyramid().present() ? renderer.pyramid().bytes() : 0));
}

core::Result<glm::dvec3> parseVec3(const std::string& option, const std::string& text) {
    const auto parts = split(text, ',');
    glm::dvec3 v;
    if (parts.size() == 3 && parseDouble(parts[0], v.x) && parseDouble(parts[1], v.y) && parseDouble(parts[2], v.z))
        return v;
    return core::makeError(core::ErrorCode::InvalidValue,
                           option + " '" + text + "' is not three finite numbers X,Y,Z");
}

core::Result<std::pair<int, int>> parseSize(const std::string& option, const std::string& text) {
    const auto parts = split(text, 'x');
    double w = 0, h = 0;
    if (parts.size() == 2 && parseDouble(parts[0], w) && parseDouble(parts[1], h) && w >= 1 && h >= 1 &&
        w == std::floor(w) && h == std::floor(h) && w <= 1 << 15 && h <= 1 << 15)
        return std::pair<int, int>(static_cast<int>(w), static_cast<int>(h));
    return core::makeError(core::ErrorCode::InvalidValue,
                           option + " '" + text + "' is not WIDTHxHEIGHT in whole pixels from 1 to 32768");
}

namespace {
std::string gCommandLine;
}

void setCommandLine(int argc, char** argv) {
    gCommandLine.clear();
    for (int i = 0; i < argc; ++i) gCommandLine += (i ? " " : "") + std::string(i ? argv[i] : "tessera");
}

const std::string& commandLine() { return gCommandLine; }

int report(const core::Error& error) {
    // The code's name first (as sokol's logs do): what tests and scripts match, whatever a
    // library's own words after it say.
    std::fprintf(stderr, "tessera: error [%s]: %s\n", std::string(core::errorName(error.code)).c_str(),
                 error.message.c_str());
    return core::exitStatus(error.code);
}

}  // namespace tessera::cli
