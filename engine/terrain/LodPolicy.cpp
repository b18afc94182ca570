// LOD policies on the CPU, mirroring shaders/terrain/lod.glsl.
#include "engine/terrain/LodPolicy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

#include "engine/core/Check.h"

namespace tessera::terrain {
namespace {

float boxDistance(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& p) {
    return glm::length(glm::max(glm::max(lo - p, glm::vec3(0.0f)), p - hi));
}

// Drawn points have |x| and |y| in clip space at most w, their camera depth, so none of the box
// is drawn nearer than its least |x| or |y|. A drawn point lies up to its error e off the box in
// height, and its error's segment spans e in height: with g the clip x or y and w per metre of
// height, the segment lies no nearer than that bound less e g. A level meets the target only
// where e is at most knob / (focal secant) of the depth used, so the bound over
// 1 + knob g / (focal secant) covers it. Zero without a frustum (LodView::modelToClip).
float seenDepth(const glm::vec3& lo, const glm::vec3& hi, const LodView& v, const LodParams& p) {
    const glm::mat4& m = v.modelToClip;
    glm::vec2 least = glm::vec2(m * glm::vec4(lo, 1.0f)), most = least;
    for (int i = 0; i < 3; ++i) {
        const glm::vec2 step = glm::vec2(m[i]) * (hi[i] - lo[i]);
        least += glm::min(step, glm::vec2(0.0f)), most += glm::max(step, glm::vec2(0.0f));
    }
    const glm::vec2 across = glm::max(glm::max(least, -most), glm::vec2(0.0f));
    const float g = std::max(std::fabs(m[1][0]), std::fabs(m[1][1])) + std::fabs(m[1][3]);
    return std::max(across.x, across.y) / (1.0f + p.knob * g / (p.focalPx * p.cornerSecant));
}

}  // namespace

float boxDepth(const glm::vec3& lo, const glm::vec3& hi, const LodView& v, const LodParams& p) {
    const glm::vec3 f = v.forwardModel;
    float z = glm::dot(lo - v.cameraModel, f);
    for (int i = 0; i < 3; ++i) z += std::min(0.0f, f[i] * (hi[i] - lo[i]));
    return std::max({z, boxDistance(lo, hi, v.cameraModel) / p.cornerSecant, seenDepth(lo, hi, v, p)});
}

namespace {

constexpr std::string_view kPolicyNames[] = {TESSERA_LOD_POLICIES(TESSERA_REGISTRY_NAME)};
constexpr std::string_view kKnobNames[] = {TESSERA_LOD_POLICIES(TESSERA_REGISTRY_THIRD)};

float clampLevel(float level, float maxLevel) { return std::clamp(level, 1.0f, maxLevel); }

void canonical(glm::vec3& a, glm::vec3& b) {
    if (b.x < a.x || (b.x == a.x && b.z < a.z)) std::swap(a, b);
}

float edgePixelsLevel(glm::vec3 a, glm::vec3 b, const glm::vec3& camera, const LodParams& p) {
    canonical(a, b);
    const glm::vec3 mid = (a + b) * 0.5f;
    const float diameter = glm::length(b - a);
    const float d = std::max(glm::length(camera - mid), kMinLodDistance);
    return clampLevel(diameter * p.focalPx / d / p.knob, p.maxLevel);
}

// Pixels per metre of error at a box's least camera depth (offAxisFactor()).
float errorScale(float depth, const LodParams& p) { return p.focalPx * p.cornerSecant / std::max(depth, kMinLodDistance); }

// The smallest candidate level whose error (the larger of the two rows, when a second is given),
// plus `shift`, meets the target at this distance. Where none does, the last, which above the
// base tells the selection to split the patch; a base patch, which cannot split, takes the finest
// with a finite error instead (against the data, none finer than a segment per texel is a
// candidate: ErrorBounds), not a count its table does not describe.
float chooseErrorLevel(const float* errors, const float* more, float distance, const LodParams& p, bool base, float shift = 0.0f) {
    const LevelRange r = levelRange(p.spacing, static_cast<int>(p.maxLevel));
    const float scale = errorScale(distance, p);
    int finest = r.first;
    for (int s = r.first; s <= r.last; s += r.step) {
        const float e = more ? std::max(errors[s - 1], more[s - 1]) : errors[s - 1];
        if ((e + shift) * scale <= p.knob) return float(s);
        if (e < std::numeric_limits<float>::infinity()) finest = s;
    }
    return float(base ? finest : r.last);
}

// The least camera depth of each quarter of patch q of grid, tabulated as g (ErrorBounds::quarterError), boxDepth().
std::array<float, 4> quarterDepths(const ErrorBounds& b, const PatchGrid& grid, int q, int g, glm::vec2 texel,
                                   const LodView& v, const LodParams& p) {
    const glm::vec2 lo = grid.corners[static_cast<std::size_t>(q) * 4], hi = grid.corners[static_cast<std::size_t>(q) * 4 + 2];
    const glm::vec2 mid(float(int(lo.x + hi.x) / 2), float(int(lo.y + hi.y) / 2));  // the quarters' shared lines
    std::array<float, 4> d{};
    for (int k = 0; k < 4; ++k) {
        const glm::vec2 a((k & 1) ? mid.x : lo.x, (k & 2) ? mid.y : lo.y), c((k & 1) ? hi.x : mid.x, (k & 2) ? hi.y : mid.y);
        const float* h = &b.quarterMinMax[(static_cast<std::size_t>(g) * 4 + k) * 2];
        d[std::size_t(k)] = boxDepth({a.x * texel.x, h[0], a.y * texel.y}, {c.x * texel.x, h[1], c.y * texel.y}, v, p);
    }
    return d;
}

// The larger of two errors, NaN kept (so that it never meets a target).
float worse(float a, float b) { return b <= a ? a : b; }

// The largest error in pixels of patch q's quarters at level s, each at its own distance.
float quartersError(const ErrorBounds& b, int q, int s, const std::array<float, 4>& distance, const LodParams& p) {
    float worst = 0.0f;
    for (int k = 0; k < 4; ++k)
        worst = worse(worst, b.quarterError[(static_cast<std::size_t>(q) * 4 + std::size_t(k)) * b.maxSegments + s - 1] *
                                 errorScale(distance[std::size_t(k)], p));
    return worst;
}

// The interior level with exact rings: the smallest candidate all four quarters meet. Where none
// does, a patch whose least error lies finer than a segment per texel (size texels across) takes
// that level (the first of equals): the last may not put a vertex on every texel, so that its
// quarters are unmeasured and no strip could join edges at it. Otherwise the last, which above
// kSplitLevel tells the selection to split the patch.
float chooseQuarterLevel(const ErrorBounds& b, int q, const std::array<float, 4>& distance, int size, const LodParams& p) {
    const LevelRange r = levelRange(p.spacing, static_cast<int>(p.maxLevel));
    int best = r.last;
    float least = std::numeric_limits<float>::infinity();
    for (int s = r.first; s <= r.last; s += r.step) {
        const float e = quartersError(b, q, s, distance, p);
        if (e <= p.knob) return float(s);
        if (e < least) {
            least = e;
            best = s;
        }
    }
    return float(best > size ? best : r.last);
}

// What the inner-level search reads of a patch: its tree level, its index in that level and among
// all levels, its edges' global numbers (as GL's outer levels), its extent in texels, and how far
// each side's vertices move from what its tables measured (ErrorBounds::shift()).
struct PatchRef {
    int level, patch, global;
    std::array<int, 4> edges;
    glm::ivec2 extent;
    std::array<float, 4> shift;
};

// The largest error in pixels of inner level s beside the outer levels, over the four quarters
// and the four strips; once past `limit` it stops, returning what it has. Coarser than a segment
// per texel, a strip takes its ring table, and an outer level beyond the tabulated band is
// infinite. From a segment per texel on, a side at the same level is the regular grid the quarters
// cover; any other is its edge's own error at that level (the strip's sides along the edge) or
// the sub-texel bound (ErrorBounds::subTexel), whichever is larger. A side whose strip is at
// least the patch's extent across (a patch cut short at the map's border) holds no texel. Each
// side's error takes its shift: a triangle moves no more than its vertices.
float innerError(const ErrorBounds& b, const PatchRef& r, const std::array<float, 4>& outer, int s, const std::array<float, 4>& distance,
                 const std::array<float, 4>& strips, float limit, const LodParams& p) {
    const int size = std::max(r.extent.x, r.extent.y);
    float worst = quartersError(b, r.global, s, distance, p);
    for (int e = 0; e < 4 && worst <= limit; ++e) {
        const int o = int(outer[std::size_t(e)]), k = o - s;
        float error = 0.0f;
        if (s >= size) {
            if (o != s) {
                // The bound is infinite wherever it does not cover the pair (an outer level past
                // the tables' rows among them): only then is the edge's own row read.
                const float bound = b.subTexelStrip(r.level, r.global, e, o, s, r.extent.x, r.extent.y);
                error = std::isinf(bound) ? bound : worse(b.edge(r.edges[std::size_t(e)], o), bound);
            }
        } else if (s >= (e % 2 == 0 ? r.extent.x : r.extent.y))  // sides u=0, u=1 run along z; their strips span x
            error = 0.0f;
        else if (k < -kRingBand || k > kRingBand || s > b.ringInner[std::size_t(r.level)])
            error = std::numeric_limits<float>::infinity();
        else
            error = b.ring(r.level, r.patch, e, o, s);
        worst = worse(worst, (error + r.shift[std::size_t(e)]) * errorScale(strips[std::size_t(e)], p));
    }
    return worst;
}

// With exact rings (equal spacing): the smallest inner level, from the interior's own, that meets
// the target inside and along all four strips given the edges' outer levels (innerError()),
// whether an edge is finer or coarser than the interior. Where none does (an edge raised by a
// neighbour's interior can leave no inner level that joins it), the one of least error, the
// smallest of equals; where every one is infinite, a segment per texel. An inner level of one
// only stands when every edge is one too (otherwise the tessellator makes it two).
float chooseInnerLevel(const ErrorBounds& b, const PatchRef& r, const std::array<float, 4>& outer, float interior,
                       const std::array<float, 4>& distance, const LodParams& p) {
    // A strip lies in the two quarters along its edge: [0] u=0 in quarters 0 and 2, [1] v=0 in 0
    // and 1, [2] u=1 in 1 and 3, [3] v=1 in 2 and 3.
    const std::array<float, 4> strip{std::min(distance[0], distance[2]), std::min(distance[0], distance[1]),
                                     std::min(distance[1], distance[3]), std::min(distance[2], distance[3])};
    const int last = static_cast<int>(p.maxLevel), size = std::max(r.extent.x, r.extent.y);
    const bool coarsest = outer[0] == 1.0f && outer[1] == 1.0f && outer[2] == 1.0f && outer[3] == 1.0f;
    const int first = std::max(int(interior), coarsest ? 1 : 2);
    for (int s = first; s <= last; ++s)
        if (innerError(b, r, outer, s, distance, strip, p.knob, p) <= p.knob) return float(s);
    int best = 0;
    float least = std::numeric_limits<float>::infinity();
    for (int s = first; s <= last; ++s)
        if (const float e = innerError(b, r, outer, s, distance, strip, least, p); e < least) {
            least = e;
            best = s;
        }
    return float(best > 0 ? best : std::min(last, size));
}

bool culled(const glm::vec3 local[8], const float* bounds, const LodView& v) {
    int outside[6] = {};
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 c = v.worldToClip * (v.modelToWorld * glm::vec4(local[i], 1.0f));
        outside[0] += c.x < -c.w;
        outside[1] += c.x > c.w;
        outside[2] += c.y < -c.w;
        outside[3] += c.y > c.w;
        outside[4] += c.z < -c.w;
        outside[5] += c.z > c.w;
    }
    for (int n : outside)
        if (n == 8) return true;
    // Back-facing: every normal in the cone faces away from every point of the bounding sphere.
    const float sinAlpha = bounds[5];
    if (sinAlpha > 1.0f) return false;
    const glm::vec3 centre = (local[0] + local[7]) * 0.5f;
    const float radius = glm::length(local[7] - local[0]) * 0.5f;
    const glm::vec3 toCamera = v.cameraModel - centre;
    const float d = glm::length(toCamera);
    if (d <= radius) return false;
    const float angle = std::asin(sinAlpha) + std::asin(radius / d);
    if (angle >= 1.5707963f) return false;
    const glm::vec3 axis(bounds[2], bounds[3], bounds[4]);
    return glm::dot(toCamera / d, axis) < -std::sin(angle);
}

}  // namespace

