// The stream in the flying commands.
#include "tessera/StreamFeed.h"

#include <cstdio>

#include "engine/raster/SourceAccess.h"

namespace tessera::cli {

void addStreamOption(CLI::App& app, std::string& mode) {
    app.add_option("--stream", mode,
                   "auto: a map on a server is drawn from its overview while its tiles arrive, nearest the camera first, "
                   "frames never waiting for them; on: any map so; off: the whole map is read before the first frame")
        ->check(CLI::IsMember({"auto", "on", "off"}))
        ->capture_default_str();
}

core::Result<std::unique_ptr<terrain::HeightStream>> openSceneStream(const scene::Scene& sc, int maxSide, const std::string& mode) {
    if (mode == "off") return std::unique_ptr<terrain::HeightStream>{};
    auto source = raster::resolveSource(sc.heightmap.string(), raster::accessPolicy());
    if (!source) return source.error();
    if (mode == "auto" && !source.value().network) return std::unique_ptr<terrain::HeightStream>{};
    terrain::HeightmapOptions options = sc.heightmapOptions;
    options.maxSize = maxSide;
    auto stream = terrain::HeightStream::open(source.value(), options);
    if (!stream) return sc.source.empty() ? stream.error() : core::Error{stream.error().code, "scene '" + sc.source + "': " + stream.error().message};
    for (const std::string& w : stream.value()->warnings()) std::fprintf(stderr, "tessera: warning: %s\n", w.c_str());
    const terrain::StreamCounts c = stream.value()->counts();
    std::fprintf(stderr, "tessera: %s; streamed by view in %d tiles of %d^2, from its overview\n", stream.value()->map().describe().c_str(),
                 c.tiles, terrain::kStreamTileSide);
    return stream;
}

nlohmann::json streamJson(const terrain::StreamCounts& c) {
    return {{"tiles", c.tiles},        {"arrived", c.arrived},    {"failed", c.failed},
            {"fetch_ms", c.fetchMs}, {"tables_ms", c.tablesMs}, {"settled", c.settled}};
}

nlohmann::json StreamFeed::frame(const glm::dvec3& eye, double dt, terrain::Terrain& terrain, render::TerrainRenderer& renderer) {
    nlohmann::json applied = nlohmann::json::array();
    if (!mStream) return applied;
    const glm::dvec2 spacing(terrain.heightmap().spacing());
    const glm::dvec2 at(eye.x / spacing.x, eye.z / spacing.y);
    glm::dvec2 ahead(0.0);
    if (mLastEye && dt > 0.0) ahead = glm::dvec2(eye.x - mLastEye->x, eye.z - mLastEye->z) / spacing * (kAheadSeconds / dt);
    mLastEye = eye;
    mStream->focus(at, ahead);
    const std::vector<terrain::StreamArrival> arrived = mStream->take(terrain, kTilesPerFrame);
    for (const terrain::StreamArrival& a : arrived) {
        nlohmann::json tiles = nlohmann::json::array(), fetchMs = nlohmann::json::array();
        for (const terrain::StreamTile& t : a.tiles) {
            if (!t.warning.empty() && mWarned++ < 8) std::fprintf(stderr, "tessera: warning: tile %d: %s\n", t.tile, t.warning.c_str());
            tiles.push_back(t.tile);
            fetchMs.push_back(t.fetchMs);
        }
        applied.push_back({{"tiles", tiles}, {"fetch_ms", fetchMs}, {"tables_ms", a.tablesMs}});
    }
    renderer.applyArrivals(arrived);
    return applied;
}

}  // namespace tessera::cli
