// Tessellation levels of one quad patch and the spacing mode that interprets them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/Names.h"

namespace tessera::terrain {

// X(enumerator, name): the registry that parsing, help texts, errors and the shaders' layout
// qualifier (name + "_spacing") come from.
#define TESSERA_SPACINGS(X)              \
    X(Equal, "equal")                    \
    X(FractionalEven, "fractional_even") \
    X(FractionalOdd, "fractional_odd")

enum class Spacing { TESSERA_SPACINGS(TESSERA_REGISTRY_ENUMERATOR) };
inline constexpr int kSpacingCount = 0 TESSERA_SPACINGS(TESSERA_REGISTRY_COUNT);
inline constexpr auto kSpacings = core::enumerators<Spacing, kSpacingCount>();

std::string_view spacingName(Spacing spacing);
std::optional<Spacing> parseSpacing(std::string_view name);
/// "equal, fractional_even or fractional_odd".
std::string spacingNames();

/// GL quad convention: outer[0] is the u=0 edge, [1] v=0, [2] u=1, [3] v=1;
/// inner[0] subdivides along u, inner[1] along v.
struct QuadLevels {
    std::array<float, 4> outer{1.0f, 1.0f, 1.0f, 1.0f};
    std::array<float, 2> inner{1.0f, 1.0f};
};

}  // namespace tessera::terrain