std::string_view lodPolicyName(LodPolicy policy) { return kPolicyNames[static_cast<std::size_t>(policy)]; }
std::optional<LodPolicy> parseLodPolicy(std::string_view name) { return core::parseNamed<LodPolicy>(kPolicyNames, name); }
std::string lodPolicyNames() { return core::nameList(kPolicyNames); }
std::string_view lodKnobName(LodPolicy policy) { return kKnobNames[static_cast<std::size_t>(policy)]; }

std::string knobProblem(LodPolicy policy, float knob) {
    const KnobRange& r = knobRange(policy);
    if (knob >= r.least && knob <= r.most) return {};
    char text[160];
    std::snprintf(text, sizeof text, "knob %g is outside %s's %s range %g..%g", double(knob), std::string(lodPolicyName(policy)).c_str(),
                  std::string(lodKnobName(policy)).c_str(), double(r.least), double(r.most));
    return text;
}

LevelRange levelRange(Spacing spacing, int maxLevel) {
    switch (spacing) {
        case Spacing::Equal: return {1, maxLevel, 1};
        case Spacing::FractionalEven: return {2, maxLevel - maxLevel % 2, 2};
        case Spacing::FractionalOdd: {
            const int top = maxLevel - 1;  // fractional odd clamps to max - 1
            return {1, top % 2 ? top : top - 1, 2};
        }
    }
    return {1, maxLevel, 1};
}

