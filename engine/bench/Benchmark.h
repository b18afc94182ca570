// The offline LOD benchmark: a flight over a heightmap, drawn under each LOD policy and each knob of
// its sweep, measuring per frame triangles, culled patches, GPU and CPU time, screen-space error
// and PSNR against the full-resolution reference.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/bench/FlightPath.h"
#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/math/Camera.h"
#include "engine/render/RenderKey.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::bench {

struct PolicySweep {
    terrain::LodPolicy policy;
    std::vector<float> knobs;
};

struct BenchConfig {
    std::vector<PolicySweep> sweeps;
    int frames = 24;
    int warmup = 3;  // unmeasured frames before each configuration
    int width = 320;
    int height = 240;
    double fovYDegrees = 50.0;
    terrain::Spacing spacing = terrain::Spacing::FractionalOdd;
    render::Shading shading = render::Shading::Phong;
    int patchTexels = 0;  // 0: the spacing's largest level (64, or 63 for fractional odd), so full resolution is reachable

    /// The default sweeps: uniform levels, distance scales, pixels per segment, error targets.
    static std::vector<PolicySweep> defaultSweeps();
};

struct FrameRecord {
    std::string heightmap;
    terrain::LodPolicy policy;
    float knob;
    int frame;
    std::int64_t triangles;
    int patchesCulled;
    double gpuMs, cpuMs, wallMs;  // wallMs: until glFinish returns
    double errMaxPx, errP99Px, errMeanPx;
    double psnrDb;
};

/// Frame-to-frame popping of one spacing mode (measurePopping() in Popping.h).
struct PoppingResult {
    terrain::Spacing spacing;
    double maxPx = 0.0;   // the largest jump of any pixel over the flight
    double meanPx = 0.0;  // the mean over frames of each frame's largest jump
    int frames = 0;
};

struct HeightmapRun {
    std::string name;
    std::vector<PoppingResult> popping;  // distance LOD, per spacing mode, when measured
    std::vector<FrameRecord> frames;
    double floorMaxPx = 0.0;     // the full-resolution reference's own max error over the flight
    double boundsBuildMs = 0.0;  // building the error tables
    int patches = 0;
};

/// Progress: (done, total, what).
using Progress = std::function<void(int, int, const std::string&)>;

/// Runs one heightmap's flight. The full-resolution reference is drawn once per frame: equal
/// spacing at one segment per texel, every texel a vertex.
core::Result<HeightmapRun> runBenchmark(const terrain::Heightmap& map, const std::string& name, const FlightPath& flight,
                                        const BenchConfig& config, const gl::ContextInfo& info, const Progress& progress);

/// The flight's camera at time t, with the benchmark's frame size and field of view.
core::Result<math::Camera> flightCamera(const FlightPath& flight, double t, const BenchConfig& config,
                                        const terrain::Heightmap& map);
/// Settings for one configuration: the benchmark's shading, spacing and viewport, the map's light.
render::TerrainSettings settingsFor(const BenchConfig& config, const terrain::Heightmap& map, terrain::LodPolicy policy,
                                    float knob, std::uint32_t effects);
/// Patch size in texels: the configured one, or the spacing's largest level.
int patchTexelsFor(const BenchConfig& config, const gl::ContextInfo& info);

/// A renderer and, bound, a single-sampled target with world positions at the benchmark's size.
struct MeasuringRig {
    render::TerrainRenderer renderer;
    gl::OffscreenTarget target;
};
core::Result<MeasuringRig> makeMeasuringRig(const terrain::Heightmap& map, const BenchConfig& config,
                                            const gl::ContextInfo& info, int patchTexels);

/// Renders the flight's first frame with a wireframe overlay under one policy and knob.
core::Status renderWireframeFrame(const terrain::Heightmap& map, const FlightPath& flight, const BenchConfig& config,
                                  const gl::ContextInfo& info, terrain::LodPolicy policy, float knob,
                                  const std::string& path);

}  // namespace tessera::bench
