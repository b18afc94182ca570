// Spacing names, from the registry.
#include "engine/terrain/TessLevels.h"

#include "engine/core/Names.h"

namespace tessera::terrain {
namespace {

constexpr std::string_view kNames[] = {
#define TESSERA_SPACING_NAME(e, name) name,
    TESSERA_SPACINGS(TESSERA_SPACING_NAME)
#undef TESSERA_SPACING_NAME
};

}  // namespace

std::string_view spacingName(Spacing spacing) { return kNames[static_cast<std::size_t>(spacing)]; }
std::optional<Spacing> parseSpacing(std::string_view name) { return core::parseNamed<Spacing>(kNames, name); }
std::string spacingNames() { return core::nameList(kNames); }

}  // namespace tessera::terrain
