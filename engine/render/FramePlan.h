// The frame planner: from what a scene asks for and the context's limits, everything a frame will
// compile, allocate and run, decided before any GL call (and so printable: `tessera plan`). The
// renderer creates exactly the planned buffers and runs exactly the planned passes; what the plan
// does not name does not exist.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/render/HeightTiles.h"
#include "engine/render/Meshes.h"
#include "engine/render/RenderKey.h"
#include "engine/render/TerrainSettings.h"
#include "engine/terrain/PatchTree.h"
#include "engine/terrain/Terrain.h"

namespace tessera::render {

// X(enumerator, name): every GPU buffer (and texture) a frame can have, in creation order.
#define TESSERA_FRAME_BUFFERS(X)                           \
    X(Heightmap, "heightmap texture")                      \
    X(HeightSlots, "height tile slots")                    \
    X(HeightPyramid, "height pyramid texture")             \
    X(Imagery, "imagery texture")                          \
    X(PatchCorners, "patch corners")                       \
    X(DrawnPatches, "drawn patches")                       \
    X(DrawnPatchCorners, "drawn patch corners")            \
    X(PatchBounds, "patch bounds")                         \
    X(EdgeErrors, "edge error table")                      \
    X(EdgeRanges, "edge height ranges and join shifts")    \
    X(InteriorErrors, "interior error table")              \
    X(RingWindowErrors, "ring window bounds")              \
    X(Quarters, "patch quarter errors and heights")        \
    X(RingErrors, "exact ring errors")                     \
    X(LevelCapture, "tessellation level capture")          \
    X(GivenLevels, "tessellation levels given by the CPU") \
    X(VertexCapture, "tessellated vertex capture")         \
    X(ParticleState, "particles state")                   \
    X(ObjectMeshes, "object meshes")

enum class FrameBuffer { TESSERA_FRAME_BUFFERS(TESSERA_REGISTRY_ENUMERATOR) };
std::string_view frameBufferName(FrameBuffer b);

enum class FramePass { Terrain, Objects, Edges, WireframeOverlay, Particles };
std::string_view framePassName(FramePass p);

/// What the plan depends on: the frame's program key and overlay, its target, and the terrain's
/// shape and the context's limits (not the heights: sizes never depend on them).
struct FrameRequest {
    RenderKey key;  // the terrain pass's program (without the wireframe bit)
    bool wireframeOverlay = false;
    int width = 0, height = 0;  // the target; 0: the caller's framebuffer, not planned
    int msaa = 0;
    int supersample = 1;      // the targets are this many times the size; the output is width x height
    bool floatDepth = false;  // reversed-Z
    int mapWidth = 0, mapHeight = 0;
    HeightTiles heightTiles;  // how the renderer holds the map's heights
    PyramidTiles pyramid;     // and the pyramid above them
    glm::ivec2 imagery{0};    // the draped image's size (with the imagery effect)
    const terrain::PatchTree* tree = nullptr;
    int maxTessLevel = 64;
    int particleCount = 0;  // with the particles effect
    std::vector<MeshKind> objectMeshes;  // the meshes of the scene's objects (none: no objects pass)
};

struct PlannedProgram {
    std::string name;  // the pass that uses it
    /// "terrain" (shaders/terrain/terrain.glsl, by key), "edges" (shaders/render/edges.glsl),
    /// "particles" (shaders/particles/draw.glsl, by key), "particles-simulate" (its compute shader)
    /// or "objects" (shaders/objects/object.glsl, by key).
    std::string family;
    RenderKey key;  // terrain, particles and objects
    /// Per stage: the preamble RenderKey::defines(stage) gives (vertex, control, evaluation,
    /// fragment); RenderKey::shadedDefines() in the two of the particles' and the objects' programs.
    std::array<std::vector<std::string>, 4> defines;
};

struct PlannedTarget {
    std::string name;
    std::string format;  // RGBA16F, RGBA32F, DEPTH_COMPONENT24 or DEPTH_COMPONENT32F
    int width = 0, height = 0, samples = 0;
    /// Its memory: every sample of every pixel (a 24-bit depth takes 4 bytes).
    std::int64_t bytes() const;
};

struct PlannedBuffer {
    FrameBuffer id;
    std::int64_t bytes = 0;
    int objects = 1;  // the GL objects it takes: a table is a buffer and its texture (TableTexture)
};

struct PlannedPass {
    FramePass id;
    std::string program;  // PlannedProgram::name
};

struct FramePlan {
    std::vector<PlannedProgram> programs;
    std::vector<PlannedTarget> targets;
    std::vector<PlannedBuffer> buffers;
    std::vector<std::string> simulation;  // steps run before the passes: "particles"
    std::vector<PlannedPass> passes;
    /// The image handed out: the targets' size, or (supersampling) their box-filtered resolve.
    int outputWidth = 0, outputHeight = 0, supersample = 1;