float offAxisFactor(double fovYDegrees, double aspect) {
    const double t = std::tan(fovYDegrees * 3.14159265358979 / 360.0);
    return static_cast<float>(1.0 + t * t * (1.0 + aspect * aspect));
}

float distanceEdgeLevel(glm::vec3 a, glm::vec3 b, const glm::vec3& camera, float lodScale, float maxLevel) {
    canonical(a, b);
    const glm::vec3 mid = (a + b) * 0.5f;
    const float length = glm::length(glm::vec2(b.x - a.x, b.z - a.z));
    return clampLevel(lodScale * length / std::max(glm::length(camera - mid), kMinLodDistance), maxLevel);
}

LevelPicker::LevelPicker(const PatchTree& tree, const Heightmap& map, const LodParams& params, const LodView& view,
                         const ErrorBounds* bounds)
    : mTree(tree), mMap(map), mParams(params), mView(view), mBounds(bounds), mTexel(map.spacing()),
      mExact(bounds && bounds->exactRings() && params.spacing == Spacing::Equal) {
    TESSERA_CHECK(bounds || (params.policy != LodPolicy::ErrorBounded && !params.cull),
                  "LevelPicker: %s and culling need error bounds", std::string(lodPolicyName(params.policy)).c_str());
    if (params.cull) mCulled.assign(static_cast<std::size_t>(tree.patchCount()), -1);
    if (params.policy != LodPolicy::ErrorBounded) return;
    mInterior.assign(static_cast<std::size_t>(tree.patchCount()), std::nanf(""));
    mEdge.assign(bounds->edgeError.size() / static_cast<std::size_t>(bounds->maxSegments), std::nanf(""));
}

