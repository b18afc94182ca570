// The parameters of the effects (materials take none): a scene's [contours], [fog], [edges] and
// [particles] tables, read only by the effect that names them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "engine/core/Names.h"

namespace tessera::render {

// X(enumerator, name): what the particles effect simulates.
#define TESSERA_PARTICLE_KINDS(X) \
    X(Snow, "snow")               \
    X(Rain, "rain")

enum class ParticleKind { TESSERA_PARTICLE_KINDS(TESSERA_REGISTRY_ENUMERATOR) };
std::optional<ParticleKind> parseParticleKind(std::string_view name);
/// "snow or rain".
std::string particleKindNames();

/// The state buffer holds at most this many (128 MiB at 32 bytes each).
inline constexpr int kMaxParticles = 1 << 22;

struct ParticleParams {
    ParticleKind kind = ParticleKind::Snow;
    int count = 65536;
    std::uint32_t seed = 1;
    glm::vec3 wind{1.5f, 0.0f, 0.5f};  // metres per second
    int steps = 600;                   // warm-up steps (render::kParticleStep each) before the first frame
    float volume = 120.0f;             // the side of the cube around the camera they fill, metres

    bool operator==(const ParticleParams&) const = default;
};

struct EffectParams {
    /// Contour lines every `contourInterval` metres of height, `contourWidthPx` pixels wide.
    /// prefilter false point-samples them (the antialiasing test's foil).
    float contourInterval = 100.0f;
    float contourWidthPx = 1.5f;
    bool contourPrefilter = true;
    /// Height fog: density (per metre) at sea level falling off by exp(-fogFalloff * height).
    float fogDensity = 1e-4f;
    float fogFalloff = 1e-3f;
    glm::vec3 fogColour{0.62f, 0.74f, 0.86f};
    /// Edges: a crease where the surface's normal turns by more than this across `edgeWidthPx`
    /// pixels; silhouettes where it ends or steps to another surface.
    float edgeCreaseDegrees = 35.0f;
    int edgeWidthPx = 1;
    ParticleParams particles;
};

}  // namespace tessera::render