    bool has(FrameBuffer b) const;
    bool has(FramePass p) const;
    std::int64_t bytes(FrameBuffer b) const;  // 0 when not planned
    /// Every planned buffer and target.
    std::int64_t totalBytes() const;
};

/// Sizes the renderer allocates by: a tessellated vertex as transform feedback captures it (world
/// position and normal), a particle, the drawn-patch list's header (4 ints per tree level) and its rows (8
/// ints per patch), and the deepest transition strip whose rings are captured and measured.
inline constexpr std::int64_t kCapturedVertexBytes = 6 * 4;
/// One particle's state (shaders/particles/state.glsl): place and age, velocity and phase.
inline constexpr std::int64_t kParticleBytes = 8 * 4;
inline constexpr std::int64_t kNodeHeaderBytes = terrain::kMaxPatchLevels * 4 * 4;
inline constexpr std::int64_t kNodeBytes = 8 * 4;
inline constexpr int kMaxExactInner = 24;
/// The deepest strip whose rings are captured over this tree: kMaxExactInner, or less where its
/// largest exact-ring patch is narrower (deeper strips rise to the patch's size, where no texel
/// lies inside one).
int exactRingInner(const terrain::PatchTree& tree);

/// The edges pass's program: a full-screen triangle, no variants.
inline constexpr std::string_view kEdgesProgram = "edges";
/// The particles' draw program (variants by shading and fog) and their simulation's compute program.
inline constexpr std::string_view kParticlesProgram = "particles";
inline constexpr std::string_view kParticlesSimulateProgram = "particles-simulate";
/// The scene objects' program (variants by shading, fog and edges).
inline constexpr std::string_view kObjectsProgram = "objects";

/// The error tables of error-bounded LOD over `tree` (ErrorBounds), as the GPU holds them.
std::vector<PlannedBuffer> planErrorTables(const terrain::PatchTree& tree, int maxTessLevel, terrain::Spacing spacing);

/// The patch sides a map's patches default to, smallest first: the first is
/// terrain::kDefaultPatchTexels, the last GL's least GL_MAX_TESS_GEN_LEVEL.
inline constexpr int kFittedPatchTexels[] = {terrain::kDefaultPatchTexels, 16, 24, 32, 48, 64};
/// What the error tables may take together by default: they are held twice, on the CPU and the GPU,
/// 4 GiB in all, and a 16,800^2 map's in 48-texel patches take 1.2 GB where 12 would take 14.7 GB.
inline constexpr std::int64_t kErrorTableBudget = std::int64_t(2) << 30;
/// The smallest of kFittedPatchTexels (up to maxTessLevel) whose error tables, over a tree of
/// `levels` (0: as many as fit), take at most kErrorTableBudget with each within maxTableTexels
/// (GL_MAX_TEXTURE_BUFFER_SIZE); the largest tried where none does (tablesFit() then names the
/// table). Whatever the policy: fly switches to error-bounded LOD mid-flight.
int fittedPatchTexels(int mapWidth, int mapHeight, int levels, int maxTessLevel, std::int64_t maxTableTexels);

/// Pure: no GL, no heights.
FramePlan planFrame(const FrameRequest& request);
/// The request with the map's heights held as `tiles`: the buffer's bytes, and height tiles in its
/// key where there are several.
FrameRequest withHeightTiles(FrameRequest request, const HeightTiles& tiles, const PyramidTiles& pyramid = {});
/// What a frame of `settings` over `terrain` asks for into a width x height target (0: the
/// caller's framebuffer) on a driver whose largest tessellation level is maxTessLevel; msaa,
/// supersample and float depth, which describe the caller's targets, stay at their defaults.
FrameRequest frameRequest(const TerrainSettings& settings, const terrain::Terrain& terrain, int maxTessLevel, int width,
                          int height);

/// The stage order of PlannedProgram::defines.
inline constexpr gl::Stage kPlannedStages[] = {gl::Stage::Vertex, gl::Stage::TessControl, gl::Stage::TessEvaluation,
                                               gl::Stage::Fragment};

}  // namespace tessera::render