glm::vec3 LevelPicker::cornerModel(const PatchGrid& grid, int patch, int corner) const {
    const glm::vec2 t = grid.corners[static_cast<std::size_t>(patch) * 4 + corner];
    return {t.x * mTexel.x, mMap.at(int(t.x), int(t.y)), t.y * mTexel.y};
}

// The interior level of a patch; 1 outside the level's grid, and for a patch cut short above the
// base: it is never drawn, so the side facing it is always a join to finer patches (and only the
// selection's join-free cost estimate would read it).
float LevelPicker::interiorLevel(int level, int qx, int qz) const {
    const PatchGrid& grid = mTree.levels[std::size_t(level)];
    if (qx < 0 || qz < 0 || qx >= grid.patchesX || qz >= grid.patchesZ || !mTree.complete(level, qx, qz)) return 1.0f;
    const int q = qz * grid.patchesX + qx, g = mTree.global(level, qx, qz);
    float& known = mInterior[std::size_t(g)];
    if (!std::isnan(known)) return known;
    if (exact(level)) {
        const glm::vec2 extent = grid.corners[static_cast<std::size_t>(q) * 4 + 2] - grid.corners[static_cast<std::size_t>(q) * 4];
        return known = chooseQuarterLevel(*mBounds, g, quarterDepths(*mBounds, grid, q, g, mTexel, mView, mParams),
                                          int(std::max(extent.x, extent.y)), mParams);
    }
    const glm::vec2 lo = grid.corners[static_cast<std::size_t>(q) * 4], hi = grid.corners[static_cast<std::size_t>(q) * 4 + 2];
    const float* qb = &mBounds->patchBounds[static_cast<std::size_t>(g) * 8];
    const float depth = boxDepth({lo.x * mTexel.x, qb[0], lo.y * mTexel.y}, {hi.x * mTexel.x, qb[1], hi.y * mTexel.y}, mView, mParams);
    const std::size_t row = static_cast<std::size_t>(g) * mBounds->maxSegments;
    return known = chooseErrorLevel(&mBounds->interiorError[row], &mBounds->ringWindowError[row], depth, mParams, level == 0);
}

