// Command-line options shared by the tessera subcommands, and their parsing into engine types.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "engine/core/Result.h"
#include "engine/raster/SourceAccess.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/Scene.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::cli {

struct TerrainOptions {
    std::string heightmap;
    std::string imagery;  // --imagery: draped over the map (scene [terrain] imagery)
    double heightScale = 1.0;
    double heightOffset = 0.0;
    std::vector<double> texelSize;  // one (east = south) or two (east, south); none: from the file
    std::string encoding = "none";
    bool fillVoids = false;
    int patchTexels = scene::Scene{}.patchTexels;
    int patchLevels = scene::Scene{}.patchLevels;
    std::string errorReference = "data";
};

/// --patch-texels' text, for every command that takes it.
inline constexpr const char* kPatchTexelsHelp =
    "patch side in texels (up to 64 segments each); 0: 12, or larger where the map's error tables would "
    "pass 2 GiB or the driver's GL_MAX_TEXTURE_BUFFER_SIZE";

/// --allow-network, --allow-outside-files and --network-timeout: what reading maps may touch
/// (raster/SourceAccess.h), for every command; a scene file has no say in them.
void addAccessOptions(CLI::App& app, raster::AccessPolicy& policy);
/// --heightmap, --patch-texels, --patch-levels and the heightmap options below.
void addTerrainOptions(CLI::App& app, TerrainOptions& options);
/// --height-scale, --height-offset, --texel-size, --encoding, --fill-voids alone (for commands
/// that take several heightmaps).
void addHeightScaleOptions(CLI::App& app, TerrainOptions& options);
terrain::HeightmapOptions heightmapOptions(const TerrainOptions& options, int maxSide);
/// The options' terrain into a scene made from the command line: the heightmap and how it is
/// read, the patch tree and the error reference.
void setSceneTerrain(const TerrainOptions& options, scene::Scene& sc);
/// --error-reference: what error-bounded LOD and the measured error count against.
void addErrorReferenceOption(CLI::App& app, std::string& reference);
/// The option's reference (it was checked when parsed).
terrain::ErrorReference errorReferenceOf(const std::string& name);

/// Loads a heightmap, printing its warnings and its description (size, spacing and where the
/// spacing came from, voids filled) to standard error.
core::Result<terrain::Heightmap> loadHeightmap(const std::filesystem::path& path, const terrain::HeightmapOptions& options);
/// The scene's heightmap of at most maxSide a side (render::loadableSide()), as loadHeightmap(),
/// out of core past memoryBudget bytes (0: none); an error names the scene file it came from
/// (none for a scene made from options).
core::Result<terrain::Heightmap> loadSceneHeightmap(const scene::Scene& scene, int maxSide, std::int64_t memoryBudget = 0);
/// The scene's terrain over `map`: its tree of `patch_texels`, or where that is 0 of the side
/// fitted to the map and this driver (render::fittedPatchTexels), said on stderr where it is not
/// the default.
core::Result<terrain::Terrain> createSceneTerrain(const scene::Scene& scene, const terrain::Heightmap& map,
                                                  const gl::ContextInfo& info);
/// The scene's imagery on `map`, at most the context's texture side and 8192 (none where the
/// scene names none), its warnings and placement printed.
core::Result<std::optional<raster::Imagery>> loadSceneImagery(const scene::Scene& scene, const terrain::Heightmap& map,
                                                              const gl::ContextInfo& info);

/// --height-budget: at most N MB of the map's heights on the GPU (TerrainRenderer::create()) and
/// in memory (HeightmapOptions::memoryBudget); 0 unset
void addHeightBudgetOption(CLI::App& app, double& megabytes);
/// The budget in bytes.
std::int64_t budgetBytes(double megabytes);
/// Under a height budget, one line on standard error: the pool of resident tiles it holds, and
/// the height pyramid beside it, which stays whole (what the heights take on the GPU in all).
void describeResidency(const render::TerrainRenderer& renderer);
/// --texture-limit: heights tiled past N texels a side instead of the context's limit
/// (gl::ContextInfo::withTextureLimit()).
void addTextureLimitOption(CLI::App& app, int& limit);

/// --knob (unset: the policy's default, terrain::knobRange()) and --triangle-budget.
void addKnobOptions(CLI::App& app, std::optional<float>& knob, std::int64_t& triangleBudget);
/// --triangle-budget alone: at most N triangles each of the command's `frames` ("frame", "timed frame").
void addTriangleBudgetOption(CLI::App& app, std::int64_t& triangleBudget, const std::string& frames);
/// --frame-budget-ms: each of the command's `frames` held near T ms (render::FrameTimeBudget).
void addFrameBudgetOption(CLI::App& app, double& frameBudgetMs, const std::string& frames);
/// What set the frame's LOD, for --stats: the knob drawn, error_bound_px (error-bounded LOD's
/// bound: that knob; null under the other policies, which bound nothing), binding, and under a
/// triangle budget the budget, the frames its search predicted and the search's CPU ms.
nlohmann::json lodOutcomeJson(const render::FrameStats& stats, const render::TerrainSettings& settings);
/// Under a triangle budget the coarsest frame could not meet: the error naming the budget and the
/// frame's least triangles (render and bench refuse such a frame; fly warns).
std::optional<core::Error> budgetUnmet(const render::FrameStats& stats, const render::TerrainSettings& settings);

/// "X,Y,Z" with finite numbers; InvalidValue names the option.
core::Result<glm::dvec3> parseVec3(const std::string& option, const std::string& text);
/// "WxH" with positive integers.
core::Result<std::pair<int, int>> parseSize(const std::string& option, const std::string& text);

/// Writes `json` to `path`, indented, and says so on standard output (OutputFailed naming the file).
core::Status writeJson(const std::string& path, const nlohmann::json& json);

/// The command line as typed, for reports.
void setCommandLine(int argc, char** argv);
const std::string& commandLine();

/// Prints "tessera: error [Code]: message" to standard error and returns the code's exit status.
int report(const core::Error& error);

}  // namespace tessera::cli
