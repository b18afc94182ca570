// Spacing names, from the registry.
#include "engine/terrain/TessLevels.h"

namespace tessera::terrain {
namespace {

constexpr std::string_view kNames[] = {TESSERA_SPACINGS(TESSERA_REGISTRY_NAME)};

}  // namespace

std::string_view spacingName(Spacing spacing) { return kNames[static_cast<std::size_t>(spacing)]; }
std::optional<Spacing> parseSpacing(std::string_view name) { return core::parseNamed<Spacing>(kNames, name); }
std::string spacingNames() { return core::nameList(kNames); }

}  // namespace tessera::terrain
