// `tessera bench`: the offline LOD benchmark over a flight, writing a report folder.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace tessera::cli {

/// Registers the subcommand; the returned function runs it when it was chosen, else returns -1.
std::function<int()> addBenchCommand(CLI::App& app);

}  // namespace tessera::cli
