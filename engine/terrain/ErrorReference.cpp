// The error references' names.
#include "engine/terrain/ErrorReference.h"

namespace tessera::terrain {
namespace {
constexpr std::string_view kNames[] = {TESSERA_ERROR_REFERENCES(TESSERA_REGISTRY_NAME)};
constexpr std::string_view kMeanings[] = {TESSERA_ERROR_REFERENCES(TESSERA_REGISTRY_THIRD)};
}  // namespace

std::string_view errorReferenceName(ErrorReference r) { return kNames[static_cast<std::size_t>(r)]; }
std::optional<ErrorReference> parseErrorReference(std::string_view name) { return core::parseNamed<ErrorReference>(kNames, name); }
std::string errorReferenceNames() { return core::nameList(kNames); }
std::string_view errorReferenceMeaning(ErrorReference r) { return kMeanings[static_cast<std::size_t>(r)]; }

}  // namespace tessera::terrain
