// The tessera command: headless render, the LOD benchmark, flying in a window, and frame plans.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <OpenImageIO/imageio.h>

#include "engine/raster/SourceAccess.h"
#include "tessera/BenchCommand.h"
#include "tessera/CommandOptions.h"
#include "tessera/FlyCommand.h"
#include "tessera/PlanCommand.h"
#include "tessera/RenderCommand.h"

int main(int argc, char** argv) {
    tessera::cli::setCommandLine(argc, argv);
    // OpenImageIO without its worker pool: every image read is native and every conversion ours.
    OIIO::attribute("threads", 1);
    CLI::App app{"Tessera: terrain LOD on OpenGL 4.5 tessellation shaders"};
    app.require_subcommand(1);
    const auto render = tessera::cli::addRenderCommand(app);
    const auto bench = tessera::cli::addBenchCommand(app);
    const auto fly = tessera::cli::addFlyCommand(app);
    const auto plan = tessera::cli::addPlanCommand(app);
    tessera::raster::AccessPolicy access;
    for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) tessera::cli::addAccessOptions(*command, access);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version print through CLI11; a usage error is reported like any other.
        if (e.get_exit_code() == 0) return app.exit(e);
        return tessera::cli::report({tessera::core::ErrorCode::Usage, std::string(e.what()) + " (see --help)"});
    }
    // Before any map or scene is read: GDAL's configuration for what reading may touch is set once.
    tessera::raster::configureAccess(access);
    for (const auto& command : {render, bench, fly, plan})
        if (const int status = command(); status >= 0) return status;
    return 2;
}
