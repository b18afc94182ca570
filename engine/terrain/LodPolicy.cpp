// LOD policies on the CPU, mirroring shaders/terrain/lod.glsl.
#include "engine/terrain/LodPolicy.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "engine/core/Check.h"

namespace tessera::terrain {
namespace {

constexpr LodPolicy kPolicies[] = {LodPolicy::Uniform, LodPolicy::Distance, LodPolicy::EdgePixels,
                                   LodPolicy::ErrorBounded};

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

float boxDistance(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& p) {
    return glm::length(glm::max(glm::max(lo - p, glm::vec3(0.0f)), p - hi));
}

// Pixels per metre of error at a box's least camera depth (offAxisFactor()).
float errorScale(float depth, const LodParams& p) { return p.focalPx * p.cornerSecant / std::max(depth, kMinLodDistance); }

// The least camera depth a visible point of the box can have: its corners' least depth along the
// view, or its nearest distance times the cosine of the frame corner's angle, whichever is larger.
float boxDepth(const glm::vec3& lo, const glm::vec3& hi, const LodView& v, const LodParams& p) {
    const glm::vec3 f = v.forwardModel;
    float z = glm::dot(lo - v.cameraModel, f);
    for (int i = 0; i < 3; ++i) z += std::min(0.0f, f[i] * (hi[i] - lo[i]));
    return std::max(z, boxDistance(lo, hi, v.cameraModel) / p.cornerSecant);
}

// The smallest candidate level whose error (the larger of the two rows, when a second is given)
// meets the target at this distance.
float chooseErrorLevel(const float* errors, const float* more, float distance, const LodParams& p) {
    const LevelRange r = levelRange(p.spacing, static_cast<int>(p.maxLevel));
    const float scale = errorScale(distance, p);
    for (int s = r.first; s <= r.last; s += r.step)
        if ((more ? std::max(errors[s - 1], more[s - 1]) : errors[s - 1]) * scale <= p.knob) return float(s);
    return float(r.last);
}

// The least camera depth of each quarter of patch q (ErrorBounds::quarterError), boxDepth().
std::array<float, 4> quarterDepths(const ErrorBounds& b, const PatchGrid& grid, int q, glm::vec2 texel, const LodView& v,
                                   const LodParams& p) {
    const glm::vec2 lo = grid.corners[static_cast<std::size_t>(q) * 4], hi = grid.corners[static_cast<std::size_t>(q) * 4 + 2];
    const glm::vec2 mid(float(int(lo.x + hi.x) / 2), float(int(lo.y + hi.y) / 2));  // the quarters' shared lines
    std::array<float, 4> d{};
    for (int k = 0; k < 4; ++k) {
        const glm::vec2 a((k & 1) ? mid.x : lo.x, (k & 2) ? mid.y : lo.y), c((k & 1) ? hi.x : mid.x, (k & 2) ? hi.y : mid.y);
        const float* h = &b.quarterMinMax[(static_cast<std::size_t>(q) * 4 + k) * 2];
        d[std::size_t(k)] = boxDepth({a.x * texel.x, h[0], a.y * texel.y}, {c.x * texel.x, h[1], c.y * texel.y}, v, p);
    }
    return d;
}

// Whether every quarter of patch q meets the target at level s, each at its own distance.
bool quartersMeet(const ErrorBounds& b, int q, int s, const std::array<float, 4>& distance, const LodParams& p) {
    for (int k = 0; k < 4; ++k)
        if (!(b.quarterError[(static_cast<std::size_t>(q) * 4 + k) * b.maxSegments + s - 1] * errorScale(distance[std::size_t(k)], p) <=
              p.knob))
            return false;
    return true;
}

// The interior level with exact rings: the smallest candidate all four quarters meet.
float chooseQuarterLevel(const ErrorBounds& b, int q, const std::array<float, 4>& distance, const LodParams& p) {
    const LevelRange r = levelRange(p.spacing, static_cast<int>(p.maxLevel));
    for (int s = r.first; s <= r.last; s += r.step)
        if (quartersMeet(b, q, s, distance, p)) return float(s);
    return float(r.last);
}

// With exact rings (equal spacing): the smallest inner level, from the interior's own, that meets
// the target inside and along all four strips given the edges' outer levels, whether an edge is
// finer or coarser than the interior. Once the level reaches the patch's size across a strip no
// texel lies inside it, so that side passes; an outer level beyond the tabulated band does not,
// and the level rises until it does. An inner level of one only stands when every edge is one
// too (otherwise the tessellator makes it two).
float chooseInnerLevel(const ErrorBounds& b, int patch, const std::array<float, 4>& outer, float interior,
                       glm::ivec2 extent, const std::array<float, 4>& distance, const LodParams& p) {
    // A strip lies in the two quarters along its edge: [0] u=0 in quarters 0 and 2, [1] v=0 in 0
    // and 1, [2] u=1 in 1 and 3, [3] v=1 in 2 and 3.
    const std::array<float, 4> strip{std::min(distance[0], distance[2]), std::min(distance[0], distance[1]),
                                     std::min(distance[1], distance[3]), std::min(distance[2], distance[3])};
    const int last = static_cast<int>(p.maxLevel), size = std::max(extent.x, extent.y);
    const bool coarsest = outer[0] == 1.0f && outer[1] == 1.0f && outer[2] == 1.0f && outer[3] == 1.0f;
    const bool even = outer[0] == outer[1] && outer[1] == outer[2] && outer[2] == outer[3];
    for (int s = std::max(int(interior), coarsest ? 1 : 2); s <= last; ++s) {
        // Finer than a segment per texel only where every edge has the same level: a strip
        // joining two different sub-texel spacings crosses texel lines between vertices, where the
        // surface bends and no texel sees it.
        if (s > size && !(even && outer[0] == float(s))) continue;
        if (!quartersMeet(b, patch, s, distance, p)) continue;
        bool met = true;
        for (int e = 0; e < 4 && met; ++e) {
            if (s >= (e % 2 == 0 ? extent.x : extent.y)) continue;  // sides u=0, u=1 run along z; their strips span x
            const int k = int(outer[std::size_t(e)]) - s;
            if (k < -kRingBand || k > kRingBand || s > b.ringMaxInner) {
                met = false;
                continue;
            }
            const std::size_t row = (static_cast<std::size_t>(patch) * 4 + e) * b.ringPairs;
            met = b.ringError[row + std::size_t(RingPatterns::pairRow(int(outer[std::size_t(e)]), s))] *
                      errorScale(strip[std::size_t(e)], p) <= p.knob;
        }
        if (met) return float(s);
    }
    return float(std::min(last, size));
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

std::string_view lodPolicyName(LodPolicy policy) {
    switch (policy) {
        case LodPolicy::Uniform: return "uniform";
        case LodPolicy::Distance: return "distance";
        case LodPolicy::EdgePixels: return "edge-pixels";
        case LodPolicy::ErrorBounded: return "error-bounded";
    }
    return "distance";
}

std::optional<LodPolicy> parseLodPolicy(std::string_view name) {
    for (LodPolicy p : kPolicies)
        if (lodPolicyName(p) == name) return p;
    return std::nullopt;
}

std::string_view lodKnobName(LodPolicy policy) {
    switch (policy) {
        case LodPolicy::Uniform: return "level";
        case LodPolicy::Distance: return "lod scale";
        case LodPolicy::EdgePixels: return "pixels per segment";
        case LodPolicy::ErrorBounded: return "max error (px)";
    }
    return "knob";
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

std::vector<QuadLevels> computeLevels(const PatchGrid& grid, const Heightmap& map, const LodParams& p,
                                      const LodView& v, const ErrorBounds* bounds) {
    TESSERA_CHECK(bounds || (p.policy != LodPolicy::ErrorBounded && !p.cull),
                  "computeLevels(): %s and culling need error bounds", std::string(lodPolicyName(p.policy)).c_str());
    std::vector<QuadLevels> levels(static_cast<std::size_t>(grid.patchCount()));
    const glm::vec2 texel = map.spacing();
    for (int patch = 0; patch < grid.patchCount(); ++patch) {
        const std::size_t base = static_cast<std::size_t>(patch) * 4;
        glm::vec3 local[4], world[4];
        for (int i = 0; i < 4; ++i) {
            const glm::vec2 t = grid.corners[base + i];
            local[i] = glm::vec3(t.x * texel.x, map.at(int(t.x), int(t.y)), t.y * texel.y);
            world[i] = glm::vec3(v.modelToWorld * glm::vec4(local[i], 1.0f));
        }
        QuadLevels& l = levels[static_cast<std::size_t>(patch)];
        const float* pb = bounds ? &bounds->patchBounds[static_cast<std::size_t>(patch) * 8] : nullptr;
        if (p.cull) {
            glm::vec3 box[8];
            for (int i = 0; i < 8; ++i)
                box[i] = glm::vec3((i & 1) ? local[2].x : local[0].x, (i & 2) ? pb[1] : pb[0],
                                   (i & 4) ? local[2].z : local[0].z);
            // Corner order makes box[0] the low corner and box[7] the high one.
            if (culled(box, pb, v)) {
                l.outer = {0.0f, 0.0f, 0.0f, 0.0f};
                l.inner = {0.0f, 0.0f};
                continue;
            }
        }
        const int edgeCorners[4][2] = {{0, 3}, {0, 1}, {1, 2}, {3, 2}};
        switch (p.policy) {
            case LodPolicy::Uniform: {
                const float level = clampLevel(p.knob, p.maxLevel);
                l.outer = {level, level, level, level};
                l.inner = {level, level};
                break;
            }
            case LodPolicy::Distance: {
                for (int e = 0; e < 4; ++e)
                    l.outer[e] = distanceEdgeLevel(world[edgeCorners[e][0]], world[edgeCorners[e][1]], v.cameraWorld,
                                                   p.knob, p.maxLevel);
                const glm::vec3 centre = (world[0] + world[1] + world[2] + world[3]) * 0.25f;
                const float d = std::max(glm::length(v.cameraWorld - centre), kMinLodDistance);
                l.inner[0] = clampLevel(p.knob * glm::length(glm::vec2(world[1].x - world[0].x, world[1].z - world[0].z)) / d, p.maxLevel);
                l.inner[1] = clampLevel(p.knob * glm::length(glm::vec2(world[3].x - world[0].x, world[3].z - world[0].z)) / d, p.maxLevel);
                break;
            }
            case LodPolicy::EdgePixels: {
                for (int e = 0; e < 4; ++e)
                    l.outer[e] = edgePixelsLevel(world[edgeCorners[e][0]], world[edgeCorners[e][1]], v.cameraWorld, p);
                const glm::vec3 centre = (world[0] + world[1] + world[2] + world[3]) * 0.25f;
                const float d = std::max(glm::length(v.cameraWorld - centre), kMinLodDistance);
                l.inner[0] = clampLevel(glm::length(world[1] - world[0]) * p.focalPx / d / p.knob, p.maxLevel);
                l.inner[1] = clampLevel(glm::length(world[3] - world[0]) * p.focalPx / d / p.knob, p.maxLevel);
                break;
            }
            case LodPolicy::ErrorBounded: {
                // An edge takes at least the interior levels on either side of it, and both patches
                // compute the same maximum, so shared edges agree. With exact rings the interior
                // may then rise (chooseInnerLevel); without, the interior level already covers any
                // ring joining it to a finer edge (the window bound), so it never has to.
                const int px = patch % grid.patchesX, pz = patch / grid.patchesX;
                const bool exact = bounds->exactRings() && p.spacing == Spacing::Equal;
                const auto patchDepth = [&](int q) {
                    const glm::vec2 lo = grid.corners[static_cast<std::size_t>(q) * 4];
                    const glm::vec2 hi = grid.corners[static_cast<std::size_t>(q) * 4 + 2];
                    const float* qb = &bounds->patchBounds[static_cast<std::size_t>(q) * 8];
                    return boxDepth({lo.x * texel.x, qb[0], lo.y * texel.y}, {hi.x * texel.x, qb[1], hi.y * texel.y}, v, p);
                };
                const auto interiorLevel = [&](int qx, int qz) {
                    if (qx < 0 || qz < 0 || qx >= grid.patchesX || qz >= grid.patchesZ) return 1.0f;
                    const int q = qz * grid.patchesX + qx;
                    if (exact) return chooseQuarterLevel(*bounds, q, quarterDepths(*bounds, grid, q, texel, v, p), p);
                    const std::size_t row = static_cast<std::size_t>(q) * bounds->maxSegments;
                    return chooseErrorLevel(&bounds->interiorError[row], &bounds->ringWindowError[row], patchDepth(q), p);
                };
                const float inner = interiorLevel(px, pz);
                const int neighbour[4][2] = {{px - 1, pz}, {px, pz - 1}, {px + 1, pz}, {px, pz + 1}};
                const auto ids = bounds->edges.ofPatch(px, pz);
                for (int e = 0; e < 4; ++e) {
                    glm::vec3 a = local[edgeCorners[e][0]], b = local[edgeCorners[e][1]];
                    canonical(a, b);
                    const float* range = &bounds->edgeMinMax[static_cast<std::size_t>(ids[e]) * 2];
                    const float d = boxDepth({a.x, range[0], a.z}, {b.x, range[1], b.z}, v, p);
                    const float edge = chooseErrorLevel(&bounds->edgeError[static_cast<std::size_t>(ids[e]) * bounds->maxSegments],
                                                        nullptr, d, p);
                    l.outer[e] = std::max({edge, inner, interiorLevel(neighbour[e][0], neighbour[e][1])});
                }
                const glm::ivec2 extent(grid.corners[base + 2] - grid.corners[base]);
                const float level =
                    exact ? chooseInnerLevel(*bounds, patch, l.outer, inner, extent,
                                             quarterDepths(*bounds, grid, patch, texel, v, p), p)
                          : inner;
                l.inner = {level, level};
                break;
            }
        }
    }
    return levels;
}

}  // namespace tessera::terrain