namespace {
constexpr int kEdgeCorners[4][2] = {{0, 3}, {0, 1}, {1, 2}, {3, 2}};

// The fractional spacings draw equal segments only at integers of their parity: n, or n + step.
int withParity(int n, Spacing spacing, int step) {
    if (spacing == Spacing::FractionalEven && n % 2) n += step;
    if (spacing == Spacing::FractionalOdd && n % 2 == 0) n += step;
    return n;
}
}  // namespace

// The level a side takes from its own edge alone (error-bounded: its table; otherwise its length).
float LevelPicker::edgeLevel(int level, int px, int pz, int side, bool fineJoin) const {
    const PatchGrid& grid = mTree.levels[std::size_t(level)];
    const int q = pz * grid.patchesX + px;
    glm::vec3 a = cornerModel(grid, q, kEdgeCorners[side][0]), b = cornerModel(grid, q, kEdgeCorners[side][1]);
    if (mParams.policy == LodPolicy::ErrorBounded) {
        const int id = mBounds->edgeId(level, mBounds->edges[std::size_t(level)].ofPatch(px, pz)[std::size_t(side)]);
        const float shift = mBounds->shift(id, fineJoin);
        float& known = mEdge[std::size_t(id)];
        if (!std::isnan(known) && shift == 0.0f) return known;
        canonical(a, b);
        const float* range = &mBounds->edgeMinMax[static_cast<std::size_t>(id) * 2];
        const float d = boxDepth({a.x, range[0], a.z}, {b.x, range[1], b.z}, mView, mParams);
        const float chosen = chooseErrorLevel(&mBounds->edgeError[static_cast<std::size_t>(id) * mBounds->maxSegments], nullptr, d, mParams,
                                              level == 0, shift);
        return shift == 0.0f ? (known = chosen) : chosen;
    }
    const glm::vec3 wa(mView.modelToWorld * glm::vec4(a, 1.0f)), wb(mView.modelToWorld * glm::vec4(b, 1.0f));
    if (mParams.policy == LodPolicy::Distance) return distanceEdgeLevel(wa, wb, mView.cameraWorld, mParams.knob, mParams.maxLevel);
    if (mParams.policy == LodPolicy::EdgePixels) return edgePixelsLevel(wa, wb, mView.cameraWorld, mParams);
    return clampLevel(mParams.knob, mParams.maxLevel);
}

