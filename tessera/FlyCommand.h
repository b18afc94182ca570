// `tessera fly`: a window over a heightmap, a camera to steer, a HUD with live LOD statistics.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace tessera::cli {

/// Registers the subcommand; the returned function runs it when it was chosen, else returns -1.
std::function<int()> addFlyCommand(CLI::App& app);

}  // namespace tessera::cli
