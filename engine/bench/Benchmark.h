// The offline LOD benchmark: a flight over a heightmap, drawn under each LOD policy and each knob of
// its sweep, then the cheapest knob meeting the error target searched by bisection. Per frame:
// triangles, culled patches, the time of the frame a user draws (GPU query, CPU API time, wall
// until glFinish), and, from a separate untimed draw of the same frame with world positions and
// level capture, the guarded screen-space error, coverage against the reference and PSNR.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/bench/EffectCost.h"
#include "engine/bench/FlightPath.h"
#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"
#include "engine/gl/OffscreenTarget.h"
#include "engine/math/Camera.h"
#include "engine/raster/SourceAccess.h"
#include "engine/render/HeightTiles.h"
#include "engine/render/ImageFile.h"
#include "engine/render/RenderKey.h"
#include "engine/render/TerrainRenderer.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::bench {

struct PolicySweep {
    terrain::LodPolicy policy;
    std::vector<float> knobs;
};

/// The error-bounded reference's target, where one segment per texel is too many triangles.
inline constexpr float kReferencePx = 0.1f;

struct BenchConfig {
    std::vector<PolicySweep> sweeps;
    int frames = 24;
    int warmup = 3;  // unmeasured frames before each configuration
    int width = 320;
    int height = 240;
    double fovYDegrees = 50.0;
    terrain::Spacing spacing = terrain::Spacing::FractionalOdd;
    /// What error-bounded LOD's tables and the headline's error count against; both references'
    /// maxima are measured and reported on every frame.
    terrain::ErrorReference errorReference = terrain::ErrorReference::Data;
    render::Shading shading = render::Shading::Phong;
    /// 0: fitted to the map (render::fittedPatchTexels: terrain::kDefaultPatchTexels where its tables
    /// fit), at most the spacing's largest level, so that levels up to the maximum give several
    /// segments per texel near the camera.
    int patchTexels = 0;
    /// Patch sizes from patchTexels up (PatchTree); 0: as many as fit the map.
    int patchLevels = 0;
    double targetPx = 1.0;  // the headline's error target
    /// Every frame at most this many triangles (render::TerrainSettings::triangleBudget); 0: none.
    /// The measuring draw takes the timed frame's knob, so it measures the same frame.
    std::int64_t triangleBudget = 0;
    /// Timed frames held to this many ms by a triangle budget from the last frames' times
    /// (render::FrameTimeBudget, one per configuration's flight, within triangleBudget); 0: none.
    double frameBudgetMs = 0.0;
    /// Past this many triangles for the whole map at one segment per texel, the reference is
    /// error-bounded at kReferencePx (ReferenceMesh). 2^25: a 4,097^2 map still draws every texel,
    /// about 4 s a frame on llvmpipe; the overview of 16,801^2 would be 564 million triangles.
    std::int64_t maxReferenceTriangles = std::int64_t(1) << 25;
    bool search = true;     // bisect for the cheapest knob meeting targetPx (else the sweep's best)
    /// Public effects whose cost is measured (measureEffectCosts()), at the first sweep's headline.
    std::vector<render::Effect> effects;
    /// The effects every timed frame draws with, as a user's frame (a scene's `effects`), and
    /// their parameters. The measuring draw keeps their culling, so it draws the same patches.
    std::uint32_t frameEffects = render::kEffectCulling;
    render::EffectParams params;

    /// The default sweeps: uniform levels, distance scales, pixels per segment, error targets.
    static std::vector<PolicySweep> defaultSweeps();
};

/// The clear colour of every frame the benchmark draws.
inline constexpr float kSky[3] = {0.62f, 0.74f, 0.86f};

struct FrameRecord {
    std::string heightmap;  // the run's name
    terrain::LodPolicy policy;
    float knob;
    int frame;
    std::int64_t triangles;
    int patchesCulled;
    double gpuMs, cpuMs, wallMs;  // the timed draw alone; wallMs until glFinish returns
    double errMaxPx, errP99Px, errMeanPx;  // guarded pixels (render::ScreenError), against BenchConfig::errorReference
    double psnrDb;
    double errP999Px = 0.0;
    int coveredPixels = 0, artefactPixels = 0, firstArtefact = -1;
    double artefactMaxPx = 0.0;
    double floorMaxPx = 0.0;  // the max error of this frame's reference
    int coverageMissing = 0, coverageExtra = 0, holes = 0, silhouettePx = 0;
    bool searched = false;  // a knob the bisection tried, not one of the sweep's
    double errDataMaxPx = 0.0, errSurfaceMaxPx = 0.0;  // the max against each reference
    /// The knob drawn (under a triangle budget, what the budget left of `knob`) and what set it.
    float drawnKnob = 0.0f;
    terrain::Binding binding = terrain::Binding::Knob;
    /// Where the timed frame's time went (render::FrameStats::Phases; their sum is about wallMs).
    render::FrameStats::Phases phases{};
};

/// Frame-to-frame popping of one spacing mode (measurePopping() in Popping.h).
struct PoppingResult {
    terrain::Spacing spacing;
    double maxPx = 0.0;   // the largest jump of any pixel over the flight
    double meanPx = 0.0;  // the mean over frames of each frame's largest jump
    int frames = 0;
};

/// A policy's headline configuration drawn as a wireframe over the shaded first frame.
struct WireframeFrame {
    terrain::LodPolicy policy;
    render::Rgba8Image image;
};