bool LevelPicker::culled(int level, int px, int pz) const {
    if (!mParams.cull) return false;
    const PatchGrid& grid = mTree.levels[std::size_t(level)];
    const int q = pz * grid.patchesX + px, g = mTree.global(level, px, pz);
    std::int8_t& known = mCulled[std::size_t(g)];
    if (known >= 0) return known;
    const float* pb = &mBounds->patchBounds[static_cast<std::size_t>(g) * 8];
    const glm::vec3 lo = cornerModel(grid, q, 0), hi = cornerModel(grid, q, 2);
    glm::vec3 box[8];
    // Corner order makes box[0] the low corner and box[7] the high one.
    for (int i = 0; i < 8; ++i) box[i] = glm::vec3((i & 1) ? hi.x : lo.x, (i & 2) ? pb[1] : pb[0], (i & 4) ? hi.z : lo.z);
    known = terrain::culled(box, pb, mView);
    return known;
}

QuadLevels LevelPicker::levels(const PatchNode& node) const {
    const PatchGrid& grid = mTree.levels[std::size_t(node.level)];
    const int px = node.px, pz = node.pz, patch = pz * grid.patchesX + px;
    QuadLevels l;
    if (culled(node.level, px, pz)) {
        l.outer = {0.0f, 0.0f, 0.0f, 0.0f};
        l.inner = {0.0f, 0.0f};
        return l;
    }
    glm::vec3 world[4];
    for (int i = 0; i < 4; ++i) world[i] = glm::vec3(mView.modelToWorld * glm::vec4(cornerModel(grid, patch, i), 1.0f));
    for (int e = 0; e < 4; ++e) l.outer[std::size_t(e)] = edgeLevel(node.level, px, pz, e);
    switch (mParams.policy) {
        case LodPolicy::Uniform: l.inner = {l.outer[0], l.outer[0]}; break;
        case LodPolicy::Distance: {
            const glm::vec3 centre = (world[0] + world[1] + world[2] + world[3]) * 0.25f;
            const float d = std::max(glm::length(mView.cameraWorld - centre), kMinLodDistance);
            l.inner[0] = clampLevel(mParams.knob * glm::length(glm::vec2(world[1].x - world[0].x, world[1].z - world[0].z)) / d, mParams.maxLevel);
            l.inner[1] = clampLevel(mParams.knob * glm::length(glm::vec2(world[3].x - world[0].x, world[3].z - world[0].z)) / d, mParams.maxLevel);
            break;
        }
        case LodPolicy::EdgePixels: {
            const glm::vec3 centre = (world[0] + world[1] + world[2] + world[3]) * 0.25f;
            const float d = std::max(glm::length(mView.cameraWorld - centre), kMinLodDistance);
            l.inner[0] = clampLevel(glm::length(world[1] - world[0]) * mParams.focalPx / d / mParams.knob, mParams.maxLevel);
            l.inner[1] = clampLevel(glm::length(world[3] - world[0]) * mParams.focalPx / d / mParams.knob, mParams.maxLevel);
            break;
        }
        case LodPolicy::ErrorBounded: {
            // An edge takes at least the interior levels on either side of it, and both patches
            // compute the same maximum, so shared edges agree. With exact rings the interior
            // may then rise (chooseInnerLevel, below); without, the interior level already covers
            // any ring joining it to a finer edge (the window bound), so it never has to.
            const float inner = interiorLevel(node.level, px, pz);
            const int neighbour[4][2] = {{px - 1, pz}, {px, pz - 1}, {px + 1, pz}, {px, pz + 1}};
            for (int e = 0; e < 4; ++e)
                l.outer[std::size_t(e)] = std::max({l.outer[std::size_t(e)], inner, interiorLevel(node.level, neighbour[e][0], neighbour[e][1])});
            l.inner = {inner, inner};
            break;
        }
    }
    for (int e = 0; e < 4; ++e)
        if (node.join[std::size_t(e)] != 0) l.outer[std::size_t(e)] = float(std::abs(node.join[std::size_t(e)]));
    if (mParams.policy == LodPolicy::ErrorBounded && exact(node.level)) {
        const int g = mTree.global(node.level, px, pz);
        PatchRef r{node.level, patch, g, mBounds->edges[std::size_t(node.level)].ofPatch(px, pz),
                   glm::ivec2(grid.corners[std::size_t(patch) * 4 + 2] - grid.corners[std::size_t(patch) * 4]), {}};
        for (int e = 0; e < 4; ++e) {
            int& id = r.edges[std::size_t(e)];
            id = mBounds->edgeId(node.level, id);
            r.shift[std::size_t(e)] = mBounds->shift(id, node.join[std::size_t(e)] < 0);
        }
        const float level = chooseInnerLevel(*mBounds, r, l.outer, l.inner[0], quarterDepths(*mBounds, grid, patch, g, mTexel, mView, mParams),
                                             mParams);
        l.inner = {level, level};
    }
    return l;
}

