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

float chooseErrorLevel(const float* errors, float distance, const LodParams& p) {
    const LevelRange r = levelRange(p.spacing, static_cast<int>(p.maxLevel));
    const float scale = p.focalPx / std::max(distance, kMinLodDistance);
    for (int s = r.first; s <= r.last; s += r.step)
        if (errors[s - 1] * scale <= p.knob) return float(s);
    return float(r.last);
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
    const float texel = map.texelSize();
    for (int patch = 0; patch < grid.patchCount(); ++patch) {
        const std::size_t base = static_cast<std::size_t>(patch) * 4;
        glm::vec3 local[4], world[4];
        for (int i = 0; i < 4; ++i) {
            const glm::vec2 t = grid.corners[base + i];
            local[i] = glm::vec3(t.x * texel, map.at(int(t.x), int(t.y)), t.y * texel);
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
                // An edge never takes fewer segments than the interiors on either side of it, so
                // no transition ring joins a coarse edge to a fine interior; both patches compute
                // the same maximum, so shared edges still agree.
                const int px = patch % grid.patchesX, pz = patch / grid.patchesX;
                const auto interiorLevel = [&](int qx, int qz) {
                    if (qx < 0 || qz < 0 || qx >= grid.patchesX || qz >= grid.patchesZ) return 1.0f;
                    const int q = qz * grid.patchesX + qx;
                    const glm::vec2 lo = grid.corners[static_cast<std::size_t>(q) * 4];
                    const glm::vec2 hi = grid.corners[static_cast<std::size_t>(q) * 4 + 2];
                    const float* qb = &bounds->patchBounds[static_cast<std::size_t>(q) * 8];
                    const float d = boxDistance({lo.x * texel, qb[0], lo.y * texel}, {hi.x * texel, qb[1], hi.y * texel},
                                                v.cameraModel);
                    return chooseErrorLevel(&bounds->interiorError[static_cast<std::size_t>(q) * bounds->maxSegments], d, p);
                };
                const float inner = interiorLevel(px, pz);
                const int neighbour[4][2] = {{px - 1, pz}, {px, pz - 1}, {px + 1, pz}, {px, pz + 1}};
                const auto ids = bounds->edges.ofPatch(px, pz);
                for (int e = 0; e < 4; ++e) {
                    glm::vec3 a = local[edgeCorners[e][0]], b = local[edgeCorners[e][1]];
                    canonical(a, b);
                    const float* range = &bounds->edgeMinMax[static_cast<std::size_t>(ids[e]) * 2];
                    const float d = boxDistance({a.x, range[0], a.z}, {b.x, range[1], b.z}, v.cameraModel);
                    const float edge = chooseErrorLevel(&bounds->edgeError[static_cast<std::size_t>(ids[e]) * bounds->maxSegments], d, p);
                    l.outer[e] = std::max({edge, inner, interiorLevel(neighbour[e][0], neighbour[e][1])});
                }
                l.inner = {inner, inner};
                break;
            }
        }
    }
    return levels;
}

}  // namespace tessera::terrain
