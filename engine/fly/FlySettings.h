// What the person flying has chosen (policy and knob, spacing, shading, overlays), the keys that
// change it, and the render settings it makes.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "engine/render/TerrainRenderer.h"

namespace tessera::fly {

/// Each policy's default knob (terrain::knobRange()).
constexpr std::array<float, terrain::kLodPolicyCount> defaultKnobs() {
    std::array<float, terrain::kLodPolicyCount> k{};
    for (terrain::LodPolicy p : terrain::kLodPolicies) k[std::size_t(p)] = terrain::knobRange(p).byDefault;
    return k;
}

struct FlySettings {
    terrain::LodPolicy policy = terrain::LodPolicy::ErrorBounded;
    std::array<float, terrain::kLodPolicyCount> knobs = defaultKnobs();  // per policy, in LodPolicy order
    /// At most this many triangles a frame (render::TerrainSettings::triangleBudget); 0: none.
    std::int64_t triangleBudget = 0;
    /// Hold each frame to this many ms (render::FrameTimeBudget); 0: none.
    double frameBudgetMs = 0.0;
    terrain::Spacing spacing = terrain::Spacing::Equal;  // the scene's default (error-bounded reaches the data)
    render::Shading shading = render::Shading::Phong;
    bool wireframe = false;
    /// The public effects but the wireframe (its own pass, above): render::kEffect* bits.
    std::uint32_t effects = render::kEffectCulling;
    render::EffectParams params;
    bool showHelp = false;
    bool screenshot = false;  // set by the key, cleared once saved

    float& knob() { return knobs[static_cast<std::size_t>(policy)]; }
    /// A frame's settings (scene::frameSettings()) with what the person chose: the key, with level
    /// capture for the HUD's counts and the frame's imagery, the effect parameters, the knob, the
    /// triangle budget, the overlay.
    render::TerrainSettings applyTo(render::TerrainSettings frame) const;
};

/// The keys, one per line, for --help and the F1 overlay.
std::string_view keyHelp();

/// Applies one key press (a GLFW key code); returns false for keys that change nothing here.
bool applyKey(FlySettings& settings, int key);

/// GLFW key code of a name such as "F4", "W" or "EQUAL", for scripted input.
std::optional<int> keyCode(std::string_view name);

}  // namespace tessera::fly
