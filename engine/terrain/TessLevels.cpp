// Spacing names.
#include "engine/terrain/TessLevels.h"

namespace tessera::terrain {

std::string_view spacingName(Spacing spacing) {
    switch (spacing) {
        case Spacing::Equal: return "equal";
        case Spacing::FractionalEven: return "fractional_even";
        case Spacing::FractionalOdd: return "fractional_odd";
    }
    return "equal";
}

std::optional<Spacing> parseSpacing(std::string_view name) {
    for (Spacing s : {Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd})
        if (spacingName(s) == name) return s;
    return std::nullopt;
}

}  // namespace tessera::terrain
