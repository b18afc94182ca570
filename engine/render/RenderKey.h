// What a frame asks for, as a key: it decides the #define preamble and so which program runs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/terrain/TessLevels.h"

namespace tessera::render {

enum class Shading { Phong, Gouraud, Gooch };

std::string_view shadingName(Shading shading);
std::optional<Shading> parseShading(std::string_view name);

/// Effect bits; a bit that is not set compiles, allocates and runs nothing.
enum Effect : std::uint32_t {
    kEffectLevelCapture = 1u << 0,  // the control shader writes its levels to a buffer
};

struct RenderKey {
    Shading shading = Shading::Phong;
    terrain::Spacing spacing = terrain::Spacing::FractionalOdd;
    std::uint32_t effects = 0;

    /// Packed for the program cache: 2 bits shading, 2 bits spacing, the rest effects.
    std::uint32_t bits() const;
    /// e.g. "phong/fractional_odd+levels".
    std::string name() const;
    /// The preamble: SHADING_*, SPACING, EFFECT_*.
    std::vector<std::string> defines() const;
    /// Every valid key, for tests that walk them all.
    static std::vector<RenderKey> all();
};

}  // namespace tessera::render
