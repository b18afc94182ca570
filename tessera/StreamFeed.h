// A map streamed by view in the commands that fly (terrain::HeightStream): opened where --stream
// asks, fed the camera and applied between frames.
#pragma once

#include <memory>
#include <set>
#include <string>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "engine/core/Result.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/scene/Scene.h"
#include "engine/terrain/HeightStream.h"

namespace tessera::cli {

/// --stream auto|on|off: auto streams a map on a server by view, on streams any map, off reads the
/// whole map before the first frame.
void addStreamOption(CLI::App& app, std::string& mode);
/// The scene's map as a stream where `mode` asks for one, else null (then load it whole).
core::Result<std::unique_ptr<terrain::HeightStream>> openSceneStream(const scene::Scene& scene, int maxSide, const std::string& mode);
/// tiles, arrived, failed, and the fetch and table milliseconds summed over them.
nlohmann::json streamJson(const terrain::StreamCounts& counts);

/// Between frames: where the camera is and goes, and what has arrived, to the terrain and the GPU.
class StreamFeed {
public:
    explicit StreamFeed(terrain::HeightStream* stream) : mStream(stream) {}
    /// Before the frame drawn from `eye` (model metres), dt seconds after the last: applies at
    /// most kTilesPerFrame arrivals (so one frame's uploads stay small) and returns them, each its
    /// tiles with their fetch times and the milliseconds its tables took (shared by the tiles of
    /// one arrival: measured once over them).
    nlohmann::json frame(const glm::dvec3& eye, double dt, terrain::Terrain& terrain, render::TerrainRenderer& renderer);
    terrain::StreamCounts counts() const { return mStream ? mStream->counts() : terrain::StreamCounts{}; }

    static constexpr int kTilesPerFrame = 4;
    /// How far ahead of the camera tiles are fetched first: where it will be in this many seconds.
    static constexpr double kAheadSeconds = 2.0;

private:
    terrain::HeightStream* mStream;
    std::optional<glm::dvec3> mLastEye;
    int mWarned = 0;
};

}  // namespace tessera::cli
