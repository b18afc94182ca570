// Tessellation levels of one quad patch and the spacing mode that interprets them.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace tessera::terrain {

enum class Spacing { Equal, FractionalEven, FractionalOdd };

/// "equal", "fractional_even", "fractional_odd".
std::string_view spacingName(Spacing spacing);
std::optional<Spacing> parseSpacing(std::string_view name);

/// GL quad convention: outer[0] is the u=0 edge, [1] v=0, [2] u=1, [3] v=1;
/// inner[0] subdivides along u, inner[1] along v.
struct QuadLevels {
    std::array<float, 4> outer{1.0f, 1.0f, 1.0f, 1.0f};
    std::array<float, 2> inner{1.0f, 1.0f};
};

}  // namespace tessera::terrain
