// `tessera plan`: what a scene's frame compiles, allocates and runs, as JSON, without drawing it.
#pragma once

#include <CLI/CLI.hpp>

namespace tessera::cli {

/// Registers the subcommand; the returned function runs it and gives the exit status.
std::function<int()> addPlanCommand(CLI::App& app);

}  // namespace tessera::cli
