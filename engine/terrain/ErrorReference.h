// What the error-bounded policy and the accuracy measure count error against: the map's own
// full-resolution mesh (one segment per texel, triangulated as the driver triangulates a base
// patch drawn at one segment per texel: DataMesh), or the bilinear surface between texels.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "engine/core/Names.h"

namespace tessera::terrain {

// X(enumerator, name, what it means): the registry that parsing, help texts and reports come from.
#define TESSERA_ERROR_REFERENCES(X)                                              \
    X(Data, "data", "the map's full-resolution mesh, one segment per texel")     \
    X(Surface, "surface", "the bilinear surface between texels")

enum class ErrorReference { TESSERA_ERROR_REFERENCES(TESSERA_REGISTRY_ENUMERATOR) };
inline constexpr int kErrorReferenceCount = 0 TESSERA_ERROR_REFERENCES(TESSERA_REGISTRY_COUNT);
inline constexpr auto kErrorReferences = core::enumerators<ErrorReference, kErrorReferenceCount>();

std::string_view errorReferenceName(ErrorReference reference);
std::optional<ErrorReference> parseErrorReference(std::string_view name);
/// "data or surface".
std::string errorReferenceNames();
/// What the reference is, for help texts and reports.
std::string_view errorReferenceMeaning(ErrorReference reference);

}  // namespace tessera::terrain
