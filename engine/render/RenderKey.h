// What a frame asks for, as a key: it decides the #define preamble and so which program runs,
// which passes run and which buffers exist.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/terrain/LodPolicy.h"
#include "engine/terrain/TessLevels.h"

namespace tessera::render {

enum class Shading { Phong, Gouraud, Gooch };

std::string_view shadingName(Shading shading);
std::optional<Shading> parseShading(std::string_view name);

/// Effect bits; a bit that is not set compiles, allocates and runs nothing.
enum Effect : std::uint32_t {
    kEffectLevelCapture = 1u << 0,   // the control shader writes its levels to a buffer
    kEffectCulling = 1u << 1,        // frustum and back-facing patches get outer level 0
    kEffectWorldPosition = 1u << 2,  // a second colour target receives the surface's world position
    kEffectLodColour = 1u << 3,      // each patch tinted by its level
    kEffectWireframe = 1u << 4,      // the overlay pass: flat line colour, no lighting
    kEffectVertexCapture = 1u << 5,  // transform feedback keeps every tessellated vertex's world position
    kEffectEdgeNudge = 1u << 6,      // the common-edge test: vertices nudged by the parity of their bits
    kEffectCount = 7,
};

struct RenderKey {
    Shading shading = Shading::Phong;
    terrain::Spacing spacing = terrain::Spacing::FractionalOdd;
    terrain::LodPolicy policy = terrain::LodPolicy::Distance;
    std::uint32_t effects = 0;

    /// Packed for the program cache: 2 bits each for shading, spacing and policy, then effects.
    std::uint32_t bits() const;
    /// e.g. "phong/fractional_odd/distance+levels+cull".
    std::string name() const;
    /// The preamble: SHADING_*, SPACING, LOD_*, EFFECT_*.
    std::vector<std::string> defines() const;
    /// The key of the wireframe overlay pass drawn over a frame of this key.
    RenderKey wireframeOverlay() const;
    /// Every valid key (the overlay pass takes no shading and no other effect but culling; vertex
    /// capture goes with level capture and Phong, and the edge nudge with Phong and optionally
    /// culling, for the shared-edge tests).
    static std::vector<RenderKey> all();
};

}  // namespace tessera::render
