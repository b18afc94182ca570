// The LOD policies on the CPU: the twin of shaders/terrain/lod.glsl, expression for expression, so
// the levels it computes match the GPU's up to float rounding. Outer levels come from each edge
// alone, in a canonical end-point order, so both patches sharing an edge agree.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/Names.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/terrain/ErrorBounds.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchTree.h"
#include "engine/terrain/TessLevels.h"

namespace tessera::terrain {

// X(enumerator, name, what the knob means, its default, least, most, whether a larger knob is
// finer): the registry that parsing, help texts, reports, the knob's defaults and checks, the
// triangle budget's search and the shaders' LOD_* define (the name in capitals) come from. The range is where the knob still changes a frame: past it every level is
// 1 or the maximum.
#define TESSERA_LOD_POLICIES(X)                                                   \
    X(Uniform, "uniform", "level", 16.0f, 1.0f, 64.0f, true)                     \
    X(Distance, "distance", "lod scale", 256.0f, 1e-3f, 1e6f, true)              \
    X(EdgePixels, "edge-pixels", "pixels per segment", 4.0f, 1e-3f, 1e6f, false) \
    X(ErrorBounded, "error-bounded", "max error (px)", 1.0f, 1e-3f, 1e6f, false)

enum class LodPolicy { TESSERA_LOD_POLICIES(TESSERA_REGISTRY_ENUMERATOR) };
inline constexpr int kLodPolicyCount = 0 TESSERA_LOD_POLICIES(TESSERA_REGISTRY_COUNT);
inline constexpr auto kLodPolicies = core::enumerators<LodPolicy, kLodPolicyCount>();

/// A policy's knob: its default, the range past which nothing changes, and which way is finer.
struct KnobRange {
    float byDefault, least, most;
    bool largerIsFiner;
    /// The finer of two knobs.
    float finer(float a, float b) const { return (a > b) == largerIsFiner ? a : b; }
    /// The knob clamped into the range.
    float clamp(float k) const { return k < least ? least : k > most ? most : k; }
    /// The coarsest knob of the range.
    float coarsest() const { return largerIsFiner ? least : most; }
};
inline constexpr KnobRange kKnobRanges[] = {
#define TESSERA_KNOB_RANGE(e, name, meaning, byDefault, least, most, larger) {byDefault, least, most, larger},
    TESSERA_LOD_POLICIES(TESSERA_KNOB_RANGE)
#undef TESSERA_KNOB_RANGE
};
constexpr const KnobRange& knobRange(LodPolicy policy) { return kKnobRanges[static_cast<int>(policy)]; }
/// Empty when `knob` lies in the policy's range, else why not: "knob 0.0005 is outside
/// error-bounded's max error (px) range 0.001..1e+06".
std::string knobProblem(LodPolicy policy, float knob);

std::string_view lodPolicyName(LodPolicy policy);
std::optional<LodPolicy> parseLodPolicy(std::string_view name);
/// "uniform, distance, edge-pixels or error-bounded".
std::string lodPolicyNames();
/// What the knob means for each policy, for help texts and reports.
std::string_view lodKnobName(LodPolicy policy);

struct LodParams {
    LodPolicy policy = LodPolicy::Distance;
    /// uniform: the level; distance: level of an edge seen from its own length away;
    /// edge-pixels: target pixels per segment; error-bounded: target screen-space error in pixels.
    float knob = 256.0f;
    float maxLevel = 64.0f;  // GL_MAX_TESS_GEN_LEVEL
    float focalPx = 1.0f;    // viewport height / (2 tan(fovY / 2)): metres at distance 1 to pixels
    Spacing spacing = Spacing::FractionalOdd;
    bool cull = false;  // frustum and back-facing patches get outer level 0
    /// Error-bounded: the secant of the frame corner's angle off the view axis, sqrt(offAxisFactor()).
    float cornerSecant = 1.0f;
};

/// The spaces a frame is drawn in. "World" here is the shaders' world: camera-relative (origin at
/// the eye, so float keeps its precision at any distance from the true origin) unless the frame
/// asked for the naive float path, where it is the true world and origin is zero.
struct LodView {
    glm::mat4 modelToWorld{1.0f};
    glm::vec3 cameraWorld{0.0f};  // the camera levels are chosen for (usually the drawing camera)
    glm::vec3 cameraModel{0.0f};  // that camera in model space (error bounds and culling work there)
    glm::mat4 worldToCamera{1.0f};  // the drawing camera's
    glm::mat4 worldToClip{1.0f};  // the LOD camera's, with the classic [-1, 1] depth range whatever the depth mode
    glm::dvec3 origin{0.0};       // where the shaders' world origin lies in the true world
    glm::vec3 drawEye{0.0f};      // the drawing camera in the shaders' world (shading)
    glm::mat4 cameraToScreen{1.0f};  // the drawing camera's projection, in its own depth mode
    bool reversedZ = false;          // that projection is reversed-Z (window depth = NDC z)
    glm::vec3 forwardModel{0.0f};    // the LOD camera's view direction in model space (zero: by distance alone)
    glm::mat4 modelToClip{0.0f};     // the LOD camera's model to [-1, 1] clip space (zero: frustum unknown)
};

/// Below this distance (metres) an edge counts as this far: keeps levels finite at the camera.
inline constexpr float kMinLodDistance = 1e-3f;

/// Integer levels the error-bounded policy picks from, with the spacing's parity, so that every
/// spacing mode divides the edge into equal segments (which the error table describes).
struct LevelRange {
    int first, last, step;
};
LevelRange levelRange(Spacing spacing, int maxLevel);

/// A segment of length e at camera depth Z, seen at angle theta off the view axis, spans at most
/// e * focal / (Z cos theta) pixels (the projection magnifies across the view ray by 1 / cos theta
/// beyond the on-axis focal / Z); theta is largest at the frame's corners, where
/// 1 / cos^2 = 1 + tan^2(fovY / 2) (1 + aspect^2): this factor. Error-bounded LOD takes for Z
/// boxDepth(), at least a box's nearest distance times cos theta (Z = d cos theta for a visible
/// point), and multiplies by 1 / cos theta, so that its bound covers the projected error measured
/// at every pixel, not only on the axis.
float offAxisFactor(double fovYDegrees, double aspect);

/// The least camera depth error-bounded LOD takes for a drawn point of the model-space box lo..hi:
/// the largest of its corners' least depth along the view, its nearest distance times the cosine
/// of the frame corner's angle (offAxisFactor()), and, with LodView::modelToClip, the depth at
/// which the frustum first shows any of it (a box below the frame's bottom edge is seen only
/// farther off), less what the error's own extent in height can take off that at the target.
float boxDepth(const glm::vec3& lo, const glm::vec3& hi, const LodView& v, const LodParams& p);

/// The distance policy's level of one edge.
float distanceEdgeLevel(glm::vec3 a, glm::vec3 b, const glm::vec3& camera, float lodScale, float maxLevel);

/// The policy's levels for the patches of a tree, in one frame. Bounds are needed for
/// error-bounded and for culling.
class LevelPicker {
public:
    LevelPicker(const PatchTree& tree, const Heightmap& map, const LodParams& params, const LodView& view,
                const ErrorBounds* bounds);
    /// The levels the control shader gives a drawn patch, its joins applied.
    QuadLevels levels(const PatchNode& node) const;
    /// The outer level f that both fine sides of a 2:1 join take, the coarse side being `side` of
    /// `coarse` (level >= 1): enough for each fine side and for the coarse patch's interior (of
    /// those not culled), and an integer of the spacing's parity. It may exceed maxJoinLevel(); the caller splits then.
    int fineJoinLevel(const PatchNode& coarse, int side) const;
    /// The largest fine join level whose coarse side (coarseJoinLevel) is still drawable.
    int maxJoinLevel() const;
    /// The coarse side's outer level for fine sides of f.
    int coarseJoinLevel(int f) const { return mParams.spacing == Spacing::FractionalOdd ? 2 * f + 1 : 2 * f; }
    /// Whether the patch is culled: always false without params().cull.
    bool culled(int level, int px, int pz) const;
    /// Error-bounded with exact rings, a patch over kFullTableTexels (tabulated up to kSplitLevel)
    /// whose joins leave no inner level up to kSplitLevel that meets the target: drawn, it would
    /// take the unverified fallback, so the selection splits it.
    bool unverified(const PatchNode& node) const;
    const LodParams& params() const { return mParams; }

private:
    float interiorLevel(int level, int qx, int qz) const;
    /// fineJoin: the side is a fine side of a 2:1 join, whose vertices move by the edge's shift
    /// (ErrorBounds::edgeShift).
    float edgeLevel(int level, int px, int pz, int side, bool fineJoin = false) const;
    glm::vec3 cornerModel(const PatchGrid& grid, int patch, int corner) const;

    const PatchTree& mTree;
    const Heightmap& mMap;
    LodParams mParams;
    LodView mView;
    const ErrorBounds* mBounds;
    glm::vec2 mTexel;
    // Error-bounded: interior levels by global patch and edge levels by global edge, found once a
    // frame (each is read by up to five patches and by the selection's cost of every candidate);
    // NaN until then.
    mutable std::vector<float> mInterior, mEdge;
    mutable std::vector<std::int8_t> mCulled;  // with culling, by global patch: -1 not yet known
    bool mExact;  // the exact-ring rule where a level has rings (ErrorBounds::exactRings(level))
    bool exact(int level) const { return mExact && mBounds->exactRings(level); }
};

/// Levels of each drawn patch, in order.
std::vector<QuadLevels> computeLevels(const PatchTree& tree, const std::vector<PatchNode>& nodes, const Heightmap& map,
                                      const LodParams& params, const LodView& view, const ErrorBounds* bounds);

}  // namespace tessera::terrain
