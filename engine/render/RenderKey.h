// What a frame asks for, as a key: it decides the #define preamble of each stage and so which
// program runs, which passes run and which buffers exist (FramePlan).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/Names.h"
#include "engine/gl/Program.h"
#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/TessLevels.h"

namespace tessera::render {

/// The stages a registry entry's define reaches: it is in no other stage's preamble, so changing
/// it compiles only these again (as Filament filters its variants per stage).
constexpr unsigned stageBit(gl::Stage s) { return 1u << static_cast<unsigned>(s); }
inline constexpr unsigned kTessControl = stageBit(gl::Stage::TessControl);
inline constexpr unsigned kTessEvaluation = stageBit(gl::Stage::TessEvaluation);
inline constexpr unsigned kFragment = stageBit(gl::Stage::Fragment);
/// Only where the world position is measured (its geometry stage passes the evaluation stage's
/// block on, so the defines that shape the block reach it too).
inline constexpr unsigned kGeometry = stageBit(gl::Stage::Geometry);

// X(enumerator, name, stages): the define is SHADING_ and the name in capitals. Gouraud lights
// the tessellated vertices, so it reaches the evaluation stage too.
#define TESSERA_SHADINGS(X)                                        \
    X(Phong, "phong", kFragment)                                   \
    X(Gouraud, "gouraud", kTessEvaluation | kGeometry | kFragment) \
    X(Gooch, "gooch", kFragment)

enum class Shading { TESSERA_SHADINGS(TESSERA_REGISTRY_ENUMERATOR) };
inline constexpr int kShadingCount = 0 TESSERA_SHADINGS(TESSERA_REGISTRY_COUNT);
inline constexpr auto kShadings = core::enumerators<Shading, kShadingCount>();

std::string_view shadingName(Shading shading);
std::optional<Shading> parseShading(std::string_view name);
/// "phong, gouraud or gooch".
std::string shadingNames();

/// What an effect needs beyond its define; the frame planner turns these into resources.
enum Need : unsigned {
    kNeedPatchBounds = 1u << 0,   // the patches' height ranges and normal cones
    kNeedLevelBuffer = 1u << 1,   // a buffer the control shader writes its levels to
    kNeedVertexBuffer = 1u << 2,  // a transform feedback buffer for every tessellated vertex
    kNeedWorldTarget = 1u << 3,   // a second colour target for the surface's world position
    kNeedOverlayPass = 1u << 4,   // a pass over the frame with the effect's own program
    kNeedEdgeData = 1u << 5,      // a colour target of normals and depths for an image-space pass
    kNeedEdgePass = 1u << 6,      // the edge-detection pass (shaders/render/edges.glsl) over it
    kNeedParticles = 1u << 7,     // the particle state, its simulation step and its draw pass
    kNeedGivenLevels = 1u << 8,   // a buffer of the CPU's levels the control shader reads
};

// X(enumerator, name, define, stages, needs, public): public effects are the ones a scene names in
// `[render] effects`; the others are the tests' and the benchmark's instruments, and height tiles,
// which the renderer adds for a map past the texture limit (HeightTiles.h), and the height pyramid,
// for a tree whose coarse levels sample it (terrain/HeightPyramid.h), and resident tiles, past a
// height budget (HeightResidency.h), and given levels, which hand the control shader the CPU twin's
// levels under a triangle budget (terrain/TriangleBudget.h) in place of the policy's and the
// culling's own (neither define reaches it then), and imagery, which a scene's `[terrain] imagery`
// (or --imagery) adds: the texel position reaches the fragment stage, which takes the image's
// colour for albedo (Gouraud multiplies it into the vertices' light). Materials reach
// the evaluation stage for Gouraud, which lights the tessellated vertices there.
#define TESSERA_EFFECTS(X)                                                                                            \
    X(LevelCapture, "level-capture", "EFFECT_LEVEL_CAPTURE", kTessControl, kNeedLevelBuffer, false)                   \
    X(Culling, "culling", "EFFECT_CULLING", kTessControl, kNeedPatchBounds, true)                                     \
    X(WorldPosition, "world-position", "EFFECT_WORLD_POSITION", kTessEvaluation | kGeometry | kFragment,              \
      kNeedWorldTarget | kNeedPatchBounds, false)                                                                     \
    X(LodColour, "lod-colour", "EFFECT_LOD_COLOUR", kTessControl | kTessEvaluation | kGeometry | kFragment, 0u, true) \
    X(Wireframe, "wireframe", "EFFECT_WIREFRAME", kTessEvaluation | kFragment, kNeedOverlayPass, true)                \
    X(VertexCapture, "vertex-capture", "EFFECT_VERTEX_CAPTURE", 0u, kNeedVertexBuffer, false)                         \
    X(EdgeNudge, "edge-nudge", "EFFECT_EDGE_NUDGE", kTessEvaluation, 0u, false)                                       \
    X(Materials, "materials", "EFFECT_MATERIALS", kTessEvaluation | kFragment, 0u, true)                              \
    X(Contours, "contours", "EFFECT_CONTOURS", kFragment, 0u, true)                                                   \
    X(Fog, "fog", "EFFECT_FOG", kFragment, 0u, true)                                                                  \
    X(Edges, "edges", "EFFECT_EDGES", kFragment, kNeedEdgeData | kNeedEdgePass, true)                                 \
    X(Particles, "particles", "EFFECT_PARTICLES", 0u, kNeedParticles, true)                                           \
    X(HeightTiles, "height-tiles", "HEIGHT_TILES", kTessControl | kTessEvaluation, 0u, false)                         \
    X(HeightPyramid, "height-pyramid", "HEIGHT_PYRAMID", kTessControl | kTessEvaluation, 0u, false)                   \
    X(HeightResident, "height-resident", "HEIGHT_RESIDENT", kTessControl | kTessEvaluation, 0u, false)                \
    X(GivenLevels, "given-levels", "EFFECT_GIVEN_LEVELS", kTessControl, kNeedGivenLevels, false)                      \
    X(Imagery, "imagery", "EFFECT_IMAGERY", kTessEvaluation | kGeometry | kFragment, 0u, false)

enum class EffectIndex { TESSERA_EFFECTS(TESSERA_REGISTRY_ENUMERATOR) };

/// Effect bits; a bit that is not set compiles, allocates and runs nothing. Wireframe in a
/// program's key is the overlay pass's flat line colour (RenderKey::wireframeOverlay()).
enum Effect : std::uint32_t {
#define TESSERA_EFFECT_BIT(e, name, define, stages, needs, isPublic) kEffect##e = 1u << static_cast<unsigned>(EffectIndex::e),
    TESSERA_EFFECTS(TESSERA_EFFECT_BIT)
#undef TESSERA_EFFECT_BIT
};

struct EffectInfo {
    Effect bit;
    std::string_view name;
    std::string_view define;
    unsigned stages;
    unsigned needs;
    bool isPublic;
};
inline constexpr EffectInfo kEffects[] = {
#define TESSERA_EFFECT_INFO(e, name, define, stages, needs, isPublic) {kEffect##e, name, define, stages, needs, isPublic},
    TESSERA_EFFECTS(TESSERA_EFFECT_INFO)
#undef TESSERA_EFFECT_INFO
};
inline constexpr int kEffectCount = static_cast<int>(std::size(kEffects));

/// The effect a scene names `name` (public effects only).
std::optional<Effect> parsePublicEffect(std::string_view name);
/// "culling, lod-colour or wireframe".
std::string publicEffectNames();

struct RenderKey {
    Shading shading = Shading::Phong;
    terrain::Spacing spacing = terrain::Spacing::FractionalOdd;
    terrain::LodPolicy policy = terrain::LodPolicy::Distance;
    std::uint32_t effects = 0;

