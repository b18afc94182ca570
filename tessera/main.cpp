// The tessera command: headless render (and, as they land, bench and fly).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "tessera/RenderCommand.h"

int main(int argc, char** argv) {
    CLI::App app{"Tessera: terrain LOD on OpenGL 4.5 tessellation shaders"};
    app.require_subcommand(1);
    const auto render = tessera::cli::addRenderCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int status = app.exit(e);
        return status == 0 ? 0 : 2;
    }
    return render();
}
