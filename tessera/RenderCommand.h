// `tessera render`: one headless frame to PNG (and EXR), with JSON statistics.
#pragma once

#include <CLI/CLI.hpp>

namespace tessera::cli {

/// Registers the subcommand; the returned function runs it and gives the exit status.
std::function<int()> addRenderCommand(CLI::App& app);

}  // namespace tessera::cli