bool LevelPicker::unverified(const PatchNode& node) const {
    if (mParams.policy != LodPolicy::ErrorBounded || !exact(node.level) ||
        mTree.levels[std::size_t(node.level)].patchTexels <= kFullTableTexels)
        return false;
    // Past kSplitLevel its quarters are infinite, so an inner level above it is the fall-back.
    return levels(node).inner[0] > float(kSplitLevel);
}

int LevelPicker::maxJoinLevel() const {
    const int last = levelRange(mParams.spacing, static_cast<int>(mParams.maxLevel)).last;
    // The largest f whose coarse side, coarseJoinLevel(f), the spacing still draws.
    return withParity(mParams.spacing == Spacing::FractionalOdd ? (last - 1) / 2 : last / 2, mParams.spacing, -1);
}

int LevelPicker::fineJoinLevel(const PatchNode& coarse, int side) const {
    const int k = coarse.level - 1, facing = (side + 2) % 4;  // the fine patches' side that faces the coarse one
    const bool bounded = mParams.policy == LodPolicy::ErrorBounded;
    // What each drawn patch asks of the join; a culled one draws nothing and asks nothing.
    float level = 0.0f;
    for (const auto& [x, z] : finerAcross(coarse.px, coarse.pz, side))
        if (!culled(k, x, z)) level = std::max({level, edgeLevel(k, x, z, facing, true), bounded ? interiorLevel(k, x, z) : 0.0f});
    if (!culled(coarse.level, coarse.px, coarse.pz))
        level = std::max(level, (bounded ? interiorLevel(coarse.level, coarse.px, coarse.pz)
                                         : edgeLevel(coarse.level, coarse.px, coarse.pz, side)) * 0.5f);
    return withParity(std::max(1, static_cast<int>(std::ceil(level))), mParams.spacing, 1);
}

std::vector<QuadLevels> computeLevels(const PatchTree& tree, const std::vector<PatchNode>& nodes, const Heightmap& map,
                                      const LodParams& params, const LodView& view, const ErrorBounds* bounds) {
    const LevelPicker picker(tree, map, params, view, bounds);
    std::vector<QuadLevels> levels;
    levels.reserve(nodes.size());
    for (const PatchNode& node : nodes) levels.push_back(picker.levels(node));
    return levels;
}

}  // namespace tessera::terrain