    /// Packed for the program cache: 2 bits each for shading, spacing and policy, then effects.
    std::uint32_t bits() const;
    /// e.g. "phong/fractional_odd/distance+level-capture+culling".
    std::string name() const;
    /// One stage's preamble: SHADING_*, SPACING, LOD_*, EFFECT_*, each only where it reaches.
    std::vector<std::string> defines(gl::Stage stage) const;
    /// Every stage's, in registry order, once each.
    std::vector<std::string> defines() const;
    /// The key of the wireframe overlay pass drawn over a frame of this key.
    RenderKey wireframeOverlay() const;
    /// The preamble of a program drawn with the terrain's shading (particles, objects), the same in
    /// both its stages: the shading model's define, then those of the key's effects among `effects`.
    std::vector<std::string> shadedDefines(std::uint32_t effects) const;
    /// Every key the renderer draws with, for the tests that compile them all: each combination of
    /// the effects that reach the tessellation stages for every shading, spacing and policy; the
    /// overlay pass (no shading and no other effect but culling); height tiles with culling, and
    /// under the overlay; vertex capture with level capture
    /// and Phong; given levels with culling and level capture, with LOD colouring, and under the
    /// overlay; and the edge nudge with Phong and optionally culling (the shared-edge tests); and
    /// the surface effects, which reach no control stage, alone and together under one spacing.
    static std::vector<RenderKey> all();

private:
    std::vector<std::string> definesIn(unsigned stages) const;
};

}  // namespace tessera::render
