// Command-line options shared by the tessera subcommands, and their parsing into engine types.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::cli {

struct TerrainOptions {
    std::string heightmap;
    double heightScale = 1.0;
    double heightOffset = 0.0;
    double texelSize = 1.0;
    int patchTexels = 64;
};

/// --heightmap, --height-scale, --height-offset, --texel-size, --patch-texels.
void addTerrainOptions(CLI::App& app, TerrainOptions& options);
/// --height-scale, --height-offset, --texel-size alone (for commands that take several heightmaps).
void addHeightScaleOptions(CLI::App& app, TerrainOptions& options);
terrain::HeightmapOptions heightmapOptions(const TerrainOptions& options, int maxTextureSize);

/// "X,Y,Z" with finite numbers; InvalidValue names the option.
core::Result<glm::dvec3> parseVec3(const std::string& option, const std::string& text);
/// "WxH" with positive integers.
core::Result<std::pair<int, int>> parseSize(const std::string& option, const std::string& text);

/// The command line as typed, for reports.
void setCommandLine(int argc, char** argv);
const std::string& commandLine();

/// Prints "tessera: error [Code]: message" to standard error and returns the code's exit status.
int report(const core::Error& error);

}  // namespace tessera::cli