/// What each frame is compared with: one segment per texel (uniform at the patch size, equal
/// spacing), or, past BenchConfig::maxReferenceTriangles, error-bounded LOD at kReferencePx, whose
/// tables bound every patch's error by that unless the patch is at its finest level. Either way
/// culled as the frames are, and its own measured error is the run's floor.
struct ReferenceMesh {
    bool perTexel = true;
    terrain::LodPolicy policy = terrain::LodPolicy::Uniform;
    float knob = 0.0f;
    std::int64_t perTexelTriangles = 0;  // the whole map at one segment per texel
    double meanTriangles = 0.0;          // what the reference drew, per frame
};
ReferenceMesh referenceMesh(const terrain::Heightmap& map, const BenchConfig& config, int patchTexels);

struct HeightmapRun {
    std::string name;    // heightmap and flight
    std::string flight;  // the flight's name
    std::vector<PoppingResult> popping;  // distance LOD, per spacing mode, when measured
    std::vector<FrameRecord> frames;
    ReferenceMesh reference;
    double floorMaxPx = 0.0;     // the reference's own max error over the flight
    double boundsBuildMs = 0.0;  // building the patch bounds, and the error tables where a policy read them
    std::int64_t boundsBytes = 0;      // what they hold
    std::int64_t boundsPeakBytes = 0;  // the most building them held at once (ErrorBounds::peakBytes)
    std::int64_t mapBytes = 0;         // the heights in memory
    std::optional<raster::Fetched> fetched;  // the map's reading from a server
    render::HeightTiles heightTiles;  // how the frames held the heights
    bool errorTables = false;    // the error tables were built (an error-bounded sweep ran)
    int patches = 0;  // base patches
    int patchTexels = 0;
    int patchLevels = 1;  // sizes in the tree: patchTexels << 0 .. patchLevels - 1
    double targetPx = 1.0;
    bool aboveFloor = false;  // the headline's target is asked above the floor (meetsTarget())
    /// The best static mesh for the same guarantee: an RTIN of the map for the world error that
    /// targetPx means at the flight's nearest approach to the terrain (on the axis, with the
    /// error-bounded policy's off-axis factor).
    double nearestApproachM = 0.0, rtinErrorM = 0.0;
    std::int64_t rtinTriangles = 0;  // 0: not built (rtinGrid past terrain::kMaxRtinGrid)
    double rtinBuildMs = 0.0;
    int rtinGrid = 0;  // the RTIN's grid side
    std::vector<WireframeFrame> wireframes;  // each policy that meets the target, at its headline knob
    /// BenchConfig::effects, measured at effectPolicy and effectKnob: the first sweep's headline
    /// knob, or its first knob when none met the target.
    std::vector<EffectCost> effectCosts;
    terrain::LodPolicy effectPolicy = terrain::LodPolicy::Distance;
    float effectKnob = 0.0f;
};

/// Progress: (done, total, what).
using Progress = std::function<void(int, int, const std::string&)>;

/// Runs one heightmap's flight. The reference (ReferenceMesh) is drawn once per frame. Ends with
/// the wireframes of the headline configurations, drawn by the same renderer (so with the same
/// error tables).
core::Result<HeightmapRun> runBenchmark(const terrain::Heightmap& map, const std::string& name, const FlightPath& flight,
                                        const BenchConfig& config, const gl::ContextInfo& info, const Progress& progress);

/// The flight's camera at time t, with the benchmark's frame size and field of view.
core::Result<math::Camera> flightCamera(const FlightPath& flight, double t, const BenchConfig& config,
                                        const terrain::Heightmap& map);
/// Settings for one configuration: the benchmark's shading, spacing and viewport, the map's light.
render::TerrainSettings settingsFor(const BenchConfig& config, const terrain::Heightmap& map, terrain::LodPolicy policy,
                                    float knob, std::uint32_t effects);
/// Patch size in texels over `map`: the configured one, else fitted to it (BenchConfig::patchTexels).
int patchTexelsFor(const BenchConfig& config, const terrain::Heightmap& map, const gl::ContextInfo& info);

/// A terrain, its renderer and, bound, a single-sampled target with world positions at the
/// benchmark's size. The renderer refers to the terrain and the programs: the rig stays in place.
struct MeasuringRig {
    terrain::Terrain terrain;
    render::ProgramCache programs;
    render::TerrainRenderer renderer;
    gl::OffscreenTarget target;
};
/// A frame as a user draws it: into `target` cleared to the sky, timed from the draw call until
/// glFinish returns (FrameRecord::wallMs).
struct TimedFrame {
    render::FrameStats stats;
    double wallMs = 0.0;
};
core::Result<TimedFrame> drawTimed(render::TerrainRenderer& renderer, const gl::OffscreenTarget& target,
                                   const math::Camera& camera, const render::TerrainSettings& settings);

/// Whether a configuration's frames meet the target: the guarded max error of every frame at most
/// targetPx, or, where the reference itself misses it (aboveFloor), at most targetPx above that
/// frame's reference.
bool meetsTarget(const std::vector<FrameRecord>& frames, double targetPx, bool aboveFloor);
core::Result<std::unique_ptr<MeasuringRig>> makeMeasuringRig(const terrain::Heightmap& map, const BenchConfig& config,
                                            const gl::ContextInfo& info, int patchTexels);

}  // namespace tessera::bench
